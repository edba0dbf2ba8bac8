#pragma once
/// The exact optimum on the dense or the sparse quality table.

#include <optional>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"

namespace mrtt {

struct OptimalOptions {
  std::optional<double> time_limit_seconds{};  ///< n ≥ 2 only; > 0 s; none: run to proven optimality
  int threads = 1;                           ///< MILP search threads (n ≥ 2)
};

/// Throws InvalidInput naming the option: threads outside [1, max_threads], or a time limit that is not > 0.
void validate(const OptimalOptions& options);

/// n = 1: a rectangular linear sum assignment on w(i, j), polynomial and always proven.
/// n ≥ 2: the weighted set-packing MILP (one binary per (team, target)) solved with CBC; a
/// time-limited run returns the best assignment found, time_limited, with its gap.
/// Options are validated for every n.
Assignment optimal(const QualityTable& table, const OptimalOptions& options = {});

/// The same optimum on the sparse table, solved one conflict component at a time: components
/// (robots and targets linked through the entries) share no robot and no target, so with enough
/// robots to fill every entry (n · (targets with an entry) ≤ N, always for n = 1) the optimum is
/// the union of theirs; otherwise the fillers couple them through the robot count, and they are
/// solved as one problem with a row for it. n = 1: a maximum-weight matching per component
/// (max_weight_matching); n ≥ 2: the set-packing MILP per component (one binary per entry, a row
/// per sensing robot and per target) with CBC. Components run in parallel on `options.threads`;
/// the result does not depend on the count. The time limit bounds the whole call, as on the dense
/// table: the components share it, and one reached after it is left uncovered and unproven.
/// It is proven_optimal when every component was proven, and the gap is the summed bounds' over
/// the summed values. Equal in value to optimal() on the dense table.
Assignment optimal(const SparseQualityTable& table, const OptimalOptions& options = {});

}  // namespace mrtt
