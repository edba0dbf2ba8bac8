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

/// {base, per_meter, per_radian}, each defaulting to `noise`'s.
template <typename Tree>
DistanceNoise read_distance_noise(const PathReader<Tree>& field, DistanceNoise noise) {
  field.mapping({"base", "per_meter", "per_radian"});
  if (field.has("base")) noise.base = field["base"].number();
  if (field.has("per_meter")) noise.per_meter = field["per_meter"].number();
  if (field.has("per_radian")) noise.per_radian = field["per_radian"].number();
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

/// A sensing range: a number, or unlimited (inf) where `is_unlimited(field)` says so (the
/// format's spelling of "no limit", e.g. JSON's null).
template <typename Tree, typename IsUnlimited>
double read_max_range(const PathReader<Tree>& field, IsUnlimited is_unlimited) {
  return is_unlimited(field) ? SensingRegion{}.max_range : field.number();
}
/// A field of view: a number, or unlimited (2π) where `is_unlimited(field)` says so.
template <typename Tree, typename IsUnlimited>
double read_fov(const PathReader<Tree>& field, IsUnlimited is_unlimited) {
  return is_unlimited(field) ? SensingRegion{}.fov : field.number();
}

/// {max_range, fov} (DESIGN.md §7), each defaulting to `region`'s.
template <typename Tree, typename IsUnlimited>
SensingRegion read_sensing_region(const PathReader<Tree>& field, SensingRegion region, IsUnlimited is_unlimited) {
  field.mapping({"max_range", "fov"});
  if (field.has("max_range")) region.max_range = read_max_range(field["max_range"], is_unlimited);
  if (field.has("fov")) region.fov = read_fov(field["fov"], is_unlimited);
  return region;
}

/// {pose: [x, y, theta], sensor, actions, max_range, fov}; `read_actions` reads the format's
/// action sets, `is_unlimited` tells a sensing limit that is the format's "no limit".
template <typename Tree, typename ReadActions, typename IsUnlimited>
RobotSpec read_robot(const PathReader<Tree>& field, ReadActions read_actions, IsUnlimited is_unlimited) {
  field.mapping({"pose", "sensor", "actions", "max_range", "fov"});
  RobotSpec robot;
  const Eigen::Vector3d pose = field.required("pose").template vector<3>();
  robot.pose = {pose.x(), pose.y(), pose.z()};
  if (field.has("sensor")) robot.sensor = field["sensor"].choice(parse_sensor_kind, "sensor", sensor_names);
  if (field.has("actions")) {
    robot.actions = read_actions(field["actions"]);
    if (robot.actions.empty()) field["actions"].fail("empty action set");
  }
  if (field.has("max_range")) robot.max_range = read_max_range(field["max_range"], is_unlimited);
  if (field.has("fov")) robot.fov = read_fov(field["fov"], is_unlimited);
  return robot;
}

}  // namespace mrtt::detail
