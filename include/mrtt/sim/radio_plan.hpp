#pragma once
/// The decentralized closed loop's planning step (DESIGN.md §6): every robot up plans with its
/// own planner on its own estimates, and the planners talk over the simulated radio. The
/// simulator's decentralized step runs it; a robot alone on its machine runs a RobotAgent.

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/decentralized/communication.hpp"
#include "mrtt/tracking/planner.hpp"

namespace mrtt {

struct RadioPlan {
  Plan plan{};  ///< its network report names fleet robots
  /// The links (fleet robots, lower first, increasing) over which a planner's broadcast was lost.
  std::vector<std::array<int, 2>> dropped_links{};
  /// Per fleet robot: the targets it knows a team for (RobotPlanner::known_covered); none when down.
  std::vector<std::vector<int>> known_covered{};
};

/// The targets a robot left idle heads for (idle_action's uncovered targets).
enum class IdleTargets {
  assignment,  ///< those the assignment leaves uncovered, a fact of the whole team
  known,       ///< those it knows no team for: what a robot alone can know (the same on a
               ///< connected lossless graph without hop limit, RobotPlanner::known_covered)
};

/// Plans step `step` with `planner`'s fleet and settings (the algorithm: gather,
/// distributed-greedy or auction): every robot with a pose plans on its own a priori estimates,
/// `beliefs[i]` for fleet robot i, talking over `radio`, whose `links` (fleet indices) are the
/// step's graph; robots down are not in it. Each robot's command is its own decision; an
/// undecided or idle robot takes the idle policy on its own estimates, towards `idle` targets.
/// InvalidInput unless there
/// is one belief list per fleet robot, each as long as the first, and every link names two fleet
/// robots.
RadioPlan plan_over_radio(const Planner& planner, int step, std::span<const std::optional<Pose>> poses,
                          std::span<const std::vector<Estimate>> beliefs, const Communication& radio,
                          IdleTargets idle = IdleTargets::assignment);

}  // namespace mrtt
