#include "team_planner.hpp"

#include <utility>

#include "mrtt/error.hpp"
#include "priors.hpp"

namespace mrtt::online {

namespace {

PlannerSettings settings(const Scenario& scenario, std::optional<double> time_limit_seconds) {
  PlannerSettings settings = planner_settings(scenario);
  settings.execution.time_limit_seconds = time_limit_seconds;
  return settings;
}

}  // namespace

TeamPlanner::TeamPlanner(Scenario scenario, double pose_timeout, std::optional<double> time_limit_seconds)
    : scenario_(std::move(scenario)),
      roster_(static_cast<int>(scenario_.fleet.robots.size()), pose_timeout),
      planner_(planning_instance(scenario_), settings(scenario_, time_limit_seconds)) {
  validate(scenario_);
}

void TeamPlanner::set_priors(std::vector<Estimate> priors) {
  validate_priors(priors, scenario_.world.targets.size());
  priors_ = std::move(priors);
}

FuseResult TeamPlanner::receive(const TargetObservation& measurement) {
  if (!targets_) return FuseResult::out_of_order;  // before the clock started
  const FuseResult result = targets_->admissible(measurement);
  if (result == FuseResult::fused) pending_.push_back(measurement);
  return result;
}

TeamPlan TeamPlanner::plan(double now) {
  if (!targets_) {
    if (priors_.empty()) throw InvalidInput("priors", "none received yet: the bank starts from them");
    targets_.emplace(tracker_models(scenario_), std::move(priors_), scenario_.fleet.sensor_noise, scenario_.dt, now);
  }
  targets_->fuse(pending_);
  pending_.clear();

  TeamPlan plan{.time = now, .predicted = targets_->predicted(now + scenario_.dt)};
  std::vector<std::optional<Pose>> poses(scenario_.fleet.robots.size());
  for (int i = 0; i < roster_.size(); ++i)
    if (roster_.up(i, now)) poses[static_cast<std::size_t>(i)] = roster_.pose(i);
  mrtt::Plan core = planner_.plan(++step_, poses, plan.predicted);
  plan.assignment = std::move(core.result.assignment);
  plan.commands.resize(scenario_.fleet.robots.size());
  for (int i = 0; i < roster_.size(); ++i) {
    const RobotCommand& command = core.robots[static_cast<std::size_t>(i)];
    if (command.status == RobotStatus::failed) {
      plan.failed_robots.push_back(i);
    } else {
      plan.commands[static_cast<std::size_t>(i)] = planner_.action(i, command.action);
    }
  }
  return plan;
}

}  // namespace mrtt::online
