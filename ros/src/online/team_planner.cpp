#include "team_planner.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "mrtt/error.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/track_planning.hpp"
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
      planner_(planning_instance(scenario_), settings(scenario_, time_limit_seconds)),
      scans_(scenario_.dt) {
  validate(scenario_);
  require_supported_detections(scenario_);
  if (tracks_detections(scenario_) && scenario_.fleet.communication)
    throw InvalidInput("communication", "with detections a decentralized team runs one mrtt_robot per robot, not the planner");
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

ScanResult TeamPlanner::receive(double stamp, Scan scan) {
  if (scan.robot < 0 || scan.robot >= roster_.size())
    throw InvalidInput("scan.robot", std::to_string(scan.robot) + " is not one of the " + std::to_string(roster_.size()) + " robots");
  if (!std::isfinite(stamp)) throw InvalidInput("scan.stamp", "not finite");
  validate_scans({scan});
  return scans_.receive(stamp, std::move(scan));
}

mrtt::Plan TeamPlanner::plan_tracks(double now, std::span<const std::optional<Pose>> poses, TeamPlan& plan) {
  if (!tracker_) {
    if (priors_.empty()) throw InvalidInput("priors", "none received yet: the tracker's known tracks start from them");
    tracker_.emplace(association_settings(scenario_), known_tracks(scenario_, priors_), now);
    priors_.clear();
    scans_.start_at(now);
  }
  for (ScanStep& step : scans_.take_ready(roster_.up_robots(now), now)) {
    tracker_->step(step.stamp, step.scans);
    plan.fused.push_back({step.stamp, tracker_->tracks()});
    ++steps_fused_;
    scans_fused_ += static_cast<int>(step.scans.size());
    last_scans_ = std::move(step.scans);
  }
  plan.tracks = tracker_->tracks();
  plan.predicted = tracker_->predicted(std::max(now + scenario_.dt, tracker_->time()));
  return mrtt::plan_tracks(planner_, ++step_, poses, plan.tracks, plan.predicted);
}

TeamPlan TeamPlanner::plan(double now) {
  TeamPlan plan{.time = now};
  std::vector<std::optional<Pose>> poses(scenario_.fleet.robots.size());
  for (int i = 0; i < roster_.size(); ++i)
    if (roster_.up(i, now)) poses[static_cast<std::size_t>(i)] = roster_.pose(i);
  mrtt::Plan core;
  if (tracks_detections(scenario_)) {
    core = plan_tracks(now, poses, plan);
  } else {
    if (!targets_) {
      if (priors_.empty()) throw InvalidInput("priors", "none received yet: the bank starts from them");
      targets_.emplace(tracker_models(scenario_), std::move(priors_), scenario_.fleet.sensor_noise, scenario_.dt, now);
    }
    targets_->fuse(pending_);
    pending_.clear();
    plan.predicted = targets_->predicted(now + scenario_.dt);
    core = planner_.plan(++step_, poses, plan.predicted);
  }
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
