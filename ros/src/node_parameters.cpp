#include "node_parameters.hpp"

#include <ros/names.h>

#include "mrtt/error.hpp"
#include "online/node_overrides.hpp"

namespace mrtt::ros_io {

Scenario load_scenario_parameter(const ros::NodeHandle& private_nh) {
  std::string scenario;
  if (!private_nh.getParam("scenario", scenario))
    throw InvalidInput(private_nh.resolveName("scenario"), "not set (a scenario file or a shipped name)");
  Scenario resolved = resolve_scenario(scenario);
  online::SensingOverrides limits;
  double value = 0.0;
  if (private_nh.getParam("max_range", value)) limits.max_range = value;
  if (private_nh.getParam("fov", value)) limits.fov = value;
  online::apply(limits, resolved, [&](const char* field) { return private_nh.resolveName(field); });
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
