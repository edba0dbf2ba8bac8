#include "decentralized/local_step.hpp"

namespace mrtt::detail {

LocalStep local_step(const RobotView& view, std::span<const std::optional<RobotState>> states) {
  LocalStep step{view.step, {}, std::vector<int>(states.size(), -1)};
  step.instance.robots.clear();
  for (std::size_t r = 0; r < states.size(); ++r) {
    if (!states[r]) continue;
    step.local_index[r] = static_cast<int>(step.fleet_index.size());
    step.fleet_index.push_back(static_cast<int>(r));
    const RobotState& state = *states[r];
    step.instance.robots.push_back({.pose = state.pose, .sensor = state.sensor, .actions = state.actions,
                                    .max_range = state.region.max_range, .fov = state.region.fov});
  }
  return step;
}

RobotState own_state(const RobotView& view) {
  const RobotSpec& self = view.step.robots.front();
  return {view.robot, 0, self.pose, self.sensor, sensing_region(self, view.step.sensing), self.actions};
}

std::int64_t count_evaluations(const Instance& instance, const QualityTable& table) {
  std::int64_t total = 0;
  for (int t = 0; t < table.num_teams(); ++t) {
    std::int64_t joint = 1;
    for (int r : table.team(t)) joint *= static_cast<std::int64_t>(robot_actions(instance, r).size());
    total += joint;
  }
  return total * table.num_targets;
}

Decision fleet_decision(const LocalStep& step, const TeamAssignment& team) {
  Decision decision{team.target, {}, team.actions, team.quality};
  for (int r : team.robots) decision.team.push_back(step.fleet_index[static_cast<std::size_t>(r)]);
  return decision;
}

}  // namespace mrtt::detail
