/// mrtt_radio: the simulated radio between the robot nodes of one ROS graph (docs/ros.md). Each
/// broadcast on /mrtt/radio goes on to /<robot>/radio of the robots within the scenario's
/// comm_range of the sender (or linked to it), at the world's true poses, unless the scenario's
/// partition schedule separates them or the keyed drop stream loses that delivery.

#include <mrtt_ros/RadioMessage.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <std_msgs/Time.h>
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <cmath>
#include <optional>
#include <map>

#include "markers.hpp"
#include "messages.hpp"
#include "mrtt/error.hpp"
#include "node_parameters.hpp"
#include "run_node.hpp"

namespace mrtt::ros_io {
namespace {

ScenarioCommunication communication_of(const Scenario& scenario, const ros::NodeHandle& private_nh) {
  if (!scenario.fleet.communication)
    throw InvalidInput(private_nh.resolveName("scenario"), "has no communication section (comm_range, drop_probability, ...)");
  return *scenario.fleet.communication;
}

class RadioNode {
 public:
  RadioNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
      : scenario_(load_scenario_parameter(private_nh)),
        names_(robot_names_parameter(private_nh, scenario_.fleet.robots.size())),
        communication_(communication_of(scenario_, private_nh)),
        frame_id_(private_nh.param<std::string>("frame_id", "world")),
        poses_(names_.size()) {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      odometry_.push_back(nh.subscribe<nav_msgs::Odometry>(
          names_[i] + "/odom", 10, [this, i](const nav_msgs::Odometry::ConstPtr& m) { poses_[i] = to_pose(*m); }));
      outgoing_.push_back(nh.advertise<mrtt_ros::RadioMessage>(names_[i] + "/radio", 200));
    }
    incoming_ = nh.subscribe("mrtt/radio", 500, &RadioNode::on_broadcast, this);
    world_start_ = nh.subscribe<std_msgs::Time>("mrtt/world_start", 1, [this](const std_msgs::Time::ConstPtr& m) { start_ = m->data; });
    links_ = nh.advertise<visualization_msgs::MarkerArray>("mrtt/radio_links", 10);
    ROS_INFO("mrtt_radio: %zu robots, comm range %g m, drop probability %g, %zu partitions", names_.size(),
             communication_.radio.comm_range, communication_.radio.drop_probability, communication_.partitions.size());
  }

 private:
  // The scenario's step of a broadcast: the plan made at the world's step k is for step k + 1,
  // as in the simulator; 0 before the world starts.
  int scenario_step(const ros::Time& stamp) const {
    if (!start_) return 0;
    return static_cast<int>(std::llround((stamp - *start_).toSec() / scenario_.dt)) + 1;
  }

  void on_broadcast(const mrtt_ros::RadioMessage::ConstPtr& message) {
    if (message->sender >= names_.size() || !poses_[message->sender] || message->traffic > mrtt_ros::RadioMessage::PLANNING) {
      ROS_WARN_THROTTLE(5.0, "mrtt_radio: dropped a broadcast of unknown sender %u or traffic %u", message->sender, message->traffic);
      return;
    }
    const int sender = static_cast<int>(message->sender);
    const RadioTraffic traffic =
        message->traffic == mrtt_ros::RadioMessage::PLANNING ? RadioTraffic::planning : RadioTraffic::measurements;
    // A step's exchange carries the measurements of the step before, as the simulator's exchange
    // ends that step: it goes by that step's radio (partitions, drop keys).
    const int step = scenario_step(message->header.stamp) - (traffic == RadioTraffic::measurements ? 1 : 0);
    if (traffic == RadioTraffic::planning && step != shown_step_) show_links(step);
    for (const std::array<int, 2>& link : links_at(communication_, poses_, step)) {
      if (link[0] != sender && link[1] != sender) continue;
      const int receiver = link[0] == sender ? link[1] : link[0];
      if (delivery_lost(communication_.radio, traffic, static_cast<std::uint64_t>(step), static_cast<int>(message->round), sender,
                        receiver)) {
        ++deliveries_[link][1];
        continue;
      }
      ++deliveries_[link][0];
      outgoing_[static_cast<std::size_t>(receiver)].publish(message);
    }
  }

  // The links of the step that just ended, at the poses now; one that lost most of its
  // deliveries is drawn lost.
  void show_links(int step) {
    std::vector<std::array<int, 2>> delivered, lost;
    for (const auto& [link, counts] : deliveries_) (counts[1] > counts[0] ? lost : delivered).push_back(link);
    std::vector<Pose> poses;
    for (const std::optional<Pose>& pose : poses_) poses.push_back(pose.value_or(Pose{}));
    links_.publish(link_markers(poses, delivered, lost, ros::Time::now(), frame_id_));
    deliveries_.clear();
    shown_step_ = step;
  }

  Scenario scenario_;
  std::vector<std::string> names_;
  ScenarioCommunication communication_;
  std::string frame_id_;
  std::vector<std::optional<Pose>> poses_;
  std::optional<ros::Time> start_{};
  int shown_step_ = -1;
  std::map<std::array<int, 2>, std::array<int, 2>> deliveries_{};  ///< per link this step: delivered, lost
  std::vector<ros::Subscriber> odometry_{};
  std::vector<ros::Publisher> outgoing_{};
  ros::Subscriber incoming_{}, world_start_{};
  ros::Publisher links_{};
};

}  // namespace
}  // namespace mrtt::ros_io

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_radio");
  return mrtt::ros_io::run_node<mrtt::ros_io::RadioNode>("mrtt_radio");
}
