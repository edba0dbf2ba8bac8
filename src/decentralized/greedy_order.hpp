#pragma once
/// The centralized greedy's strict order of (team, target) pairs (src/assign/greedy.cpp): the
/// larger quality first, then the lower team index — for teams of one size, the
/// lexicographically smaller robot list — then the lower target.

#include <algorithm>
#include <span>

namespace mrtt::detail {

inline bool greedy_precedes(double quality_a, std::span<const int> team_a, int target_a, double quality_b,
                            std::span<const int> team_b, int target_b) {
  if (quality_a != quality_b) return quality_a > quality_b;
  if (!std::ranges::equal(team_a, team_b)) return std::ranges::lexicographical_compare(team_a, team_b);
  return target_a < target_b;
}

}  // namespace mrtt::detail
