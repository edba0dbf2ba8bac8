#pragma once
/// The result of an assignment algorithm: which team, with which actions, tracks which target.

#include <map>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt {

/// Which quality table an assignment was computed on (DESIGN.md §2's dense w(S, j), or the sparse
/// table of robots in reach, `sparse_quality_table.hpp`).
enum class TableKind { dense, sparse };

/// What an algorithm's result is: a plan the robots can execute, how good it is known to be, or
/// a bound on every plan.
enum class AssignmentStatus {
  feasible,        ///< a plan, of no proven quality (greedy, random, the decentralized and resilient algorithms)
  proven_optimal,  ///< a plan proven optimal (optimal, exhaustive)
  time_limited,    ///< optimal's best plan when its time limit stopped the search; `gap` says how far it may be
  upper_bound,     ///< no plan: `value` bounds every plan's from above (relaxed-hungarian, lp-bound)
};

/// Why a target of `uncovered_targets` has no team.
enum class UncoveredReason {
  nothing_in_reach,  ///< no robot senses it with any of its actions (DESIGN.md §7)
};

struct TeamAssignment {
  int target = 0;
  std::vector<int> robots{};   ///< increasing robot indices
  std::vector<int> actions{};  ///< action index of each robot, into its action set
  double quality = 0.0;      ///< w(robots, target)
};

/// The teams an algorithm chose. What a layer adds (the decentralized network's accounting, the
/// resilient backups, a plan's robustness) is attached beside it by solve() (SolveResult).
struct Assignment {
  Algorithm algorithm = Algorithm::greedy;
  AssignmentStatus status = AssignmentStatus::feasible;
  int team_size = 1;
  double value = 0.0;    ///< summed quality (for an upper bound: the bound)
  double seconds = 0.0;  ///< wall time, quality table included
  double gap = 0.0;      ///< proven_optimal or time_limited: relative gap to the best proven bound
  std::vector<TeamAssignment> teams;   ///< ordered by target
  std::vector<int> idle_robots;        ///< robots in no team
  std::vector<int> uncovered_targets;  ///< targets without a team
  std::map<int, UncoveredReason> uncovered_reasons{};  ///< for the uncovered targets a reason is known for
  TableKind table_kind = TableKind::dense;             ///< the table the algorithm ran on

  /// Whether the robots can execute it (every status but upper_bound).
  bool is_plan() const { return status != AssignmentStatus::upper_bound; }
  /// Whether an exact solver ran: `gap` is then set.
  bool from_exact_solver() const { return status == AssignmentStatus::proven_optimal || status == AssignmentStatus::time_limited; }
};

/// Number of targets every feasible assignment covers: min(M, ⌊N / n⌋).
int covered_target_count(int robots, int targets, int team_size);

/// Assignment giving team `team_of_target[j]` (-1: none) its best joint action for each target j;
/// a team of quality 0 is not formed (DESIGN.md §7): its target stays uncovered, its robots idle.
Assignment assignment_from_teams(const QualityTable& table, std::span<const int> team_of_target);

/// Records UncoveredReason::nothing_in_reach in `uncovered_reasons` for every uncovered target of
/// `assignment` whose a priori mean is outside the sensing region of every robot after each of
/// its actions. A bound (upper_bound) is left alone.
void explain_uncovered_targets(Assignment& assignment, const Instance& instance);

}  // namespace mrtt
