#include "node_overrides.hpp"

#include <algorithm>
#include <cmath>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt::online {

void apply(const SensingOverrides& overrides, Scenario& scenario, const SettingName& name_of) {
  const auto limit = [&](const char* field, const std::optional<double>& value, double& target) {
    if (!value) return;
    target = *value;
    try {
      validate_sensing(scenario.fleet.sensing, "sensing");
    } catch (const InvalidInput& error) {
      throw InvalidInput(name_of(field), error.problem());
    }
  };
  limit("max_range", overrides.max_range, scenario.fleet.sensing.max_range);
  limit("fov", overrides.fov, scenario.fleet.sensing.fov);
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

RobotAgentSettings robot_agent_settings(const Scenario& scenario, const std::optional<std::string>& algorithm,
                                        const SettingName& name_of) {
  RobotAgentSettings settings{.algorithm = scenario.tracker.algorithm};
  if (algorithm) {
    const std::optional<Algorithm> parsed = parse_algorithm(*algorithm);
    if (!parsed) throw InvalidInput(name_of("algorithm"), "unknown algorithm " + *algorithm);
    settings.algorithm = *parsed;
  }
  if (!is_decentralized(settings.algorithm))
    throw InvalidInput(name_of("algorithm"), std::string(to_string(settings.algorithm)) +
                                                 " is not decentralized (gather, distributed-greedy, auction)");
  if (scenario.fleet.communication) {
    settings.hops = scenario.fleet.communication->radio.hops;
    settings.max_rounds = scenario.fleet.communication->radio.max_rounds;
  }
  return settings;
}

RoundTiming round_timing(const Scenario& scenario, const RobotAgentSettings& agent, const RoundOverrides& overrides,
                         const SettingName& name_of) {
  const auto seconds = [&](const char* field, const std::optional<double>& value, double fallback) {
    const double chosen = value.value_or(fallback);
    if (!(chosen > 0.0) || !std::isfinite(chosen))
      throw InvalidInput(name_of(field), "must be a positive number of seconds, got " + std::to_string(chosen));
    return chosen;
  };
  const RoundTiming timing{
      .round_period = seconds("round_period", overrides.round_period, 0.008),
      .step_deadline = seconds("step_deadline", overrides.step_deadline, 0.8 * scenario.dt),
      .exchange_rounds = overrides.exchange_rounds.value_or(
          agent.hops.value_or(std::max(1, static_cast<int>(scenario.fleet.robots.size()) - 1)))};
  if (timing.exchange_rounds < 1)
    throw InvalidInput(name_of("exchange_rounds"), "must be ≥ 1, got " + std::to_string(timing.exchange_rounds));
  return timing;
}

}  // namespace mrtt::online
