/// mrtt_robot: one robot's own tracker and planner (docs/ros.md). It fuses its own observations
/// with those its neighbours relay, plans with them over the radio topic, and commands its own
/// base every step; it shares nothing with the other robots but what the radio carries. With
/// labelled measurements (association known) its step begins with its odometry and it runs
/// online/robot_rounds.hpp; with detections (association gnn | jpda) its step begins with its own
/// scan on /<robot>/detections, it runs online/scan_rounds.hpp (scans on the radio's measurement
/// traffic, planning envelopes on its planning traffic) and publishes its tracks on
/// /<robot>/tracks. The rounds (unit-tested without ROS) are paced by the clock: round k of a
/// step begins ~round_period · (k − 1) after the step's origin; at ~step_deadline past the origin
/// the robot acts on what it has decided (undecided: the idle policy).

#include <geometry_msgs/Twist.h>
#include <mrtt_ros/RadioMessage.h>
#include <mrtt_ros/RobotDiagnostics.h>
#include <mrtt_ros/RobotTeam.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <string>
#include <utility>

#include "markers.hpp"
#include "messages.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/robot_agent.hpp"
#include "node_parameters.hpp"
#include "online/node_overrides.hpp"
#include "online/robot_rounds.hpp"
#include "online/scan_rounds.hpp"
#include "run_node.hpp"

namespace mrtt::ros_io {
namespace {

// ~robot: this robot's index in the scenario, or its name among ~robots.
int robot_parameter(const ros::NodeHandle& private_nh, const std::vector<std::string>& names) {
  int index = -1;
  std::string name;
  if (private_nh.getParam("robot", index)) {
    if (index < 0 || index >= static_cast<int>(names.size()))
      throw InvalidInput(private_nh.resolveName("robot"),
                         std::to_string(index) + " is not in [0, " + std::to_string(names.size()) + ")");
    return index;
  }
  if (!private_nh.getParam("robot", name))
    throw InvalidInput(private_nh.resolveName("robot"), "not set (this robot's index or name)");
  const auto found = std::ranges::find(names, name);
  if (found == names.end()) throw InvalidInput(private_nh.resolveName("robot"), "\"" + name + "\" is not one of ~robots");
  return static_cast<int>(found - names.begin());
}

// The scenario's tracker and communication, ~algorithm overriding its algorithm.
RobotAgentSettings agent_settings(const ros::NodeHandle& private_nh, const Scenario& scenario) {
  std::optional<std::string> algorithm;
  if (std::string name; private_nh.getParam("algorithm", name)) algorithm = name;
  return online::robot_agent_settings(scenario, algorithm, [&](const char* field) { return private_nh.resolveName(field); });
}

/// A robot node over `Rounds`: RobotRounds (labelled measurements) or ScanRounds (detections).
template <class Rounds>
class RobotNode final : public online::PacedRounds::Sink {
  static constexpr bool scans = std::is_same_v<Rounds, online::ScanRounds>;

 public:
  RobotNode(ros::NodeHandle nh, ros::NodeHandle private_nh, Scenario scenario)
      : scenario_(std::move(scenario)),
        fleet_(planning_instance(scenario_)),
        names_(robot_names_parameter(private_nh, scenario_.fleet.robots.size())),
        robot_(robot_parameter(private_nh, names_)),
        name_(names_[static_cast<std::size_t>(robot_)]),
        settings_(agent_settings(private_nh, scenario_)),
        frame_id_(parameter<std::string>(private_nh, "frame_id", "world")),
        timing_(timing_parameters(private_nh)),
        rounds_(scenario_, robot_, settings_, timing_, *this) {
    ros::NodeHandle own(nh, name_), mrtt_nh(nh, "mrtt");
    if constexpr (scans) {
      detections_ = own.subscribe("detections", 10, &RobotNode::on_detections, this);
      tracks_ = own.advertise<mrtt_ros::Tracks>("tracks", 10);
    } else {
      odometry_ = own.subscribe("odom", 10, &RobotNode::on_odometry, this);
      measurements_ = own.subscribe("measurements", 20, &RobotNode::on_measurement, this);
      estimates_ = own.advertise<mrtt_ros::TargetEstimates>("estimates", 10);
    }
    priors_ = mrtt_nh.subscribe("priors", 1, &RobotNode::on_priors, this);
    radio_in_ = nh.subscribe(parameter<std::string>(private_nh, "radio_in", name_ + "/radio"), 200, &RobotNode::on_radio, this);
    radio_out_ = nh.advertise<mrtt_ros::RadioMessage>(parameter<std::string>(private_nh, "radio_out", "mrtt/radio"), 200);
    command_ = own.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    team_ = own.advertise<mrtt_ros::RobotTeam>("team", 10);
    diagnostics_ = own.advertise<mrtt_ros::RobotDiagnostics>("diagnostics", 10);
    markers_ = mrtt_nh.advertise<visualization_msgs::MarkerArray>("beliefs", 10);
    round_timer_ = nh.createTimer(ros::Duration(timing_.round_period / 4), &RobotNode::on_tick, this);
    ROS_INFO("mrtt_robot %s: robot %d of %zu, %s with teams of %d, a round every %.3g s, acting by %.3g s into a step",
             name_.c_str(), robot_, names_.size(), std::string(to_string(settings_.algorithm)).c_str(),
             scenario_.tracker.team_size, timing_.round_period, timing_.step_deadline);
  }

 private:
  // ~round_period, ~step_deadline, ~exchange_rounds (default: the hop limit, else one per other robot).
  online::RoundTiming timing_parameters(const ros::NodeHandle& private_nh) const {
    online::RoundOverrides overrides;
    double seconds = 0.0;
    if (private_nh.getParam("round_period", seconds)) overrides.round_period = seconds;
    if (private_nh.getParam("step_deadline", seconds)) overrides.step_deadline = seconds;
    if (int rounds = 0; private_nh.getParam("exchange_rounds", rounds)) overrides.exchange_rounds = rounds;
    return online::round_timing(scenario_, settings_, overrides, [&](const char* field) { return private_nh.resolveName(field); });
  }

  // The targets' priors, which its bank starts from at its first step.
  void on_priors(const mrtt_ros::TargetEstimates& message) {
    try {
      rounds_.set_priors(to_estimates(message));
    } catch (const InvalidInput& error) {
      ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: dropped the priors: %s", name_.c_str(), error.what());
    }
  }

  // A new stamp starts a step: the measurement exchange, then the planning.
  void on_odometry(const nav_msgs::Odometry& message) {
    received_ = message.header.stamp, received_at_ = ros::WallTime::now();
    rounds_.odometry(message.header.stamp.toSec(), to_pose(message), ros::Time::now().toSec());
  }

  // Its own scan starts a step: the scan exchange, the tracker's step, then the planning.
  void on_detections(const mrtt_ros::Detections& message) {
    received_ = message.header.stamp, received_at_ = ros::WallTime::now();
    try {
      std::optional<Scan> scan = to_scan(message, sensing_region(scenario_, robot_));
      if (!scan) throw InvalidInput("kind", "unknown sensor kind " + std::to_string(message.kind));
      if (!message.robot.empty() && message.robot != name_)
        throw InvalidInput("robot", "\"" + message.robot + "\" on " + name_ + "'s topic");
      rounds_.scanned(message.header.stamp.toSec(), std::move(*scan), ros::Time::now().toSec());
    } catch (const InvalidInput& error) {
      ++malformed_scans_;
      ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: dropped a malformed scan: %s", name_.c_str(), error.what());
    }
  }

  void on_measurement(const mrtt_ros::Measurement& message) {
    if (message.robot != name_) return;
    if (const std::optional<TargetObservation> observation = to_observation(message, robot_)) rounds_.measured(*observation);
  }

  void on_radio(const mrtt_ros::RadioMessage::ConstPtr& message) {
    if (message->traffic > mrtt_ros::RadioMessage::PLANNING) {
      ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: dropped a broadcast of unknown traffic %u", name_.c_str(), message->traffic);
      return;
    }
    const RadioTraffic traffic =
        message->traffic == mrtt_ros::RadioMessage::PLANNING ? RadioTraffic::planning : RadioTraffic::measurements;
    rounds_.arrive({{message->step, traffic, static_cast<int>(message->round)}, static_cast<int>(message->sender), message->data});
  }

  void on_tick(const ros::TimerEvent&) {
    if constexpr (scans) announce();
    rounds_.tick(ros::Time::now().toSec());
  }

  // With detections the world scans only once it moves, and it moves on the first team it
  // hears: until its first scan the robot says it is up, undecided, about every dt.
  void announce() {
    if (rounds_.agent() || !rounds_.has_priors() || ros::WallTime::now() < next_announcement_) return;
    next_announcement_ = ros::WallTime::now() + ros::WallDuration(scenario_.dt);
    mrtt_ros::RobotTeam team;
    team.header.stamp = ros::Time::now();
    team.robot = name_;
    team.decided = false;
    team.target = -1;
    team_.publish(team);
  }

  void began() override { stamp_ = received_, started_ = received_at_; }

  void broadcast(const online::RadioPacket& packet) override {
    mrtt_ros::RadioMessage message;
    message.header.stamp = stamp_;
    message.sender = static_cast<std::uint32_t>(packet.sender);
    message.step = packet.round.step;
    message.round = static_cast<std::uint32_t>(packet.round.round);
    message.traffic =
        packet.round.traffic == RadioTraffic::planning ? mrtt_ros::RadioMessage::PLANNING : mrtt_ros::RadioMessage::MEASUREMENTS;
    message.data = packet.data;
    radio_out_.publish(message);
  }

  // Commands the base with the robot's own decision, or the idle policy's action.
  void act() override {
    const auto& agent = *rounds_.agent();
    const RobotCommand command = agent.command();
    const Action action = command.action >= 0 ? robot_actions(fleet_, robot_)[static_cast<std::size_t>(command.action)] : Action{};
    command_.publish(to_twist(action));
    latency_ = (ros::WallTime::now() - started_).toSec();
    mrtt_ros::RobotTeam team;
    team.header.stamp = stamp_;
    team.robot = name_;
    team.decided = agent.decided();
    team.target = command.target;
    team.action = to_twist(action);
    if (command.status == RobotStatus::assigned) {
      for (const int member : agent.decision().team) team.team.push_back(names_[static_cast<std::size_t>(member)]);
      team.quality = agent.decision().quality;
    }
    team_.publish(team);
    if constexpr (scans) {
      ++steps_;
      scans_ += static_cast<int>(agent.held().size());
      tracks_.publish(to_message(agent.tracker().tracks(), {steps_, scans_, rounds_.late_scans()}, malformed_scans_, stamp_, frame_id_));
      visualization_msgs::MarkerArray markers =
          robot_track_markers(name_, rounds_.pose(), command.target, agent.tracker().tracks(), agent.predicted(), stamp_,
                              frame_id_, ros::Duration(2.0 * scenario_.dt));
      markers.markers.push_back(scan_marker(rounds_.held_scans(), stamp_, frame_id_));
      markers.markers.back().ns = name_ + "/detections";
      markers_.publish(markers);
    } else {
      estimates_.publish(to_message(agent.fused(), stamp_, frame_id_));
      markers_.publish(robot_markers(name_, rounds_.pose(), command.target, agent.fused(), stamp_, frame_id_));
    }
  }

  void finish(const online::StepDiagnostics& step) override {
    mrtt_ros::RobotDiagnostics diagnostics;
    diagnostics.header.stamp = stamp_;
    diagnostics.robot = name_;
    diagnostics.exchange_rounds = static_cast<std::uint32_t>(step.exchange_rounds);
    diagnostics.planning_rounds = static_cast<std::uint32_t>(step.planning_rounds);
    diagnostics.decided = step.decided;
    diagnostics.bytes_sent = step.bytes_sent;
    diagnostics.late_messages = static_cast<std::uint32_t>(step.late_messages);
    diagnostics.latency = latency_;
    diagnostics.heard_exchange = step.heard_exchange;
    diagnostics.heard_planning = step.heard_planning;
    diagnostics.fused_taken_by = step.fused_taken_by;
    diagnostics.fused_target = step.fused_target;
    diagnostics_.publish(diagnostics);
    if (step.unfused > 0)
      ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: %d measurements not fused (late or malformed)", name_.c_str(), step.unfused);
  }

  void refused(int sender, const std::string& why) override {
    ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: dropped a radio message from robot %d: %s", name_.c_str(), sender, why.c_str());
  }

  Scenario scenario_;
  Instance fleet_;
  std::vector<std::string> names_;
  int robot_;
  std::string name_;
  RobotAgentSettings settings_;
  std::string frame_id_;
  online::RoundTiming timing_;
  Rounds rounds_;
  ros::Time received_{}, stamp_{};         ///< the last odometry's stamp, the current step's
  ros::WallTime received_at_{}, started_{};  ///< when they arrived
  ros::WallTime next_announcement_{};
  double latency_ = 0.0;
  int steps_ = 0, scans_ = 0, malformed_scans_ = 0;  ///< with detections: the counts its tracks carry
  ros::Subscriber odometry_{}, measurements_{}, detections_{}, radio_in_{}, priors_{};
  ros::Publisher radio_out_{}, command_{}, team_{}, estimates_{}, tracks_{}, diagnostics_{}, markers_{};
  ros::Timer round_timer_{};
};

// The node the scenario asks for: of detections when it tracks them, else of labelled measurements.
class RobotNodeOf {
 public:
  RobotNodeOf(ros::NodeHandle nh, ros::NodeHandle private_nh) {
    Scenario scenario = load_scenario_parameter(private_nh);
    if (tracks_detections(scenario)) node_ = std::make_unique<RobotNode<online::ScanRounds>>(nh, private_nh, std::move(scenario));
    else node_ = std::make_unique<RobotNode<online::RobotRounds>>(nh, private_nh, std::move(scenario));
  }

 private:
  std::unique_ptr<online::PacedRounds::Sink> node_;
};

}  // namespace
}  // namespace mrtt::ros_io

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_robot");
  return mrtt::ros_io::run_node<mrtt::ros_io::RobotNodeOf>("mrtt_robot");
}
