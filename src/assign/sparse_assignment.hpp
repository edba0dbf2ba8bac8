#pragma once
/// Assignments on the sparse quality table: an entry per covered target, completed to a team
/// (the sparse greedy and optimum).

#include <span>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"

namespace mrtt::detail {

/// The robots that complete target j's entry to a team of n: n − |T| robots per target, at
/// [j·n, j·n + n − |T|) of a target-major list of n slots (-1 where unused).
using Fillers = std::vector<int>;

/// Fillers for the chosen entries (entry_of_target[j], -1: none), target by target in increasing
/// order: the lowest robots that are no chosen entry's sensing member, not yet a filler and out
/// of the target's reach (when every free robot is in reach, the lowest free one). The caller
/// guarantees n robots per chosen entry: n · (chosen entries) ≤ N.
Fillers lowest_fillers(const SparseQualityTable& table, std::span<const int> entry_of_target);

/// The assignment of the chosen entries with their fillers (action 0): teams by target with
/// their robots increasing, the value summed in target order as the dense path does.
Assignment assignment_from_entries(const SparseQualityTable& table, std::span<const int> entry_of_target,
                                   const Fillers& fillers);

/// explain_uncovered_targets(assignment, instance) from the reach lists: UncoveredReason::nothing_in_reach
/// for each uncovered target whose list is empty, without testing every robot against it again
/// (O(uncovered)).
void explain_uncovered_targets(Assignment& assignment, const ReachLists& reach);

}  // namespace mrtt::detail
