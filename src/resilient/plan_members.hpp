#pragma once
/// A plan as the resilient code sees it: every robot-action of every covered target, primary or
/// backup alike, with its information term computed once, so that removing robots costs only the
/// affected targets' updates.

#include <Eigen/Core>
#include <span>
#include <stop_token>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "mrtt/resilient/robust_value.hpp"

namespace mrtt::detail {

struct Member {
  int target = 0;
  int robot = 0;
  int action = 0;
};

/// A plan's members per target: its primary team first, then its backups.
using Members = std::vector<std::vector<Member>>;

/// The members of a plan and its backups, per target of `instance`.
Members members_of(const Instance& instance, const ResilientPlan& plan);
/// Every target's members in one list, target by target.
std::vector<Member> flattened(const Members& members);

class PlanMembers {
 public:
  /// `members` in any order; each robot at most once.
  PlanMembers(const Instance& instance, std::span<const Member> members);
  PlanMembers(const Instance& instance, const ResilientPlan& plan);

  int size() const { return static_cast<int>(members_.size()); }
  /// Members ordered by robot index.
  const Member& member(int m) const { return members_[static_cast<std::size_t>(m)]; }
  double value() const { return value_; }

  /// Σ_j q(S_j \ removed, j) when exactly the members in `removed` (indices, any order, each
  /// once) are gone; only the targets that lost a member are evaluated again.
  double value_without(std::span<const int> removed) const;

 private:
  /// Target j's quality without the members scratch_ flags.
  double target_quality(int target) const;

  const Instance* instance_;
  std::vector<Member> members_;
  std::vector<Eigen::Matrix2d> information_;          ///< of each member about its target
  std::vector<std::vector<int>> members_of_target_;   ///< member indices per target
  std::vector<double> quality_;                       ///< per target, nobody removed
  double value_ = 0.0;
  mutable std::vector<char> scratch_;           ///< per member: removed
  mutable std::vector<char> affected_;          ///< per target: lost a member
};

/// The exact worst case over sets of min(α, members) members (LimitExceeded above
/// `max_combinations` sets), and the greedy attacker's; see robust_value.hpp. Both throw
/// Stopped once `stop` is requested.
Attack worst_removal(const PlanMembers& plan, int attacks, double max_combinations, std::stop_token stop = {});
Attack greedy_removal(const PlanMembers& plan, int attacks, std::stop_token stop = {});

/// The evaluations (ResilientLimits) of adding `spares` backups one at a time, as backup_greedy
/// does, to a plan of `members` members on `covered` targets, robots having at most `actions`
/// actions: each candidate (spare left, covered target, action) builds the plan with it (its
/// members' terms and the covered targets' qualities) and attacks it greedily (α · members trial
/// removals).
double backup_evaluations(int members, int spares, int covered, int actions, int attacks);

/// backup_greedy's and resilient_greedy's evaluations, as they check them (robust_local_search
/// runs both).
double backup_greedy_evaluations(const Instance& instance, int attacks);
double resilient_greedy_evaluations(const Instance& instance, int attacks);

/// The most actions any robot of `instance` has.
int most_actions(const Instance& instance);

/// Throws LimitExceeded (Limit::evaluations) when `count` is above `max_evaluations` (InvalidInput
/// when that is not > 0): "<algorithm>: about <count> evaluations for N robots, M targets and
/// α = <α>, above the limit of <max_evaluations>".
void check_evaluations(const char* algorithm, double count, const Instance& instance, int attacks, double max_evaluations);

/// q of `target` from its surviving members' summed information: exactly 0 when they inform
/// nothing, where the update's round-off would leave ~1e-16 and make a team of quality 0 look useful.
double members_quality(const Instance& instance, int target, const Eigen::Matrix2d& information);

/// Whether `member`'s measurement tells its target anything (its target's mean inside the
/// sensing region of the post-action pose, and not at zero range).
bool informs(const Instance& instance, const Member& member);

/// The plan of `algorithm` whose covered target j has members `team_of_target[j]` (empty:
/// uncovered), its first `team_size` being the primary team and the rest backups; `value` is the
/// no-failure value, backups included. DESIGN.md §7's rule, for every resilient algorithm: a
/// backup that `informs` nothing is idle, and a target whose members together have quality 0 is
/// uncovered, its robots idle.
ResilientPlan plan_from_members(const Instance& instance, const Members& team_of_target, Algorithm algorithm);

}  // namespace mrtt::detail
