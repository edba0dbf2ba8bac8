#pragma once
/// The parameters the nodes share: the scenario, the robots' names, and a typed lookup.

#include <ros/node_handle.h>

#include <string>
#include <vector>

#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/scenario.hpp"

namespace mrtt::ros_io {

/// ~scenario, as resolve_scenario reads it: a scenario file, or when there is no such file the
/// name of a shipped one ("paper-limited"); ~max_range and ~fov, when set, replace its shared
/// sensing limits (DESIGN.md §7; robots with their own keep them), so that the world and the
/// planner see alike. Throws InvalidInput when the scenario is missing or invalid or a limit is
/// out of range (naming the parameter), IoError when the file cannot be read.
Scenario load_scenario_parameter(const ros::NodeHandle& private_nh);

/// A parameter of the node, or `fallback` when it is not set.
template <class T>
T parameter(const ros::NodeHandle& nh, const std::string& name, T fallback) {
  nh.param(name, fallback, fallback);
  return fallback;
}

/// ~robots: one name per scenario robot (the topic namespace /<name>/...); default robot0, robot1, ...
/// Throws InvalidInput when the count does not match or a name is not a valid ROS name.
std::vector<std::string> robot_names_parameter(const ros::NodeHandle& private_nh, std::size_t count);

}  // namespace mrtt::ros_io
