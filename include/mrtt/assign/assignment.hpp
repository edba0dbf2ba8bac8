#pragma once
/// The result of an assignment algorithm: which team, with which actions, tracks which target.

#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/assign/network_report.hpp"
#include "mrtt/assign/robustness.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt {

/// Which quality table an assignment was computed on (DESIGN.md §2's dense w(S, j), or the sparse
/// table of robots in reach, `sparse_quality_table.hpp`).
enum class TableKind { dense, sparse };

struct TeamAssignment {
  int target = 0;
  std::vector<int> robots{};   ///< increasing robot indices
  std::vector<int> actions{};  ///< action index of each robot, into its action set
  double quality = 0.0;      ///< w(robots, target)
};

struct Assignment {
  std::string algorithm;
  int team_size = 1;
  double value = 0.0;    ///< summed quality (for relaxed bounds: the bound)
  double seconds = 0.0;  ///< wall time, quality table included
  bool relaxed = false;  ///< true for upper bounds that are not feasible assignments
  std::optional<bool> proven_optimal;  ///< set by exact solvers: false when a time limit stopped the search
  std::optional<double> gap;           ///< relative gap to the best proven bound, when proven_optimal is set
  std::vector<TeamAssignment> teams;   ///< ordered by target
  std::vector<int> idle_robots;        ///< robots in no team
  std::vector<int> uncovered_targets;  ///< targets without a team
  std::optional<NetworkReport> network;  ///< set by the decentralized algorithms
  std::vector<Backup> backups{};         ///< robots beyond the primary teams (resilient algorithms), by target
  std::optional<Robustness> robustness{};  ///< set when attacks are given
  std::map<int, std::string> uncovered_reasons{};  ///< why an uncovered target has no team, e.g. "nothing in reach"
  TableKind quality_table = TableKind::dense;      ///< the table the algorithm ran on
};

/// Number of targets every feasible assignment covers: min(M, ⌊N / n⌋).
int covered_target_count(int robots, int targets, int team_size);

/// Assignment giving team `team_of_target[j]` (-1: none) its best joint action for each target j;
/// a team of quality 0 is not formed (DESIGN.md §7): its target stays uncovered, its robots idle.
Assignment assignment_from_teams(const QualityTable& table, std::span<const int> team_of_target);

/// The reason given for a target that no robot senses with any of its actions (DESIGN.md §7).
inline constexpr std::string_view nothing_in_reach = "nothing in reach";

/// Records `nothing_in_reach` in `uncovered_reasons` for every uncovered target of `assignment`
/// whose a priori mean is outside the sensing region of every robot after each of its actions.
/// A bound (`relaxed`) is left alone.
void explain_uncovered_targets(Assignment& assignment, const Instance& instance);

}  // namespace mrtt
