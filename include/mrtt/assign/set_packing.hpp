#pragma once
/// Exact (team, target) assignment as a weighted set packing, solved with COIN-OR CBC.

#include <optional>
#include <span>
#include <vector>

#include "mrtt/execution_settings.hpp"

namespace mrtt {

/// Weighted set packing of robot teams onto targets (DESIGN: exact optimum for team_size ≥ 2).
///
/// Choose exactly K = min(num_targets, num_robots / team_size) (team, target) pairs, each robot
/// in at most one chosen team and each target covered at most once, maximising the summed weight.
struct SetPackingProblem {
  int num_robots = 0;
  int num_targets = 0;
  int team_size = 1;
  std::span<const int> team_members;  ///< teams × team_size distinct robot indices, row-major
  std::span<const double> weight;     ///< teams × num_targets finite weights, row-major
};

struct SetPackingOptions {
  /// Wall-clock limit on the branch and bound, > 0 seconds; none: run to proven optimality. The LP
  /// relaxation and the greedy/local-search start always run first (≈0.5 s for 250k pairs),
  /// and CBC checks the clock only between nodes, so short limits overshoot by that much.
  std::optional<double> time_limit_seconds{};
  /// ≥ 1. Ignored when CBC lacks thread support, as Debian's libcbc 2.10 does.
  int threads = 1;
};

struct SetPackingSolution {
  std::vector<int> team_of_target;  ///< chosen team index per target, -1 when uncovered
  double value = 0.0;               ///< sum of chosen weights
  double bound = 0.0;               ///< best proven upper bound on the optimum
  bool proven_optimal = false;
  double gap() const;               ///< (bound - value) / max(|value|, tiny), 0 when proven
};

/// Throws InvalidInput naming the option, as validate(ExecutionSettings): threads outside
/// [1, max_threads], or a time limit that is not > 0.
void validate(const SetPackingOptions& options);

/// Best packing found; proven optimal unless the time limit stopped the search. Deterministic:
/// the same input gives the same packing.
/// Throws InvalidInput on inconsistent input or options, and when the problem is infeasible (no
/// K robot-disjoint teams); SolverError when CBC or Clp fail, or no feasible packing was found
/// in time.
SetPackingSolution solve_set_packing(const SetPackingProblem& problem,
                                     const SetPackingOptions& options = {});

/// Optimal value of the LP relaxation (0 ≤ x ≤ 1), an upper bound on solve_set_packing's value:
/// each robot and target at most once, and all K pairs only when every target can be covered
/// (with fewer than n·M robots the cardinality row is dropped, as in DESIGN.md §2).
/// Throws like solve_set_packing.
double set_packing_lp_bound(const SetPackingProblem& problem);

}  // namespace mrtt
