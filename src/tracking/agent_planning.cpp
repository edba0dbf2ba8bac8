#include "mrtt/tracking/agent_planning.hpp"

#include <string>
#include <utility>

#include "mrtt/decentralized/communication.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

int checked_agent(const Instance& fleet, int robot, const RobotAgentSettings& settings) {
  if (robot < 0 || robot >= static_cast<int>(fleet.robots.size()))
    throw InvalidInput("robot", std::to_string(robot) + " is not in [0, " + std::to_string(fleet.robots.size()) + ")");
  if (!is_decentralized(settings.algorithm))
    throw InvalidInput("algorithm", std::string(to_string(settings.algorithm)) + " is not a decentralized algorithm");
  check_hop_or_round_limit(settings.hops, "hops");
  check_hop_or_round_limit(settings.max_rounds, "max_rounds");
  if (!(settings.drop_probability >= 0.0 && settings.drop_probability <= 1.0))  // NaN fails too
    throw InvalidInput("drop_probability", std::to_string(settings.drop_probability) + " is not in [0, 1]");
  return robot;
}

namespace {

RobotView view_at(const Instance& fleet, int robot, const Pose& pose, std::vector<Estimate> targets) {
  RobotView view = robot_view(fleet, robot);
  view.self.pose = pose;
  view.targets = std::move(targets);
  return view;
}

}  // namespace

AgentPlanning::AgentPlanning(const Instance& fleet, int robot, const Pose& pose, std::vector<Estimate> targets,
                             const RobotAgentSettings& settings)
    : AgentPlanning(view_at(fleet, robot, pose, std::move(targets)), settings) {}

AgentPlanning::AgentPlanning(RobotView view, const RobotAgentSettings& settings)
    : robot_(view.robot),
      own_(step_of(view.settings, {view.self}, view.targets)),
      planner_(settings.algorithm, std::move(view),
               RobotPlannerSettings{.hops = settings.hops, .max_rounds = settings.max_rounds, .drop_probability = settings.drop_probability}) {}

RobotCommand AgentPlanning::command(std::span<const int> uncovered) const {
  const Decision& chosen = planner_.decision();
  if (!chosen.idle()) return command_of(chosen, robot_);
  return {RobotStatus::idle, idle_action(own_, 0, uncovered), -1};
}

}  // namespace mrtt
