#include "node_parameters.hpp"

#include <ros/names.h>

#include "mrtt/error.hpp"

namespace mrtt::ros_io {

Scenario load_scenario_parameter(const ros::NodeHandle& private_nh) {
  std::string scenario;
  if (!private_nh.getParam("scenario", scenario))
    throw InvalidInput(private_nh.resolveName("scenario"), "not set (a scenario file or a shipped name)");
  Scenario resolved = resolve_scenario(scenario);
  SensingRegion& shared = resolved.fleet.sensing;
  const auto limit = [&](const char* name, double& field) {
    if (!private_nh.getParam(name, field)) return;
    try {
      validate_sensing(shared, "sensing");
    } catch (const InvalidInput& error) {
      throw InvalidInput(private_nh.resolveName(name), error.problem());
    }
  };
  limit("max_range", shared.max_range);
  limit("fov", shared.fov);
  return resolved;
}

std::vector<std::string> robot_names_parameter(const ros::NodeHandle& private_nh, std::size_t count) {
  std::vector<std::string> names;
  if (!private_nh.getParam("robots", names))
    for (std::size_t i = 0; i < count; ++i) names.push_back(std::string("robot") + std::to_string(i));
  const std::string where = private_nh.resolveName("robots");
  if (names.size() != count)
    throw InvalidInput(where, std::to_string(names.size()) + " names for " + std::to_string(count) + " robots");
  for (const std::string& name : names) {
    std::string error;
    if (!ros::names::validate(name, error)) throw InvalidInput(where, std::string("\"") + name + "\": " + error);
  }
  return names;
}

}  // namespace mrtt::ros_io
