#include "decentralized/local_step.hpp"

#include <algorithm>
#include <cmath>

namespace mrtt::detail {

namespace {

/// Every increasing team of `size` among `robots` local robots that contains `self`, in
/// lexicographic order: the teams of size − 1 among the others (renumbered without `self`, an
/// order-keeping map), with `self` put in its place.
std::vector<int> teams_with(int self, int robots, int size) {
  if (size == 1) return {self};
  if (robots < size) return {};
  const std::size_t others = static_cast<std::size_t>(size - 1);
  const std::vector<int> without_self = enumerate_teams(robots - 1, size - 1);
  std::vector<int> members;
  members.reserve(without_self.size() / others * static_cast<std::size_t>(size));
  for (std::size_t first = 0; first < without_self.size(); first += others) {
    bool placed = false;
    for (std::size_t m = first; m < first + others; ++m) {
      const int other = without_self[m] < self ? without_self[m] : without_self[m] + 1;
      if (!placed && other > self) members.push_back(self), placed = true;
      members.push_back(other);
    }
    if (!placed) members.push_back(self);
  }
  return members;
}

}  // namespace


LocalStep local_step(const RobotView& view, const std::map<int, RobotState>& states) {
  std::vector<RobotSpec> robots;
  std::vector<int> fleet_index;
  for (const auto& [robot, state] : states) {
    fleet_index.push_back(robot);
    const DetectionModel& detection = state.region.detection;
    robots.push_back({.pose = state.pose, .sensor = state.sensor, .actions = state.actions,
                      .max_range = state.region.max_range, .fov = state.region.fov,
                      .detection_probability = detection.probability,
                      .edge_probability = std::isnan(detection.edge_probability)
                                              ? std::nullopt
                                              : std::optional<double>(detection.edge_probability)});
  }
  return {step_of(view.settings, std::move(robots), view.targets), std::move(fleet_index)};
}

RobotState own_state(const RobotView& view) {
  const RobotSpec& self = view.self;
  return {view.robot, 0, self.pose, self.sensor, sensing_region(self, view.settings.sensing), self.actions};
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

OwnedRows owned_rows(const RobotView& view, const std::map<int, RobotState>& states, int team_size) {
  OwnedRows owned{local_step(view, states), {}, {}};
  const std::vector<int>& fleet = owned.step.fleet_index;
  if (static_cast<int>(fleet.size()) < team_size) return owned;  // it can form no team
  const int self = owned.step.local_index(view.robot);
  const std::size_t n = static_cast<std::size_t>(team_size);
  const std::vector<int> candidates = teams_with(self, static_cast<int>(fleet.size()), team_size);
  std::vector<int> members;
  for (std::size_t first = 0; first < candidates.size(); first += n) {
    long long sum = 0;
    for (std::size_t k = 0; k < n; ++k) sum += fleet[static_cast<std::size_t>(candidates[first + k])];
    if (candidates[first + static_cast<std::size_t>(sum % team_size)] == self)
      members.insert(members.end(), candidates.begin() + static_cast<std::ptrdiff_t>(first),
                     candidates.begin() + static_cast<std::ptrdiff_t>(first + n));
  }
  owned.fleet_members.reserve(members.size());
  for (int r : members) owned.fleet_members.push_back(fleet[static_cast<std::size_t>(r)]);
  owned.rows = build_quality_rows(owned.step.instance, std::move(members));
  return owned;
}

Bid pair_bid(const OwnedRows& owned, int t, int target) {
  const std::span<const int> team = owned.fleet_team(t);
  Bid bid{.target = target, .team = {team.begin(), team.end()}, .quality = owned.rows.weight(t, target)};
  const auto actions = owned.rows.actions(t, target);
  bid.actions.assign(actions.begin(), actions.end());
  return bid;
}

Decision fleet_decision(const LocalStep& step, const TeamAssignment& team) {
  Decision decision{team.target, {}, team.actions, team.quality};
  for (int r : team.robots) decision.team.push_back(step.fleet_index[static_cast<std::size_t>(r)]);
  return decision;
}

}  // namespace mrtt::detail
