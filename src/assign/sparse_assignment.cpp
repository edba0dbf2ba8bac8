#include "assign/sparse_assignment.hpp"

#include <algorithm>

#include "assign/free_robots.hpp"

namespace mrtt::detail {

Fillers lowest_fillers(const SparseQualityTable& table, std::span<const int> entry_of_target) {
  const std::size_t n = static_cast<std::size_t>(table.team_size);
  FreeRobots free(table.num_robots);
  for (const int e : entry_of_target)
    if (e >= 0)
      for (const int r : table.sensing(e)) free.take(r);
  Fillers fillers(static_cast<std::size_t>(table.num_targets) * n, -1);
  std::vector<int> chosen;
  for (int j = 0; j < table.num_targets; ++j) {
    const int e = entry_of_target[static_cast<std::size_t>(j)];
    if (e < 0) continue;
    chosen.clear();
    free.take_lowest(table.team_size - static_cast<int>(table.sensing(e).size()), table.in_reach(j), chosen);
    std::copy(chosen.begin(), chosen.end(), fillers.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(j) * n));
  }
  return fillers;
}

Assignment assignment_from_entries(const SparseQualityTable& table, std::span<const int> entry_of_target,
                                   const Fillers& fillers) {
  Assignment result;
  result.team_size = table.team_size;
  result.table_kind = TableKind::sparse;
  const std::size_t n = static_cast<std::size_t>(table.team_size);
  const std::size_t covered = static_cast<std::size_t>(std::count_if(entry_of_target.begin(), entry_of_target.end(), [](int e) { return e >= 0; }));
  result.teams.reserve(covered);  // allocated once: a grown array faults in its pages again
  std::vector<bool> busy(static_cast<std::size_t>(table.num_robots), false);
  std::vector<std::pair<int, int>> team;  // (robot, action)
  for (int j = 0; j < table.num_targets; ++j) {
    const int e = entry_of_target[static_cast<std::size_t>(j)];
    if (e < 0) {
      result.uncovered_targets.push_back(j);
      continue;
    }
    team.clear();
    const auto sensing = table.sensing(e), actions = table.actions(e);
    for (std::size_t k = 0; k < sensing.size(); ++k) team.emplace_back(sensing[k], actions[k]);
    for (std::size_t k = 0; k < n - sensing.size(); ++k) team.emplace_back(fillers[static_cast<std::size_t>(j) * n + k], 0);
    std::sort(team.begin(), team.end());
    TeamAssignment chosen{j, {}, {}, table.quality[static_cast<std::size_t>(e)]};
    for (const auto& [robot, action] : team) {
      chosen.robots.push_back(robot), chosen.actions.push_back(action);
      busy[static_cast<std::size_t>(robot)] = true;
    }
    result.value += chosen.quality;
    result.teams.push_back(std::move(chosen));
  }
  for (int i = 0; i < table.num_robots; ++i)
    if (!busy[static_cast<std::size_t>(i)]) result.idle_robots.push_back(i);
  return result;
}

void explain_uncovered_targets(Assignment& assignment, const ReachLists& reach) {
  if (!assignment.is_plan()) return;
  for (const int j : assignment.uncovered_targets)
    if (reach.first[static_cast<std::size_t>(j)] == reach.first[static_cast<std::size_t>(j) + 1])
      assignment.uncovered_reasons[j] = UncoveredReason::nothing_in_reach;
}

}  // namespace mrtt::detail
