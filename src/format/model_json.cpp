#include "format/model_json.hpp"

#include <cmath>

namespace mrtt::detail {

using nlohmann::ordered_json;

ordered_json vector2_json(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

ordered_json matrix2_json(const Eigen::Matrix2d& m) { return {{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}}; }

ordered_json actions_json(std::span<const Action> actions) {
  ordered_json list = ordered_json::array();
  for (const Action& a : actions) list.push_back({a.v, a.omega});
  return list;
}

namespace {

ordered_json distance_noise_json(const DistanceNoise& noise) {
  ordered_json out = {{"base", noise.base}, {"per_meter", noise.per_meter}};
  if (noise.per_radian != 0.0) out["per_radian"] = noise.per_radian;  // files without it read as before
  return out;
}

}  // namespace

ordered_json max_range_json(double max_range) {
  return std::isfinite(max_range) ? ordered_json(max_range) : ordered_json();
}

ordered_json sensing_region_json(const SensingRegion& region) {
  ordered_json out = {{"max_range", max_range_json(region.max_range)}, {"fov", region.fov}};
  // p_D = 1, the default, is left out: files without it read and write as before.
  if (region.detection.probability != 1.0) out["detection_probability"] = region.detection.probability;
  if (!std::isnan(region.detection.edge_probability)) out["p_edge"] = region.detection.edge_probability;
  return out;
}

ordered_json sensor_noise_json(const SensorNoise& noise) {
  return {{"range", distance_noise_json(noise.range)}, {"bearing", distance_noise_json(noise.bearing)}};
}

ordered_json robot_json(const RobotSpec& robot) {
  ordered_json out = {{"pose", {robot.pose.x, robot.pose.y, robot.pose.theta}}, {"sensor", to_string(robot.sensor)}};
  if (!robot.actions.empty()) out["actions"] = actions_json(robot.actions);
  if (robot.max_range) out["max_range"] = max_range_json(*robot.max_range);
  if (robot.fov) out["fov"] = *robot.fov;
  if (robot.detection_probability) out["detection_probability"] = *robot.detection_probability;
  if (robot.edge_probability) out["p_edge"] = *robot.edge_probability;
  return out;
}

ordered_json communication_json(const Communication& c) {
  const auto value_or_null = [](const std::optional<int>& value) { return value ? ordered_json(*value) : ordered_json(); };
  ordered_json j = {{"comm_range", max_range_json(c.comm_range)},
                    {"drop_probability", c.drop_probability},
                    {"hops", value_or_null(c.hops)},
                    {"max_rounds", value_or_null(c.max_rounds)}};
  if (c.links) j["links"] = *c.links;
  j["seed"] = c.seed;
  return j;
}

}  // namespace mrtt::detail
