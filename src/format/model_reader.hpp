#pragma once
// The fields that the instance JSON and the scenario YAML formats share, read through a PathReader.

#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "format/path_reader.hpp"
#include "mrtt/decentralized/communication.hpp"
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

/// Whether a format's sensing and robots carry the planner's p_D (`detection_probability`,
/// `p_edge`: an instance's do, DESIGN.md §10; a scenario's p_D is its world's).
enum class DetectionFields { absent, read };

/// {max_range, fov} (DESIGN.md §7), with `detection` also {detection_probability, p_edge}, each
/// defaulting to `region`'s.
template <typename Tree, typename IsUnlimited>
SensingRegion read_sensing_region(const PathReader<Tree>& field, SensingRegion region, IsUnlimited is_unlimited,
                                  DetectionFields detection = DetectionFields::absent) {
  if (detection == DetectionFields::read) {
    field.mapping({"max_range", "fov", "detection_probability", "p_edge"});
    if (field.has("detection_probability")) region.detection.probability = field["detection_probability"].number();
    if (field.has("p_edge")) region.detection.edge_probability = field["p_edge"].number();
  } else {
    field.mapping({"max_range", "fov"});
  }
  if (field.has("max_range")) region.max_range = read_max_range(field["max_range"], is_unlimited);
  if (field.has("fov")) region.fov = read_fov(field["fov"], is_unlimited);
  return region;
}

/// {pose: [x, y, theta], sensor, actions, max_range, fov} and with `detection` also
/// {detection_probability, p_edge}; `read_actions` reads the format's action sets,
/// `is_unlimited` tells a sensing limit that is the format's "no limit".
template <typename Tree, typename ReadActions, typename IsUnlimited>
RobotSpec read_robot(const PathReader<Tree>& field, ReadActions read_actions, IsUnlimited is_unlimited,
                     DetectionFields detection = DetectionFields::absent) {
  RobotSpec robot;
  if (detection == DetectionFields::read) {
    field.mapping({"pose", "sensor", "actions", "max_range", "fov", "detection_probability", "p_edge"});
    if (field.has("detection_probability")) robot.detection_probability = field["detection_probability"].number();
    if (field.has("p_edge")) robot.edge_probability = field["p_edge"].number();
  } else {
    field.mapping({"pose", "sensor", "actions", "max_range", "fov"});
  }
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

/// The fields of DESIGN.md §6's communication object (the caller checks which keys its format
/// allows); links name robots of a team of `robots`. Where `is_unlimited(field)` says so (JSON's
/// null), comm_range is inf and hops or max_rounds none.
template <typename Tree, typename IsUnlimited>
Communication read_communication(const PathReader<Tree>& field, std::size_t robots, IsUnlimited is_unlimited) {
  Communication c;
  if (field.has("comm_range")) {
    c.comm_range = is_unlimited(field["comm_range"]) ? std::numeric_limits<double>::infinity() : field["comm_range"].number();
    if (c.comm_range < 0.0) field["comm_range"].fail("must be >= 0 (null: all robots hear each other)");
  }
  if (field.has("drop_probability")) {
    c.drop_probability = field["drop_probability"].number();
    if (!(c.drop_probability >= 0.0 && c.drop_probability <= 1.0)) field["drop_probability"].fail("must be in [0, 1]");
  }
  if (field.has("hops") && !is_unlimited(field["hops"])) {
    c.hops = field["hops"].template integer<int>();
    check_hop_or_round_limit(c.hops, field["hops"].where());
  }
  if (field.has("max_rounds") && !is_unlimited(field["max_rounds"])) {
    c.max_rounds = field["max_rounds"].template integer<int>();
    check_hop_or_round_limit(c.max_rounds, field["max_rounds"].where());
  }
  if (field.has("links")) {
    const PathReader<Tree> links = field["links"];
    c.links.emplace();
    for (std::size_t k = 0, n = links.list(); k < n; ++k) {
      links[k].list(2);
      std::array<int, 2> link{};
      for (std::size_t end = 0; end < 2; ++end) {
        link[end] = links[k][end].template integer<int>();
        if (link[end] < 0 || static_cast<std::size_t>(link[end]) >= robots)
          links[k][end].fail("no robot " + std::to_string(link[end]) + " (there are " + std::to_string(robots) + ")");
      }
      if (link[0] == link[1]) links[k].fail("a robot linked to itself");
      c.links->push_back(link);
    }
  }
  if (field.has("seed")) c.seed = field["seed"].template integer<std::uint64_t>();
  return c;
}

}  // namespace mrtt::detail
