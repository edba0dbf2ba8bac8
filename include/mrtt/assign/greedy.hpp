#pragma once
/// The paper's greedy assignment: Algorithm 1 (n = 1), Algorithm 2 (n = 2), Remark 1 (any n).

#include "mrtt/assign/assignment.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"

namespace mrtt {

/// Repeatedly takes the (team, target) of largest w among teams of unused robots and unused
/// targets, until every target has a team or fewer than n robots are left. A 1/(n+1)
/// approximation of the optimum for any metric.
///
/// Ties go to the lower team index (lexicographic robot order), then the lower target index.
/// Each target caches its best available team and is rescanned only when that team loses a
/// robot: O(C) for the first pass over the C = C(N, n)·M cells, plus O(C / M) per rescan and
/// O(M) per round — O(C·M) in the worst case, as the paper's algorithm, and close to O(C) in
/// practice since a round invalidates few targets' caches.
Assignment greedy(const QualityTable& table);

/// The same rounds on the sparse table, with the same value as on the dense table (ties:
/// src/assign/sparse_greedy.cpp); O(E log E + N) for E entries.
Assignment greedy(const SparseQualityTable& table);

}  // namespace mrtt
