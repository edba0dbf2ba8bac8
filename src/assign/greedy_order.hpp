#pragma once
/// The greedy assignment's strict order of (team, target) pairs, the one definition behind the
/// dense and sparse greedy, the set packing's start and the decentralized algorithms: the larger
/// quality first, then the lower team, then the lower target.

#include <algorithm>
#include <compare>
#include <span>

namespace mrtt::detail {

/// A team by its index in a table whose teams are listed in lexicographic order (quality_table.hpp),
/// or by its robots: the two orders agree on teams of one size.
inline std::strong_ordering team_order(int a, int b) { return a <=> b; }
inline std::strong_ordering team_order(std::span<const int> a, std::span<const int> b) {
  return std::lexicographical_compare_three_way(a.begin(), a.end(), b.begin(), b.end());
}

/// Whether (team_a, target_a) of quality_a comes first in greedy order. Teams are indices or
/// robot lists (anything that converts to a span of robots), both of one kind.
template <class TeamA, class TeamB>
bool greedy_precedes(double quality_a, const TeamA& team_a, int target_a, double quality_b, const TeamB& team_b,
                     int target_b) {
  if (quality_a != quality_b) return quality_a > quality_b;
  if (const std::strong_ordering teams = team_order(team_a, team_b); teams != 0) return teams < 0;
  return target_a < target_b;
}

}  // namespace mrtt::detail
