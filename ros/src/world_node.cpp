/// mrtt_world: the simulator's world as a node. Robots follow /<robot>/cmd_vel (a base stops when
/// its command is older than ~command_timeout), targets move, and every robot the planner assigns
/// measures its target (docs/ros.md). With a scenario `communication` section the team is
/// decentralized: each robot measures the target its own /<robot>/team claims, on
/// /<robot>/measurements. A scenario that tracks detections (`association: gnn | jpda`) gets
/// every robot's scan instead, on /<robot>/detections: unlabelled, with misses and clutter.

#include <geometry_msgs/PoseArray.h>
#include <mrtt_ros/RobotTeam.h>
#include <std_msgs/Time.h>
#include <ros/ros.h>

#include <algorithm>
#include <optional>

#include "messages.hpp"
#include "mrtt/error.hpp"
#include "node_parameters.hpp"
#include "run_node.hpp"
#include "mrtt/sim/world.hpp"
#include "online/scan_queue.hpp"
#include "online/team_claims.hpp"

namespace mrtt::ros_io {
namespace {

// ~command_timeout (s, default 2 dt): a base stops when its last cmd_vel is older.
double command_timeout_parameter(const ros::NodeHandle& private_nh, double dt) {
  const double timeout = private_nh.param("command_timeout", 2.0 * dt);
  if (!(timeout > 0.0))
    throw InvalidInput(private_nh.resolveName("command_timeout"), "must be > 0 seconds, got " + std::to_string(timeout));
  return timeout;
}

class WorldNode {
 public:
  WorldNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
      : world_(load_scenario_parameter(private_nh)),
        names_(robot_names_parameter(private_nh, world_.robots().size())),
        frame_id_(private_nh.param<std::string>("frame_id", "world")),
        command_timeout_(command_timeout_parameter(private_nh, world_.scenario().dt)),
        decentralized_(world_.scenario().fleet.communication.has_value()),
        detections_(tracks_detections(world_.scenario())),
        commands_(names_.size()),
        claims_(static_cast<int>(names_.size()), static_cast<int>(world_.targets().size()), command_timeout_) {
    online::require_supported_detections(world_.scenario());
    ros::NodeHandle mrtt_nh(nh, "mrtt");
    for (std::size_t i = 0; i < names_.size(); ++i) {
      odometry_.push_back(nh.advertise<nav_msgs::Odometry>(names_[i] + "/odom", 10));
      if (detections_) scans_.push_back(nh.advertise<mrtt_ros::Detections>(names_[i] + "/detections", 10));
      command_subscribers_.push_back(nh.subscribe<geometry_msgs::Twist>(names_[i] + "/cmd_vel", 1, [this, i](const geometry_msgs::Twist::ConstPtr& m) {
        commands_[i] = {to_action(*m), ros::Time::now()};
      }));
      if (!decentralized_) continue;
      team_subscribers_.push_back(nh.subscribe<mrtt_ros::RobotTeam>(
          names_[i] + "/team", 10, [this, i](const mrtt_ros::RobotTeam::ConstPtr& m) { on_team(i, *m); }));
      robot_measurements_.push_back(nh.advertise<mrtt_ros::Measurement>(names_[i] + "/measurements", 10));
    }
    // When the world starts moving: the radio and the tracks' check count the steps from it.
    world_start_ = mrtt_nh.advertise<std_msgs::Time>("world_start", 1, /*latch=*/true);
    if (!decentralized_) assignment_ = mrtt_nh.subscribe("assignment", 10, &WorldNode::on_assignment, this);
    measurements_ = mrtt_nh.advertise<mrtt_ros::Measurement>("measurements", 100);
    // The trackers' priors, as a deployment would supply them: this world's own draw of them.
    priors_ = mrtt_nh.advertise<mrtt_ros::TargetEstimates>("priors", 1, /*latch=*/true);
    priors_.publish(to_message(world_.initial_estimates(), ros::Time::now(), frame_id_));
    truth_ = mrtt_nh.advertise<geometry_msgs::PoseArray>("ground_truth", 10);
    timer_ = nh.createTimer(ros::Duration(world_.scenario().dt), &WorldNode::on_timer, this);
    ROS_INFO("mrtt_world: scenario %s, %zu robots, %zu targets, dt %.3g s; waiting for the %s", world_.scenario().name.c_str(),
             names_.size(), world_.targets().size(), world_.scenario().dt,
             decentralized_ ? "robots' first team (decentralized)" : "planner's first assignment");
  }

 private:
  // The teams measure their targets in the assignment's order, as in the simulator.
  void on_assignment(const mrtt_ros::Assignment::ConstPtr& message) {
    teams_.clear();
    for (const mrtt_ros::Team& team : message->teams) {
      TeamAssignment& measuring = teams_.emplace_back(TeamAssignment{.target = static_cast<int>(team.target)});
      for (const std::string& robot : team.robots) {
        const auto name = std::find(names_.begin(), names_.end(), robot);
        if (name != names_.end()) measuring.robots.push_back(static_cast<int>(name - names_.begin()));
      }
      if (measuring.target >= static_cast<int>(world_.targets().size())) teams_.pop_back();
    }
    start();
  }

  // Decentralized: robot i measures the target its own decision claims.
  void on_team(std::size_t robot, const mrtt_ros::RobotTeam& message) {
    std::vector<int> team;
    for (const std::string& member : message.team) {
      const auto name = std::find(names_.begin(), names_.end(), member);
      if (name != names_.end()) team.push_back(static_cast<int>(name - names_.begin()));
    }
    claims_.claim(static_cast<int>(robot), message.target, std::move(team), message.decided && message.quality > 0.0,
                  ros::Time::now().toSec());
    start();
  }

  void start() {
    if (start_) return;
    start_ = ros::Time::now();
    std_msgs::Time started;
    started.data = *start_;
    world_start_.publish(started);
    ROS_INFO("mrtt_world: first %s received, the world starts moving", decentralized_ ? "team" : "assignment");
  }

  // The world's clock: t = step · dt after the first assignment, so that every stamp is
  // consistent with the motion it describes.
  ros::Time stamp() const { return start_ ? *start_ + ros::Duration(world_.time()) : ros::Time::now(); }

  // The step's labelled measurements (association: known).
  void publish_measurements(const std::vector<TeamAssignment>& measuring) {
    for (TargetObservation m : world_.observe(measuring)) {
      m.stamp = (*start_ + ros::Duration(m.stamp)).toSec();
      const mrtt_ros::Measurement message = to_message(m, names_[static_cast<std::size_t>(m.robot)], frame_id_);
      measurements_.publish(message);
      if (decentralized_) robot_measurements_[static_cast<std::size_t>(m.robot)].publish(message);
    }
  }

  // Every robot up's scan of the step. measure: region (require_supported_detections): each scans its
  // whole region, whatever the teams.
  void publish_scans(const std::vector<TeamAssignment>& measuring) {
    for (const Scan& scan : world_.detect(measuring).scans) {
      const auto robot = static_cast<std::size_t>(scan.robot);
      scans_[robot].publish(to_message(scan, names_[robot], stamp(), frame_id_));
    }
  }

  void on_timer(const ros::TimerEvent&) {
    if (start_) {
      const ros::Time now = ros::Time::now();
      std::vector<Action> actions;
      for (const auto& [action, received] : commands_)
        actions.push_back((now - received).toSec() <= command_timeout_ ? action : Action{});
      world_.advance(actions);
      const std::vector<TeamAssignment> measuring = decentralized_ ? claims_.measuring(now.toSec()) : teams_;
      if (detections_) publish_scans(measuring);
      else publish_measurements(measuring);
    }
    const ros::Time now = stamp();
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (world_.up(static_cast<int>(i)))
        odometry_[i].publish(to_odometry(world_.robots()[i], now, frame_id_, names_[i] + "/base_link"));
    geometry_msgs::PoseArray truth;
    truth.header.stamp = now;
    truth.header.frame_id = frame_id_;
    for (std::size_t j = 0; j < world_.targets().size(); ++j) {
      if (detections_ && !world_.alive(static_cast<int>(j))) continue;  // the truth GOSPA scores against
      const Eigen::Vector2d& target = world_.targets()[j];
      geometry_msgs::Pose pose;
      pose.position.x = target.x();
      pose.position.y = target.y();
      pose.orientation.w = 1.0;
      truth.poses.push_back(pose);
    }
    truth_.publish(truth);
  }

  World world_;
  std::vector<std::string> names_;
  std::string frame_id_;
  double command_timeout_;
  bool decentralized_;
  bool detections_;  ///< tracks_detections: scans on /<robot>/detections, the live targets' truth
  std::vector<std::pair<Action, ros::Time>> commands_;  ///< each robot's last command and when it came
  online::TeamClaims claims_;       ///< decentralized: each robot's claimed team, and when
  std::vector<TeamAssignment> teams_{};
  std::optional<ros::Time> start_{};
  std::vector<ros::Publisher> odometry_{};
  std::vector<ros::Subscriber> command_subscribers_{}, team_subscribers_{};
  std::vector<ros::Publisher> robot_measurements_{}, scans_{};
  ros::Subscriber assignment_{};
  ros::Publisher priors_{}, measurements_{}, truth_{}, world_start_{};
  ros::Timer timer_{};
};

}  // namespace
}  // namespace mrtt::ros_io

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_world");
  return mrtt::ros_io::run_node<mrtt::ros_io::WorldNode>("mrtt_world");
}
