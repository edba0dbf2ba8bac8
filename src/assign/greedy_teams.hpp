#pragma once
/// The greedy choice itself, on a bare weight table: shared by greedy() and by the set packing
/// solver, which starts its search from the greedy packing.

#include <span>
#include <vector>

namespace mrtt::detail {

/// Repeatedly takes the (team, target) of largest weight among teams of unused robots and
/// uncovered targets (ties: lower team, then lower target), at most `rounds` times or until no
/// pair is left. `members` holds teams × team_size robot indices below num_robots, `weight` the
/// teams × num_targets weights, both row-major. Returns the team per target, -1 when uncovered.
std::vector<int> greedy_teams(int num_robots, int num_targets, int team_size, std::span<const int> members,
                              std::span<const double> weight, int rounds);

}  // namespace mrtt::detail
