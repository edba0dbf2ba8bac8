/// mrtt_world: the simulator's world as a node. Robots follow /<robot>/cmd_vel, targets move,
/// and every robot the planner assigns measures its target (docs/ros.md).

#include <geometry_msgs/PoseArray.h>
#include <ros/ros.h>

#include <algorithm>
#include <optional>

#include "messages.hpp"
#include "mrtt/error.hpp"
#include "node_parameters.hpp"
#include "run_node.hpp"
#include "mrtt/sim/world.hpp"

namespace mrtt::ros_io {
namespace {

class WorldNode {
 public:
  WorldNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
      : world_(load_scenario_parameter(private_nh)),
        names_(robot_names_parameter(private_nh, world_.robots().size())),
        frame_id_(private_nh.param<std::string>("frame_id", "world")),
        commands_(names_.size()) {
    ros::NodeHandle mrtt_nh(nh, "mrtt");
    for (std::size_t i = 0; i < names_.size(); ++i) {
      odometry_.push_back(nh.advertise<nav_msgs::Odometry>(names_[i] + "/odom", 10));
      command_subscribers_.push_back(nh.subscribe<geometry_msgs::Twist>(
          names_[i] + "/cmd_vel", 1, [this, i](const geometry_msgs::Twist::ConstPtr& m) { commands_[i] = to_action(*m); }));
    }
    assignment_ = mrtt_nh.subscribe("assignment", 10, &WorldNode::on_assignment, this);
    measurements_ = mrtt_nh.advertise<mrtt_ros::Measurement>("measurements", 100);
    truth_ = mrtt_nh.advertise<geometry_msgs::PoseArray>("ground_truth", 10);
    timer_ = nh.createTimer(ros::Duration(world_.scenario().dt), &WorldNode::on_timer, this);
    ROS_INFO("mrtt_world: scenario %s, %zu robots, %zu targets, dt %.3g s; waiting for the planner's first assignment",
             world_.scenario().name.c_str(), names_.size(), world_.targets().size(), world_.scenario().dt);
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
    if (!start_) {
      start_ = ros::Time::now();
      ROS_INFO("mrtt_world: first assignment received, the world starts moving");
    }
  }

  // The world's clock: t = step · dt after the first assignment, so that every stamp is
  // consistent with the motion it describes.
  ros::Time stamp() const { return start_ ? *start_ + ros::Duration(world_.time()) : ros::Time::now(); }

  void on_timer(const ros::TimerEvent&) {
    if (start_) {
      world_.advance(commands_);
      for (TargetObservation m : world_.observe(teams_)) {
        m.stamp = (*start_ + ros::Duration(m.stamp)).toSec();
        measurements_.publish(to_message(m, names_[static_cast<std::size_t>(m.robot)], frame_id_));
      }
    }
    const ros::Time now = stamp();
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (world_.up(static_cast<int>(i)))
        odometry_[i].publish(to_odometry(world_.robots()[i], now, frame_id_, names_[i] + "/base_link"));
    geometry_msgs::PoseArray truth;
    truth.header.stamp = now;
    truth.header.frame_id = frame_id_;
    for (const Eigen::Vector2d& target : world_.targets()) {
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
  std::vector<Action> commands_;
  std::vector<TeamAssignment> teams_{};
  std::optional<ros::Time> start_{};
  std::vector<ros::Publisher> odometry_{};
  std::vector<ros::Subscriber> command_subscribers_{};
  ros::Subscriber assignment_{};
  ros::Publisher measurements_{}, truth_{};
  ros::Timer timer_{};
};

}  // namespace
}  // namespace mrtt::ros_io

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_world");
  return mrtt::ros_io::run_node<mrtt::ros_io::WorldNode>("mrtt_world");
}
