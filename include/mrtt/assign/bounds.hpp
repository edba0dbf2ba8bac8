#pragma once
/// Upper bounds on the optimum, for judging how close an assignment is.

#include <cstddef>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"

namespace mrtt {

/// The paper's relaxed-Hungarian bound: a linear sum assignment whose rows are (team, joint
/// action) and columns targets, so a robot may take several actions at once (different rows
/// sharing robots). The result is an upper_bound; its teams may share robots.
///
/// The rows are never stored: streaming over all of them, each target keeps its M best rows,
/// which suffices (in an optimal relaxed assignment a target using a row outside its own top M
/// can swap to one of them that no other target uses), so the LSAP has at most M² rows.
/// With fewer than n·M robots it still covers every target, so it stays an upper bound.
Assignment relaxed_hungarian(const Instance& instance, int threads = 1);

/// The same bound from the robots in each target's reach (`reach_lists(instance)`), for sensors
/// of limited range, without the C(N, n) · Π|A| rows. Row (S, a) is worth
/// q_j(S ∩ R_j, a on S ∩ R_j) to target j. Its *class* for j is (T, a_T) = (S ∩ R_j, a on T); a
/// class holds Σ_X Π_{i∈X} |A_i| rows (X: the (n − |T|)-subsets of robots out of reach), and one
/// of at least M rows always has a row the other M − 1 targets leave unused. So the bound is
/// the matching where each target takes either its *free option* (the best row of such a class,
/// conflicting with nothing) or an *explicit* row of a smaller class (|T| = n, or for tiny N
/// also |T| < n, its rows listed), distinct explicit rows per target. Each target keeps only its
/// explicit rows worth more than its free option, its best 1 + (targets that may share one)
/// of them; the matching is max_weight_matching on those.
///
/// Weights are team_quality's doubles for the row, as the dense bound's; the value equals the
/// dense bound up to rounding in the summation. Teams: a free option's row is T with the
/// lowest robots out of reach (action 0), which another target's row may repeat (it is
/// relaxed); among rows of equal weight the choice may differ from the dense bound's. A target
/// with no row of positive weight gets no team and is listed uncovered (the dense LSAP gives it
/// an arbitrary row of weight 0). Throws InvalidInput for an invalid instance or reach lists
/// that validate(reach, instance) refuses, and LimitExceeded (Limit::memory_bytes) when the rows
/// it would keep need more than `max_bytes` (0: half the physical memory, as QualityTableOptions).
/// `threads` splits the targets; the result is the same for every count.
/// Cost: the sparse table's enumeration with every joint action kept (O(Σ_j Σ_{k≤n} C(|R_j|, k)
/// · A^k)), then the matching on O(Σ_j K_j) edges.
Assignment relaxed_hungarian(const Instance& instance, const ReachLists& reach, int threads = 1, std::size_t max_bytes = 0);

/// The LP relaxation of the set-packing MILP on w(S, j), solved with CLP: an upper_bound.
/// Equal to the optimum for n = 1 (the assignment polytope is integral).
Assignment lp_bound(const QualityTable& table);

/// The same LP relaxation written on the sparse table's entries: an upper_bound. Up to 2·10⁵
/// filler variables (one per entry short of n and robot out of its reach) it is the dense
/// lp_bound exactly; above, the fillers are pooled (n · (entries) ≤ N, as the robot rows imply),
/// which is never below the dense bound and equal to it unless filling is short of robots that
/// are not the entry's own.
Assignment lp_bound(const SparseQualityTable& table);

}  // namespace mrtt
