#pragma once
/// The exact optimum on the quality table.

#include <optional>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt {

struct OptimalOptions {
  std::optional<double> time_limit_seconds{};  ///< n ≥ 2 only; > 0 s; none: run to proven optimality
  int threads = 1;                           ///< MILP search threads (n ≥ 2)
};

/// Throws InvalidInput naming the option: threads outside [1, max_threads], or a time limit that is not > 0.
void validate(const OptimalOptions& options);

/// n = 1: a rectangular linear sum assignment on w(i, j), polynomial and always proven.
/// n ≥ 2: the weighted set-packing MILP (one binary per (team, target)) solved with CBC; a
/// time-limited run returns the best assignment found with proven_optimal false and its gap.
/// Options are validated for every n.
Assignment optimal(const QualityTable& table, const OptimalOptions& options = {});

}  // namespace mrtt
