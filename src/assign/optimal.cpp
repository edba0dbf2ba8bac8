#include "mrtt/assign/optimal.hpp"

#include "mrtt/assign/lsap.hpp"
#include "mrtt/assign/set_packing.hpp"

namespace mrtt {

namespace {

/// n = 1: rows are robots (= teams), columns targets; the LSAP covers min(N, M) targets.
std::vector<int> linear_assignment_teams(const QualityTable& table) {
  const LinearAssignment lsap =
      solve_linear_assignment(table.quality, table.num_teams(), table.num_targets, Sense::maximize);
  std::vector<int> team_of_target(static_cast<std::size_t>(table.num_targets), -1);
  for (int t = 0; t < table.num_teams(); ++t)
    if (lsap.column_of_row[static_cast<std::size_t>(t)] >= 0)
      team_of_target[static_cast<std::size_t>(lsap.column_of_row[static_cast<std::size_t>(t)])] = t;
  return team_of_target;
}

SetPackingProblem set_packing_problem(const QualityTable& table) {
  return {table.num_robots, table.num_targets, table.team_size, table.members, table.quality};
}

}  // namespace

void validate(const OptimalOptions& options) { validate(SetPackingOptions{options.time_limit_seconds, options.threads}); }

Assignment optimal(const QualityTable& table, const OptimalOptions& options) {
  validate(options);
  Assignment result;
  if (table.team_size == 1) {
    result = assignment_from_teams(table, linear_assignment_teams(table));
    result.status = AssignmentStatus::proven_optimal;
  } else {
    const SetPackingSolution packing =
        solve_set_packing(set_packing_problem(table), {options.time_limit_seconds, options.threads});
    result = assignment_from_teams(table, packing.team_of_target);
    result.status = packing.proven_optimal ? AssignmentStatus::proven_optimal : AssignmentStatus::time_limited;
    result.gap = packing.gap();
  }
  result.algorithm = Algorithm::optimal;
  return result;
}

}  // namespace mrtt
