#pragma once
/// What the nodes of both families let a user override in the scenario (ROS 1 parameters such as
/// ~max_range, DDS node options such as --max-range), checked alike: an error names the setting
/// as the user gave it, through `name_of(field)`.

#include <functional>
#include <optional>
#include <string>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/robot_agent.hpp"
#include "robot_rounds.hpp"

namespace mrtt::online {

using SettingName = std::function<std::string(const char* field)>;

/// The shared sensing limits: max_range (m) and fov (rad) replace the scenario's (robots with
/// limits of their own keep them). InvalidInput naming the setting when one is out of range.
struct SensingOverrides {
  std::optional<double> max_range{}, fov{};
};
void apply(const SensingOverrides& overrides, Scenario& scenario, const SettingName& name_of);

/// The planner's tracker: algorithm, metric (by name) and team_size. InvalidInput naming the
/// setting for an unknown name (the team size is checked with the scenario, by the planner).
struct TrackerOverrides {
  std::optional<std::string> algorithm{}, metric{};
  std::optional<int> team_size{};
};
void apply(const TrackerOverrides& overrides, Scenario& scenario, const SettingName& name_of);

/// The robot node's agent: the scenario's algorithm, or `algorithm`, which must be decentralized
/// (gather, distributed-greedy, auction), with the hop limit and max_rounds of its communication.
RobotAgentSettings robot_agent_settings(const Scenario& scenario, const std::optional<std::string>& algorithm,
                                        const SettingName& name_of);

/// The robot node's rounds: round_period (default 0.008 s), step_deadline (0.8 dt) and
/// exchange_rounds (the hop limit, else one per other robot); InvalidInput naming the setting
/// unless the times are finite and > 0 and the rounds ≥ 1.
struct RoundOverrides {
  std::optional<double> round_period{}, step_deadline{};
  std::optional<int> exchange_rounds{};
};
RoundTiming round_timing(const Scenario& scenario, const RobotAgentSettings& agent, const RoundOverrides& overrides,
                         const SettingName& name_of);

}  // namespace mrtt::online
