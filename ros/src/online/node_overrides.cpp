#include "node_overrides.hpp"

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt::online {

void apply(const SensingOverrides& overrides, Scenario& scenario, const SettingName& name_of) {
  const auto limit = [&](const char* field, const std::optional<double>& value, double& target) {
    if (!value) return;
    target = *value;
    try {
      validate_sensing(scenario.sensing, "sensing");
    } catch (const InvalidInput& error) {
      throw InvalidInput(name_of(field), error.problem());
    }
  };
  limit("max_range", overrides.max_range, scenario.sensing.max_range);
  limit("fov", overrides.fov, scenario.sensing.fov);
}

void apply(const TrackerOverrides& overrides, Scenario& scenario, const SettingName& name_of) {
  TrackerSettings& tracker = scenario.tracker;
  if (overrides.algorithm) {
    const std::optional<Algorithm> algorithm = parse_algorithm(*overrides.algorithm);
    if (!algorithm) throw InvalidInput(name_of("algorithm"), "unknown algorithm " + *overrides.algorithm);
    tracker.algorithm = *algorithm;
  }
  if (overrides.metric) {
    const std::optional<Metric> metric = parse_metric(*overrides.metric);
    if (!metric) throw InvalidInput(name_of("metric"), "unknown metric " + *overrides.metric);
    tracker.metric = *metric;
  }
  if (overrides.team_size) tracker.team_size = *overrides.team_size;
}

}  // namespace mrtt::online
