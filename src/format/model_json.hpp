#pragma once
// JSON writers of the values that the instance and the scenario files share, so that both write
// them alike and their readers (model_reader.hpp) read them back.

#include <nlohmann/json.hpp>
#include <span>

#include "mrtt/decentralized/communication.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt::detail {

nlohmann::ordered_json vector2_json(const Eigen::Vector2d& v);
/// [[a, b], [c, d]], row by row.
nlohmann::ordered_json matrix2_json(const Eigen::Matrix2d& m);
/// [[v, omega], ...]
nlohmann::ordered_json actions_json(std::span<const Action> actions);
/// {range: {base, per_meter}, bearing: {base, per_meter}}, with per_radian where it is not 0.
nlohmann::ordered_json sensor_noise_json(const SensorNoise& noise);
/// A sensing range: the number, or null for unlimited (inf).
nlohmann::ordered_json max_range_json(double max_range);
/// {max_range, fov}
nlohmann::ordered_json sensing_region_json(const SensingRegion& region);
/// {pose, sensor, actions, max_range, fov}, the actions only when the robot has its own, the
/// limits only where it has its own.
nlohmann::ordered_json robot_json(const RobotSpec& robot);
/// DESIGN.md §6's communication object: an unlimited comm_range or hops, and max_rounds none, as null.
nlohmann::ordered_json communication_json(const Communication& communication);

}  // namespace mrtt::detail
