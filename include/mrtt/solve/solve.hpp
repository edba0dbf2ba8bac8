#pragma once
/// One call from an instance to an assignment: builds the quality table and runs an algorithm.

#include <cstdint>
#include <optional>
#include <span>
#include <stop_token>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/assign/assignment.hpp"
#include "mrtt/decentralized/communication.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/solve/solve_result.hpp"

namespace mrtt {

struct SolveOptions {
  Algorithm algorithm = Algorithm::greedy;
  int threads = 1;                           ///< quality table and MILP; results do not depend on it
  /// Optimal with n ≥ 2: a wall-clock limit, > 0 seconds (InvalidInput otherwise, whichever
  /// algorithm runs); none: until proven optimal.
  std::optional<double> time_limit_seconds{};
  double max_combinations = 1e9;             ///< exhaustive refuses above this many assignments (> 0; inf: no limit)
  std::uint64_t seed = 1;                    ///< random
  std::size_t max_memory_bytes = 0;          ///< the quality table's (the sparse relaxed bound's rows', the decentralized network's) limit; 0: half the physical memory
  Communication communication{};             ///< the radio of the decentralized algorithms
  /// α robot failures (≥ 0): the resilient algorithms plan for them (none: 0), and every
  /// feasible result reports its robustness (exact up to max_removal_sets removal sets).
  std::optional<int> attacks{};
  /// The resilient algorithms refuse above this many evaluations (ResilientLimits; > 0).
  double max_evaluations = 1e7;
  /// The robustness is exact up to this many removal sets (> 0), the greedy attack's bound
  /// beyond (Robustness::attack_exact false); 10⁶ is about a second.
  double max_removal_sets = 1e6;
  /// The table greedy, optimal, lp-bound and relaxed-hungarian run on (the relaxed bound reads
  /// only its reach lists); none: sparse when every robot has a range and the sparse table is
  /// under a quarter of the dense one, else dense. The other algorithms always use the dense
  /// table (InvalidInput if sparse is asked of them).
  std::optional<TableKind> quality_table{};
  /// Once requested, the long parts (exhaustive, the resilient algorithms, the exact attack, the
  /// network's rounds) throw Stopped at their next check.
  std::stop_token stop{};
};

/// Validates the instance and the options (throws InvalidInput, for every limit not > 0 too), then
/// assigns. Throws LimitExceeded when the quality table (the sparse relaxed bound's kept rows, the
/// decentralized network)
/// is above max_memory_bytes, exhaustive above max_combinations or a resilient algorithm above
/// max_evaluations; Stopped once options.stop is requested. The assignment's `seconds` covers the quality table and the algorithm.
/// The table is rebuilt in the calling thread's table of its previous call (kept up to 64 MiB), so
/// repeated calls cost what a loop rebuilding one table in place costs.
SolveResult solve(const Instance& instance, const SolveOptions& options = {});

/// The algorithm on a quality table already built for `instance`, e.g. one reused across the
/// steps of a simulation. The instance is not validated again (the options are); the
/// assignment's `seconds` covers the algorithm.
SolveResult solve(const Instance& instance, const QualityTable& table, const SolveOptions& options = {});

/// One algorithm's outcome in a comparison: its result, or why it did not run.
struct AlgorithmRun {
  Algorithm algorithm;
  std::optional<SolveResult> result;
  std::string skipped;  ///< the refusal's message (LimitExceeded::what) when result is empty
};

/// The given algorithms (default: the centralized ones) on one instance, in that order, sharing
/// one quality table (whose time each assignment's `seconds` includes). When options.quality_table
/// picks the sparse table (the rule of solve()), greedy, optimal and lp-bound share one sparse
/// table, relaxed-hungarian its reach lists (their time is in its `seconds`), and the other
/// algorithms the dense one; sparse asked of them is no error here. An algorithm that refuses
/// with LimitExceeded (exhaustive above max_combinations; greedy, optimal and lp-bound when the
/// sparse table is above max_memory_bytes) is skipped; every other error propagates.
std::vector<AlgorithmRun> solve_all(const Instance& instance, const SolveOptions& options = {},
                                    std::span<const Algorithm> algorithms = centralized_algorithms());

}  // namespace mrtt
