/// mrtt_planner: tracks the targets from the robots' measurements and assigns the robots with
/// actions at a fixed rate (docs/ros.md lists its topics and parameters). A scenario that tracks
/// detections gets the robots' scans on /<robot>/detections, runs the library's tracker on them
/// and publishes its tracks on /mrtt/tracks.

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <exception>
#include <optional>
#include <utility>

#include "markers.hpp"
#include "messages.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "online/node_overrides.hpp"
#include "mrtt/error.hpp"
#include "node_parameters.hpp"
#include "run_node.hpp"
#include "online/team_planner.hpp"

namespace mrtt::ros_io {
namespace {

// ~algorithm, ~team_size and ~metric override the scenario's tracker.
Scenario tracker_scenario(const ros::NodeHandle& private_nh) {
  Scenario scenario = load_scenario_parameter(private_nh);
  online::TrackerOverrides overrides;
  std::string name;
  if (private_nh.getParam("algorithm", name)) overrides.algorithm = name;
  if (private_nh.getParam("metric", name)) overrides.metric = name;
  int team_size = 0;
  if (private_nh.getParam("team_size", team_size)) overrides.team_size = team_size;
  online::apply(overrides, scenario, [&](const char* field) { return private_nh.resolveName(field); });
  return scenario;
}

// ~time_limit (s, default dt / 2): optimal returns the best assignment found by then, so that a
// plan is ready within its step.
online::TeamPlanner make_planner(const ros::NodeHandle& private_nh) {
  Scenario scenario = tracker_scenario(private_nh);
  const double pose_timeout = parameter(private_nh, "pose_timeout", 3.0 * scenario.dt);
  const double time_limit = parameter(private_nh, "time_limit", 0.5 * scenario.dt);
  if (!(time_limit > 0.0))
    throw InvalidInput(private_nh.resolveName("time_limit"), "must be > 0 seconds, got " + std::to_string(time_limit));
  return online::TeamPlanner(std::move(scenario), pose_timeout, time_limit);
}

class PlannerNode {
 public:
  PlannerNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
      : planner_(make_planner(private_nh)),
        names_(robot_names_parameter(private_nh, scenario().fleet.robots.size())),
        frame_id_(parameter<std::string>(private_nh, "frame_id", "world")),
        detections_(tracks_detections(scenario())) {
    ros::NodeHandle mrtt_nh(nh, "mrtt");
    for (std::size_t i = 0; i < names_.size(); ++i) {
      odometry_.push_back(nh.subscribe<nav_msgs::Odometry>(
          names_[i] + "/odom", 10, [this, i](const nav_msgs::Odometry::ConstPtr& m) { on_odometry(static_cast<int>(i), *m); }));
      commands_.push_back(nh.advertise<geometry_msgs::Twist>(names_[i] + "/cmd_vel", 1));
      if (detections_)
        scans_.push_back(nh.subscribe<mrtt_ros::Detections>(
            names_[i] + "/detections", 10, [this, i](const mrtt_ros::Detections::ConstPtr& m) { on_scan(static_cast<int>(i), *m); }));
    }
    if (detections_) tracks_ = mrtt_nh.advertise<mrtt_ros::Tracks>("tracks", 10);
    else measurements_ = mrtt_nh.subscribe("measurements", 100, &PlannerNode::on_measurement, this);
    priors_ = mrtt_nh.subscribe("priors", 1, &PlannerNode::on_priors, this);
    if (!detections_) estimates_ = mrtt_nh.advertise<mrtt_ros::TargetEstimates>("estimates", 10);
    assignment_ = mrtt_nh.advertise<mrtt_ros::Assignment>("assignment", 10, /*latch=*/true);
    markers_ = mrtt_nh.advertise<visualization_msgs::MarkerArray>("markers", 10);
    const double rate = parameter(private_nh, "rate", 1.0 / scenario().dt);
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), &PlannerNode::on_timer, this);
    ROS_INFO("mrtt_planner: %zu robots, %zu targets, %s with teams of %d, planning at %.3g Hz", names_.size(),
             scenario().world.targets.size(), std::string(to_string(scenario().tracker.algorithm)).c_str(),
             scenario().tracker.team_size, rate);
  }

 private:
  const Scenario& scenario() const { return planner_.scenario(); }

  void on_odometry(int robot, const nav_msgs::Odometry& message) {
    if (!planner_.roster().report(robot, to_pose(message), ros::Time::now().toSec()))
      ROS_WARN_THROTTLE(5.0, "mrtt_planner: dropped a non-finite pose of %s", names_[static_cast<std::size_t>(robot)].c_str());
  }

  void on_measurement(const mrtt_ros::Measurement::ConstPtr& message) {
    const auto name = std::find(names_.begin(), names_.end(), message->robot);
    std::optional<TargetObservation> measurement;
    if (name != names_.end()) measurement = to_observation(*message, static_cast<int>(name - names_.begin()));
    const FuseResult result = measurement ? planner_.receive(*measurement) : FuseResult::malformed;
    if (result == FuseResult::malformed)
      ROS_WARN_THROTTLE(5.0, "mrtt_planner: dropped a malformed measurement (robot \"%s\", target %u, kind %u)",
                        message->robot.c_str(), message->target, message->kind);
    else if (result == FuseResult::out_of_order)
      ROS_WARN_THROTTLE(5.0, "mrtt_planner: dropped an out-of-order measurement of target %u by %s (stamp %.3f)",
                        message->target, message->robot.c_str(), message->header.stamp.toSec());
  }

  // Robot `robot`'s scan, from its own topic (the message must name the same robot).
  void on_scan(int robot, const mrtt_ros::Detections& message) {
    const std::string& name = names_[static_cast<std::size_t>(robot)];
    std::optional<Scan> scan = to_scan(message, sensing_region(scenario(), robot));
    try {
      if (!scan) throw InvalidInput("kind", "unknown sensor kind " + std::to_string(message.kind));
      if (scan->robot != robot || (!message.robot.empty() && message.robot != name))
        throw InvalidInput("robot_index", "names robot " + std::to_string(message.robot_index) + " \"" + message.robot +
                                              "\", on " + name + "'s topic");
      if (planner_.receive(message.header.stamp.toSec(), std::move(*scan)) == online::ScanResult::duplicate)
        ROS_WARN_THROTTLE(5.0, "mrtt_planner: dropped a second scan of %s for one step (stamp %.3f)", name.c_str(),
                          message.header.stamp.toSec());
    } catch (const InvalidInput& error) {
      ++malformed_scans_;
      ROS_WARN_THROTTLE(5.0, "mrtt_planner: dropped a malformed scan of %s: %s", name.c_str(), error.what());
    }
  }

  // The targets' priors, which the bank starts from at the first plan.
  void on_priors(const mrtt_ros::TargetEstimates& message) {
    try {
      planner_.set_priors(to_estimates(message));
    } catch (const InvalidInput& error) {
      ROS_WARN_THROTTLE(5.0, "mrtt_planner: dropped the priors: %s", error.what());
    }
  }

  void on_timer(const ros::TimerEvent&) {
    if (!planner_.has_priors()) {
      ROS_INFO_THROTTLE(5.0, "mrtt_planner: waiting for the targets' priors on mrtt/priors");
      return;
    }
    const ros::Time now = ros::Time::now();
    try {
      const online::TeamPlan plan = planner_.plan(now.toSec());
      for (std::size_t i = 0; i < commands_.size(); ++i) commands_[i].publish(to_twist(plan.commands[i]));
      assignment_.publish(to_message(plan, names_, now));
      if (detections_) {
        publish_tracks(plan, now);
        return;
      }
      const std::vector<Estimate> estimates = planner_.targets()->predicted(now.toSec());
      estimates_.publish(to_message(estimates, now, frame_id_));
      markers_.publish(plan_markers(scenario(), plan, planner_.roster(), estimates, now, frame_id_));
    } catch (const std::exception& error) {
      ROS_ERROR_THROTTLE(5.0, "mrtt_planner: planning failed, robots not commanded this step: %s", error.what());
    }
  }

  // The tracks after each step of scans this plan fused, stamped with the step's stamp, and the
  // picture: the plan's tracks predicted to its horizon, their status and ids, the last scan.
  void publish_tracks(const online::TeamPlan& plan, const ros::Time& now) {
    for (const online::FusedStep& step : plan.fused) {
      ros::Time stamp;
      stamp.fromSec(step.stamp);
      tracks_.publish(to_message(step.tracks, planner_.scan_counts(), malformed_scans_, stamp, frame_id_));
    }
    visualization_msgs::MarkerArray markers = plan_markers(scenario(), plan, planner_.roster(), plan.predicted, now, frame_id_);
    markers.markers.push_back(scan_marker(planner_.last_scans(), now, frame_id_));
    markers_.publish(markers);
  }

  online::TeamPlanner planner_;
  std::vector<std::string> names_;
  std::string frame_id_;
  bool detections_;  ///< tracks_detections: scans in, tracks out
  int malformed_scans_ = 0;
  std::vector<ros::Subscriber> odometry_{}, scans_{};
  std::vector<ros::Publisher> commands_{};
  ros::Subscriber measurements_{}, priors_{};
  ros::Publisher estimates_{}, assignment_{}, markers_{}, tracks_{};
  ros::Timer timer_{};
};

}  // namespace
}  // namespace mrtt::ros_io

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_planner");
  return mrtt::ros_io::run_node<mrtt::ros_io::PlannerNode>("mrtt_planner");
}
