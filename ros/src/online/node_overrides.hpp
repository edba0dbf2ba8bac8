#pragma once
/// What the nodes of both families let a user override in the scenario (ROS 1 parameters such as
/// ~max_range, DDS node options such as --max-range), checked alike: an error names the setting
/// as the user gave it, through `name_of(field)`.

#include <functional>
#include <optional>
#include <string>

#include "mrtt/sim/scenario.hpp"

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

}  // namespace mrtt::online
