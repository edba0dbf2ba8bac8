#pragma once
/// Plans that hold up when up to `attacks` = α robots fail after planning (DESIGN.md §8,
/// docs/resilience.md): primary teams of n for the covered targets, the spare robots as backups.

#include <stop_token>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/resilient/robustness.hpp"

namespace mrtt {

/// A resilient algorithm's plan: the primary teams, and the spare robots added as backups.
struct ResilientPlan {
  Assignment assignment;          ///< the primary teams; `value` is the value with no failure, backups included
  std::vector<Backup> backups{};  ///< by target, then robot
};

/// What bounds a resilient algorithm's work. Each counts its evaluations (a member's information
/// term, a target's quality, a trial removal of the greedy attacker; robust_optimal's own count
/// below) before it starts and refuses above max_evaluations with LimitExceeded
/// (Limit::evaluations): 10⁷ is about a second. A requested `stop` ends it with Stopped.
struct ResilientLimits {
  double max_evaluations = 1e7;
  std::stop_token stop{};
};

/// Zhou et al.'s "bait then greedy" (RA-L 2019) adapted to teams: the min(α, N − n·K) robots of
/// highest individual quality are set aside as baits, greedy forms the primary teams from the
/// others, then the baits join their best covered target with their best action and the other
/// spares are added as in backup_greedy. With α = 0 it is backup_greedy.
ResilientPlan resilient_greedy(const Instance& instance, const QualityTable& table, int attacks, const ResilientLimits& limits = {});

/// The paper's greedy for the primary teams; then, one at a time, the spare robot, covered
/// target and action whose addition as a backup most raises the greedy-attack value (ties: the
/// larger value with no failure, then the lower robot, target, action). Each spare added tries
/// every (spare left, covered target, action), so its evaluations grow as spares² · targets ·
/// actions · α · robots: 100 robots, 50 targets, n = 1 and α = 1 are about 10⁸.
ResilientPlan backup_greedy(const Instance& instance, const QualityTable& table, int attacks, const ResilientLimits& limits = {});

/// From the better of resilient_greedy and backup_greedy, first-improvement moves while the
/// worst case improves: a member's action, a backup to another covered target, two members of
/// different targets exchanged. The worst case is exact up to 10⁴ removal sets, the greedy attack
/// beyond. The covered targets are those of the start. It refuses when the two starts and one
/// pass of moves exceed max_evaluations, and makes at most 50 passes, fewer when the limit allows
/// fewer (each pass counted at its upper bound).
ResilientPlan robust_local_search(const Instance& instance, const QualityTable& table, int attacks,
                                  const ResilientLimits& limits = {});

/// The plan of largest robust value: every member set of every target with every joint action,
/// each kept only when no other is at least as good under every number of failures, then a
/// branch and bound over disjoint member sets. Throws LimitExceeded (Limit::evaluations) when
/// count_robust_evaluations exceeds limits.max_evaluations.
ResilientPlan robust_optimal(const Instance& instance, int attacks, const ResilientLimits& limits = {});

/// The evaluations robust_optimal makes: Σ over targets and member sets of joint actions × 2^members.
double count_robust_evaluations(const Instance& instance);

}  // namespace mrtt
