#pragma once
/// The centralized greedy's strict order of (team, target) pairs (assign/greedy_order.hpp) on bids.

#include "assign/greedy_order.hpp"
#include "mrtt/decentralized/message.hpp"

namespace mrtt::detail {

inline bool precedes(const Bid& a, const Bid& b) {
  return greedy_precedes(a.quality, a.team, a.target, b.quality, b.team, b.target);
}

/// Whether two bids name the same (team, target).
inline bool same_pair(const Bid& a, const Bid& b) { return a.target == b.target && a.team == b.team; }

}  // namespace mrtt::detail
