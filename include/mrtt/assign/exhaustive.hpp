#pragma once
/// The paper's exhaustive-search baseline: every feasible assignment, each team with its best joint action.

#include <stop_token>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt {

/// Number of feasible assignments: C(M, K) · Π_{k<K} C(N − k·n, n), K = min(M, ⌊N/n⌋)
/// (which targets are covered, times the ordered choice of disjoint teams for them).
/// In floating point, since it overflows any integer quickly.
double count_assignments(int robots, int targets, int team_size);

/// Enumerates every feasible assignment on the table and keeps the first best one (depth-first,
/// targets in order, teams in lexicographic order). Refuses with LimitExceeded
/// (Limit::assignments), giving the count, when there are more than `max_combinations`
/// assignments (InvalidInput when that is not > 0); `optimal` finds the same value without
/// enumerating. Throws Stopped once `stop` is requested.
Assignment exhaustive(const QualityTable& table, double max_combinations = 1e9, std::stop_token stop = {});

}  // namespace mrtt
