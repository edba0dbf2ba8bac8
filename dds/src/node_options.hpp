#pragma once
/// What the DDS nodes share: their command line (the scenario, the robots' names, the frame,
/// the sensing limits, the DDS domain), a throttled log, and main()'s exit codes.

#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "online/node_overrides.hpp"

namespace mrtt::dds_io {

struct NodeOptions {
  std::string scenario;              ///< a scenario file, or a shipped name (resolve_scenario)
  std::vector<std::string> robots;   ///< one ROS name per scenario robot; default robot0, robot1, ...
  std::string frame_id = "world";
  online::SensingOverrides sensing{};  ///< --max-range, --fov
  std::optional<int> domain{};       ///< default: $ROS_DOMAIN_ID, else 0
};

/// Adds --scenario (required), --robots, --frame-id, --max-range, --fov and --domain.
void add_node_options(CLI::App& app, NodeOptions& options);

/// The scenario with the sensing limits given; InvalidInput naming the option when one is out of
/// range, as resolve_scenario's for the scenario itself.
/// The command-line option of a setting: "max_range" is --max-range.
std::string option_name(const char* field);
Scenario load_scenario(const NodeOptions& options);
/// The robots' names, InvalidInput naming --robots unless there is one per robot, each a ROS 2
/// name (segments of letters, digits and '_', not starting with a digit, separated by '/').
std::vector<std::string> robot_names(const NodeOptions& options, std::size_t count);
int domain(const NodeOptions& options);

/// Set by SIGINT and SIGTERM once run_node installed its handlers.
extern std::atomic<bool> stop_requested;
double wall_seconds();  ///< a steady clock

/// Logs one line "<node>: <text>" to stderr, at most once per `period` per call site.
class Throttle {
 public:
  explicit Throttle(double period = 5.0) : period_(period) {}
  void log(const char* node, const std::string& text);

 private:
  double period_;
  std::optional<double> last_{};
};

/// Parses the command line with `app`, then runs `run` until it returns; exit 0, or on a bad
/// command line or InvalidInput 2, IoError 4, another library error 1, each with its message.
int run_node(CLI::App& app, int argc, char** argv, const std::function<void()>& run);

}  // namespace mrtt::dds_io
