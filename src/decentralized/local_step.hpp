#pragma once
/// The step as one robot knows it: its view's settings and targets with the robots whose states
/// it holds, renumbered in increasing fleet order, so a team's local rows are the fleet table's
/// rows (the same doubles) and the local team order is the fleet's.

#include <algorithm>
#include <cstdint>
#include <map>
#include <span>
#include <vector>

#include "decentralized/greedy_order.hpp"
#include "mrtt/assign/assignment.hpp"
#include "mrtt/decentralized/message.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt::detail {

struct LocalStep {
  Instance instance;
  std::vector<int> fleet_index;  ///< of each local robot, increasing

  /// The local index of fleet robot `robot`, whose state is held.
  int local_index(int robot) const {
    return static_cast<int>(std::ranges::lower_bound(fleet_index, robot) - fleet_index.begin());
  }
};

LocalStep local_step(const RobotView& view, const std::map<int, RobotState>& states);

/// The view's own robot as a state (hops 0).
RobotState own_state(const RobotView& view);

/// Quality evaluations the rows of `table` cost: Σ over teams of Π |A_i|, times the targets.
std::int64_t count_evaluations(const Instance& instance, const QualityTable& table);

/// The rows of the teams a robot owns among the robots whose states it holds: team t belongs
/// to its member t[(Σ t) mod n] (fleet indices), which splits every fleet's table evenly.
struct OwnedRows {
  LocalStep step;
  QualityTable rows;  ///< in local indices; no teams when fewer than n states are held
  std::vector<int> fleet_members;  ///< the rows' teams in fleet indices, n per row

  std::span<const int> fleet_team(int t) const {
    const std::size_t n = static_cast<std::size_t>(rows.team_size);
    return {fleet_members.data() + static_cast<std::size_t>(t) * n, n};
  }
  /// Whether row t's pair with `target` comes before `bid` in greedy's order (no Bid is built:
  /// the protocols ask this for every owned pair, many rounds over).
  bool precedes(int t, int target, const Bid& bid) const {
    return greedy_precedes(rows.weight(t, target), fleet_team(t), target, bid.quality, bid.team, bid.target);
  }
};

OwnedRows owned_rows(const RobotView& view, const std::map<int, RobotState>& states, int team_size);

/// Row t's pair with `target` as a bid (fleet indices, the row's best joint action and w).
Bid pair_bid(const OwnedRows& owned, int t, int target);

/// A team of the local step's assignment as a decision, in fleet indices.
Decision fleet_decision(const LocalStep& step, const TeamAssignment& team);

}  // namespace mrtt::detail
