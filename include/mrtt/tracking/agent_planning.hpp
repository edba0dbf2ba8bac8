#pragma once
/// What the two robot agents (robot_agent.hpp, robot_scan_agent.hpp) share: the checks of a
/// robot and its settings, and one run of its own planner over the targets it plans on.

#include <optional>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/tracking/planner.hpp"

namespace mrtt {

struct RobotAgentSettings {
  Algorithm algorithm = Algorithm::distributed_greedy;  ///< gather, distributed_greedy or auction
  std::optional<int> hops{};        ///< deliveries a message or measurement travels (≥ 1); none: unlimited
  std::optional<int> max_rounds{};  ///< planning rounds before the robot goes idle; none: the algorithm's bound
  /// The radio's drop probability (its communication section's), in [0, 1]: above 0 the planner
  /// runs the drop-aware protocol (RobotPlannerSettings::drop_probability), as simulate_network's do.
  double drop_probability = 0.0;
};

/// `robot`, when `fleet` has it and `settings` are in range (InvalidInput naming `robot`,
/// `algorithm`, `hops`, `max_rounds` or `drop_probability`).
int checked_agent(const Instance& fleet, int robot, const RobotAgentSettings& settings);

/// Robot `robot` of `fleet` at `pose` planning on `targets` with its own planner.
class AgentPlanning {
 public:
  AgentPlanning(const Instance& fleet, int robot, const Pose& pose, std::vector<Estimate> targets,
                const RobotAgentSettings& settings);

  RobotPlanner& planner() { return planner_; }
  const RobotPlanner& planner() const { return planner_; }
  /// Its decision's command, or idle_action on its own targets given the targets it knows
  /// uncovered (none known: any target).
  RobotCommand command(std::span<const int> uncovered) const;

 private:
  AgentPlanning(RobotView view, const RobotAgentSettings& settings);

  int robot_;
  Instance own_;  ///< the step as this robot knows it: itself and its targets
  RobotPlanner planner_;
};

}  // namespace mrtt
