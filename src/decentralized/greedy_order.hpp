#pragma once
/// The centralized greedy's strict order of (team, target) pairs (src/assign/greedy.cpp): the
/// larger quality first, then the lower team index — for teams of one size, the
/// lexicographically smaller robot list — then the lower target.

#include <algorithm>
#include <span>

#include "mrtt/decentralized/message.hpp"

namespace mrtt::detail {

inline bool greedy_precedes(double quality_a, std::span<const int> team_a, int target_a, double quality_b,
                            std::span<const int> team_b, int target_b) {
  if (quality_a != quality_b) return quality_a > quality_b;
  if (!std::ranges::equal(team_a, team_b)) return std::ranges::lexicographical_compare(team_a, team_b);
  return target_a < target_b;
}

inline bool precedes(const Bid& a, const Bid& b) {
  return greedy_precedes(a.quality, a.team, a.target, b.quality, b.team, b.target);
}

/// Whether two bids name the same (team, target).
inline bool same_pair(const Bid& a, const Bid& b) { return a.target == b.target && a.team == b.team; }

}  // namespace mrtt::detail
