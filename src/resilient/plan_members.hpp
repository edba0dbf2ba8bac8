#pragma once
/// A plan as the resilient code sees it: every robot-action of every covered target, primary or
/// backup alike, with its information term computed once, so that removing robots costs only the
/// affected targets' updates.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/resilient/robust_value.hpp"

namespace mrtt::detail {

struct Member {
  int target = 0;
  int robot = 0;
  int action = 0;
};

/// A plan's members per target: its primary team first, then its backups.
using Members = std::vector<std::vector<Member>>;

/// The members of `plan`, per target of `instance`.
Members members_of(const Instance& instance, const Assignment& plan);
/// Every target's members in one list, target by target.
std::vector<Member> flattened(const Members& members);

class PlanMembers {
 public:
  /// `members` in any order; each robot at most once.
  PlanMembers(const Instance& instance, std::span<const Member> members);
  PlanMembers(const Instance& instance, const Assignment& plan);

  int size() const { return static_cast<int>(members_.size()); }
  /// Members ordered by robot index.
  const Member& member(int m) const { return members_[static_cast<std::size_t>(m)]; }
  double value() const { return value_; }

  /// Σ_j q(S_j \ removed, j), `removed[m]` flagging member m.
  double value_without(const std::vector<char>& removed) const;
  /// The same when exactly the members in `removed` (indices, any order) are gone.
  double value_without(std::span<const int> removed) const;

 private:
  double target_quality(int target, const std::vector<char>& removed) const;

  const Instance* instance_;
  std::vector<Member> members_;
  std::vector<Eigen::Matrix2d> information_;          ///< of each member about its target
  std::vector<std::vector<int>> members_of_target_;   ///< member indices per target
  std::vector<double> quality_;                       ///< per target, nobody removed
  double value_ = 0.0;
  mutable std::vector<char> scratch_;
};

/// The exact worst case over sets of min(α, members) members (LimitExceeded above
/// `max_combinations` sets), and the greedy attacker's; see robust_value.hpp.
Attack worst_removal(const PlanMembers& plan, int attacks, double max_combinations);
Attack greedy_removal(const PlanMembers& plan, int attacks);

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
Assignment plan_from_members(const Instance& instance, const Members& team_of_target,
                             const std::string& algorithm);

}  // namespace mrtt::detail
