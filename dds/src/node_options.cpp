#include "node_options.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <regex>

#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "participant.hpp"

namespace mrtt::dds_io {

std::atomic<bool> stop_requested{false};

void add_node_options(CLI::App& app, NodeOptions& options) {
  app.add_option("--scenario", options.scenario, "scenario file, or the name of a shipped one")->required();
  app.add_option("--robots", options.robots, "one name per scenario robot (default robot0 robot1 ...)");
  app.add_option("--frame-id", options.frame_id, "frame of the poses published");
  app.add_option("--max-range", options.sensing.max_range, "replaces the scenario's shared sensing range (m)");
  app.add_option("--fov", options.sensing.fov, "replaces the scenario's shared field of view (rad)");
  app.add_option("--domain", options.domain, "DDS domain id (default $ROS_DOMAIN_ID, else 0)");
}

std::string option_name(const char* field) {
  std::string option = std::string("--") + field;
  std::ranges::replace(option, '_', '-');
  return option;
}

Scenario load_scenario(const NodeOptions& options) {
  Scenario scenario = resolve_scenario(options.scenario);
  online::apply(options.sensing, scenario, option_name);
  return scenario;
}

std::vector<std::string> robot_names(const NodeOptions& options, std::size_t count) {
  std::vector<std::string> names = options.robots;
  if (names.empty())
    for (std::size_t i = 0; i < count; ++i) names.push_back("robot" + std::to_string(i));
  if (names.size() != count)
    throw InvalidInput("--robots", std::to_string(names.size()) + " names for " + std::to_string(count) + " robots");
  static const std::regex ros_name("[A-Za-z_][A-Za-z0-9_]*(/[A-Za-z_][A-Za-z0-9_]*)*");
  for (const std::string& name : names)
    if (!std::regex_match(name, ros_name))
      throw InvalidInput("--robots", "\"" + name + "\" is not a ROS 2 name (letters, digits, '_' and '/')");
  return names;
}

int domain(const NodeOptions& options) {
  if (!options.domain) return ros_domain_id();
  if (*options.domain < 0 || *options.domain > 232)
    throw InvalidInput("--domain", "not a domain id in [0, 232]: " + std::to_string(*options.domain));
  return *options.domain;
}

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void Throttle::log(const char* node, const std::string& text) {
  const double now = wall_seconds();
  if (last_ && now < *last_ + period_) return;
  last_ = now;
  std::fprintf(stderr, "%s: %s\n", node, text.c_str());
}

int run_node(CLI::App& app, int argc, char** argv, const std::function<void()>& run) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error) == 0 ? 0 : 2;
  }
  const char* node = app.get_name().c_str();
  std::signal(SIGINT, [](int) { stop_requested = true; });
  std::signal(SIGTERM, [](int) { stop_requested = true; });
  try {
    run();
    return 0;
  } catch (const Error& error) {
    std::fprintf(stderr, "%s: %s\n", node, error.what());
    if (dynamic_cast<const InvalidInput*>(&error)) return 2;
    return dynamic_cast<const IoError*>(&error) ? 4 : 1;
  }
}

}  // namespace mrtt::dds_io
