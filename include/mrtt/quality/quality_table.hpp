#pragma once
/// w(S, j): for every team S of n distinct robots and every target j, the best joint action
/// and the quality it attains (DESIGN.md §2). The input of every assignment algorithm.

#include <cstddef>
#include <span>
#include <vector>

#include "mrtt/problem/instance.hpp"

namespace mrtt {

struct QualityTableOptions {
  int threads = 1;            ///< worker threads; the table is identical for every count
  std::size_t max_bytes = 0;  ///< refuse larger tables before allocating; 0: half the physical memory
};

struct QualityTable {
  int team_size = 1;
  int num_robots = 0;
  int num_targets = 0;
  std::vector<int> members;       ///< robots of team t at [t·n, (t+1)·n), increasing; teams in lexicographic order
  std::vector<double> quality;    ///< w(t, j) at [t·M + j]
  std::vector<int> best_actions;  ///< each member's action index at [(t·M + j)·n + k]

  int num_teams() const { return num_robots == 0 ? 0 : static_cast<int>(members.size()) / team_size; }
  std::span<const int> team(int t) const {
    return {members.data() + static_cast<std::size_t>(t) * team_size, static_cast<std::size_t>(team_size)};
  }
  double weight(int t, int j) const { return quality[static_cast<std::size_t>(t) * num_targets + j]; }
  std::span<const int> actions(int t, int j) const {
    return {best_actions.data() + (static_cast<std::size_t>(t) * num_targets + j) * team_size,
            static_cast<std::size_t>(team_size)};
  }
};

/// Every team of `team_size` distinct robots as increasing indices, teams in lexicographic order,
/// flattened (the layout of QualityTable::members).
std::vector<int> enumerate_teams(int robots, int team_size);

/// Number of teams C(robots, team_size); throws InvalidInput if it does not fit in an int.
int count_teams(int robots, int team_size);

/// Bytes `build_quality_table` allocates for these sizes (saturates instead of overflowing).
std::size_t quality_table_bytes(int robots, int targets, int team_size);

/// Builds the table. Each (robot, action, target) information term is computed once; the joint
/// action search per (team, target) then costs Π|A_i| 2×2 evaluations without allocation.
/// Ties go to the lexicographically first joint action. Throws InvalidInput for an invalid
/// instance, LimitExceeded (Limit::memory_bytes) for a table above `max_bytes`.
QualityTable build_quality_table(const Instance& instance, const QualityTableOptions& options = {});

/// The same, rebuilt in place: reuses `table`'s buffers (and its team list when N and n are
/// unchanged), so a replanning loop allocates nothing after its first step.
void build_quality_table(const Instance& instance, QualityTable& table, const QualityTableOptions& options = {});

/// The rows of the given teams only (`members` laid out as QualityTable::members, each team
/// increasing, in any order), with the same doubles as the whole table's rows: a decentralized
/// planner computes just the teams it owns.
QualityTable build_quality_rows(const Instance& instance, std::vector<int> members, const QualityTableOptions& options = {});

}  // namespace mrtt
