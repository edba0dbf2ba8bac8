#include "mrtt/tracking/track_planning.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "mrtt/error.hpp"

namespace mrtt {

Plan plan_renamed(Plan plan, const std::vector<int>& chosen) {
  const auto track = [&](int target) { return chosen[static_cast<std::size_t>(target)]; };
  Assignment& a = plan.result.assignment;
  for (TeamAssignment& team : a.teams) team.target = track(team.target);
  for (Backup& backup : plan.result.backups) backup.target = track(backup.target);
  for (RobotCommand& command : plan.robots)
    if (command.target >= 0) command.target = track(command.target);
  for (int& target : a.uncovered_targets) target = track(target);
  std::map<int, UncoveredReason> reasons;
  for (const auto& [target, reason] : a.uncovered_reasons) reasons.emplace(track(target), reason);
  a.uncovered_reasons = std::move(reasons);
  return plan;
}

Plan plan_confirmed_first(std::span<const std::optional<Pose>> poses, std::span<const Track> tracks, bool search,
                          const TrackSubsetPlanner& plan_subset, const SecondPhaseRule& joins) {
  std::vector<int> confirmed, tentative;
  for (std::size_t k = 0; k < tracks.size(); ++k)
    (tracks[k].status == TrackStatus::confirmed ? confirmed : tentative).push_back(static_cast<int>(k));
  Plan plan = plan_subset(poses, confirmed);
  std::vector<std::optional<Pose>> idle(poses.begin(), poses.end());
  for (std::size_t r = 0; r < idle.size(); ++r)
    if (plan.robots[r].status != RobotStatus::idle ||
        (joins ? !joins(static_cast<int>(r), plan) : !plan.result.assignment.uncovered_targets.empty()))
      idle[r].reset();
  if (search || tentative.empty() || std::ranges::none_of(idle, [](const auto& pose) { return pose.has_value(); }))
    return plan;

  const Plan second = plan_subset(idle, tentative);
  Assignment& a = plan.result.assignment;
  const Assignment& b = second.result.assignment;
  for (std::size_t r = 0; r < plan.robots.size(); ++r)
    if (second.robots[r].status == RobotStatus::assigned) plan.robots[r] = second.robots[r];
  a.teams.insert(a.teams.end(), b.teams.begin(), b.teams.end());
  std::ranges::sort(a.teams, {}, &TeamAssignment::target);
  plan.result.backups.insert(plan.result.backups.end(), second.result.backups.begin(), second.result.backups.end());
  a.idle_robots = b.idle_robots;
  a.uncovered_targets.insert(a.uncovered_targets.end(), b.uncovered_targets.begin(), b.uncovered_targets.end());
  std::ranges::sort(a.uncovered_targets);
  a.uncovered_reasons.insert(b.uncovered_reasons.begin(), b.uncovered_reasons.end());
  a.value += b.value;
  if (plan.result.network && second.result.network) add_report(*plan.result.network, *second.result.network, true);
  plan.seconds += second.seconds;
  return plan;
}

Plan plan_tracks(Planner& planner, int step, std::span<const std::optional<Pose>> poses, std::span<const Track> tracks,
                 std::span<const Estimate> predicted, const SearchMap* search) {
  if (predicted.size() != tracks.size())
    throw InvalidInput("predicted", "one estimate per track: " + std::to_string(tracks.size()) + " tracks, " +
                                        std::to_string(predicted.size()) + " estimates");
  return plan_confirmed_first(poses, tracks, search != nullptr,
                              [&](std::span<const std::optional<Pose>> robots, const std::vector<int>& chosen) {
                                std::vector<Estimate> targets;
                                for (const int k : chosen) targets.push_back(predicted[static_cast<std::size_t>(k)]);
                                return plan_renamed(planner.plan(step, robots, targets, search), chosen);
                              });
}

}  // namespace mrtt
