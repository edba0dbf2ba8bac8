#pragma once
// The fields that the instance JSON and the scenario YAML formats share, read through a PathReader.

#include <string_view>
#include <vector>

#include "format/path_reader.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt::detail {

inline constexpr std::string_view sensor_names = "range, bearing or range_bearing";
inline constexpr std::string_view metric_names = "trace, logdet or max_eigenvalue";

/// A list of [v, omega] pairs.
template <typename Tree>
std::vector<Action> read_action_list(const PathReader<Tree>& field) {
  std::vector<Action> actions;
  for (std::size_t k = 0, n = field.list(); k < n; ++k) {
    const Eigen::Vector2d a = field[k].template vector<2>();
    actions.push_back({a.x(), a.y()});
  }
  return actions;
}

/// {base, per_meter}, each defaulting to `noise`'s.
template <typename Tree>
DistanceNoise read_distance_noise(const PathReader<Tree>& field, DistanceNoise noise) {
  field.mapping({"base", "per_meter"});
  if (field.has("base")) noise.base = field["base"].number();
  if (field.has("per_meter")) noise.per_meter = field["per_meter"].number();
  return noise;
}

/// {range, bearing}, each defaulting to `noise`'s.
template <typename Tree>
SensorNoise read_sensor_noise(const PathReader<Tree>& field, SensorNoise noise) {
  field.mapping({"range", "bearing"});
  if (field.has("range")) noise.range = read_distance_noise(field["range"], noise.range);
  if (field.has("bearing")) noise.bearing = read_distance_noise(field["bearing"], noise.bearing);
  return noise;
}

/// {pose: [x, y, theta], sensor, actions}; `read_actions` reads the format's action sets.
template <typename Tree, typename ReadActions>
RobotSpec read_robot(const PathReader<Tree>& field, ReadActions read_actions) {
  field.mapping({"pose", "sensor", "actions"});
  RobotSpec robot;
  const Eigen::Vector3d pose = field.required("pose").template vector<3>();
  robot.pose = {pose.x(), pose.y(), pose.z()};
  if (field.has("sensor")) robot.sensor = field["sensor"].choice(parse_sensor_kind, "sensor", sensor_names);
  if (field.has("actions")) {
    robot.actions = read_actions(field["actions"]);
    if (robot.actions.empty()) field["actions"].fail("empty action set");
  }
  return robot;
}

}  // namespace mrtt::detail
