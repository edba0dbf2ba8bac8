#include "mrtt/assign/assignment.hpp"

#include <algorithm>

#include "mrtt/quality/team_quality.hpp"

namespace mrtt {

int covered_target_count(int robots, int targets, int team_size) { return std::min(targets, robots / team_size); }

Assignment assignment_from_teams(const QualityTable& table, std::span<const int> team_of_target) {
  Assignment result;
  result.team_size = table.team_size;
  std::vector<bool> busy(static_cast<std::size_t>(table.num_robots), false);
  for (int j = 0; j < table.num_targets; ++j) {
    const int t = team_of_target[static_cast<std::size_t>(j)];
    if (t < 0 || table.weight(t, j) == 0.0) {
      result.uncovered_targets.push_back(j);
      continue;
    }
    const std::span<const int> robots = table.team(t), actions = table.actions(t, j);
    for (int r : robots) busy[static_cast<std::size_t>(r)] = true;
    result.teams.push_back({j, {robots.begin(), robots.end()}, {actions.begin(), actions.end()}, table.weight(t, j)});
    result.value += table.weight(t, j);
  }
  for (int i = 0; i < table.num_robots; ++i)
    if (!busy[static_cast<std::size_t>(i)]) result.idle_robots.push_back(i);
  return result;
}

void explain_uncovered_targets(Assignment& assignment, const Instance& instance) {
  if (!assignment.is_plan() || assignment.uncovered_targets.empty()) return;
  const int N = static_cast<int>(instance.robots.size());
  for (const int j : assignment.uncovered_targets) {
    bool seen = false;
    for (int i = 0; i < N && !seen; ++i) seen = in_reach(instance, i, j);
    if (!seen) assignment.uncovered_reasons[j] = UncoveredReason::nothing_in_reach;
  }
}

}  // namespace mrtt
