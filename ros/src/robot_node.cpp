/// mrtt_robot: one robot's own tracker and planner (docs/ros.md). It fuses its own measurements
/// with those its neighbours relay, plans with them over the radio topic, and commands its own
/// base every step; it shares nothing with the other robots but what the radio carries. The
/// rounds are paced by the clock: round k of a step begins ~round_period · (k − 1) after the
/// step's origin, its stamp plus the smallest delay with which this robot has received odometry,
/// so robots whose odometry arrives at different moments still keep the same rounds; at
/// ~step_deadline past the origin the robot acts on what it has decided (undecided: the idle policy).

#include <geometry_msgs/Twist.h>
#include <mrtt_ros/RadioMessage.h>
#include <mrtt_ros/RobotDiagnostics.h>
#include <mrtt_ros/RobotTeam.h>
#include <ros/ros.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "markers.hpp"
#include "messages.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/robot_agent.hpp"
#include "node_parameters.hpp"
#include "online/radio_inbox.hpp"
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
  RobotAgentSettings settings{.algorithm = scenario.tracker.algorithm};
  std::string name;
  if (private_nh.getParam("algorithm", name)) {
    const std::optional<Algorithm> algorithm = parse_algorithm(name);
    if (!algorithm) throw InvalidInput(private_nh.resolveName("algorithm"), "unknown algorithm " + name);
    settings.algorithm = *algorithm;
  }
  if (!is_decentralized(settings.algorithm))
    throw InvalidInput(private_nh.resolveName("algorithm"), std::string(to_string(settings.algorithm)) +
                                                               " is not decentralized (gather, distributed-greedy, auction)");
  if (scenario.communication) {
    settings.hops = scenario.communication->radio.hops;
    settings.max_rounds = scenario.communication->radio.max_rounds;
  }
  return settings;
}

double positive_parameter(const ros::NodeHandle& private_nh, const std::string& name, double fallback) {
  const double value = parameter(private_nh, name, fallback);
  if (!(value > 0.0) || !std::isfinite(value))
    throw InvalidInput(private_nh.resolveName(name), "must be a positive number of seconds, got " + std::to_string(value));
  return value;
}

class RobotNode {
 public:
  RobotNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
      : scenario_(load_scenario_parameter(private_nh)),
        fleet_(planning_instance(scenario_)),
        names_(robot_names_parameter(private_nh, scenario_.robots.size())),
        robot_(robot_parameter(private_nh, names_)),
        name_(names_[static_cast<std::size_t>(robot_)]),
        settings_(agent_settings(private_nh, scenario_)),
        frame_id_(parameter<std::string>(private_nh, "frame_id", "world")),
        round_period_(positive_parameter(private_nh, "round_period", 0.008)),
        step_deadline_(positive_parameter(private_nh, "step_deadline", 0.8 * scenario_.dt)),
        exchange_rounds_(parameter(private_nh, "exchange_rounds",
                                   settings_.hops.value_or(std::max(1, static_cast<int>(scenario_.robots.size()) - 1)))) {
    if (exchange_rounds_ < 1)
      throw InvalidInput(private_nh.resolveName("exchange_rounds"), "must be ≥ 1, got " + std::to_string(exchange_rounds_));
    ros::NodeHandle own(nh, name_), mrtt_nh(nh, "mrtt");
    odometry_ = own.subscribe("odom", 10, &RobotNode::on_odometry, this);
    measurements_ = own.subscribe("measurements", 20, &RobotNode::on_measurement, this);
    radio_in_ = nh.subscribe(parameter<std::string>(private_nh, "radio_in", name_ + "/radio"), 200, &RobotNode::on_radio, this);
    radio_out_ = nh.advertise<mrtt_ros::RadioMessage>(parameter<std::string>(private_nh, "radio_out", "mrtt/radio"), 200);
    command_ = own.advertise<geometry_msgs::Twist>("cmd_vel", 1);
    team_ = own.advertise<mrtt_ros::RobotTeam>("team", 10);
    estimates_ = own.advertise<mrtt_ros::TargetEstimates>("estimates", 10);
    diagnostics_ = own.advertise<mrtt_ros::RobotDiagnostics>("diagnostics", 10);
    markers_ = mrtt_nh.advertise<visualization_msgs::MarkerArray>("beliefs", 10);
    round_timer_ = nh.createTimer(ros::Duration(round_period_ / 4), &RobotNode::on_tick, this);
    ROS_INFO("mrtt_robot %s: robot %d of %zu, %s with teams of %d, a round every %.3g s, acting by %.3g s into a step",
             name_.c_str(), robot_, names_.size(), std::string(to_string(settings_.algorithm)).c_str(),
             scenario_.tracker.team_size, round_period_, step_deadline_);
  }

 private:
  enum class Phase { waiting, exchanging, planning };

  // A new stamp starts a step: the measurement exchange, then the planning.
  void on_odometry(const nav_msgs::Odometry& message) {
    const std::int64_t step = std::llround(message.header.stamp.toSec() / scenario_.dt);
    if (step <= step_) return;
    if (phase_ != Phase::waiting) finish_step();  // the last step ran out of time
    if (!agent_) {  // the targets' clock starts with the first step this robot sees
      const TargetBank bank(tracker_models(scenario_), initial_estimates(scenario_), scenario_.sensor_noise, scenario_.dt,
                            message.header.stamp.toSec());
      agent_.emplace(fleet_, robot_, bank, settings_);
    }
    step_ = step;
    stamp_ = message.header.stamp;
    started_ = ros::WallTime::now();
    delays_.push_back(ros::Time::now() - stamp_);
    if (delays_.size() > 20) delays_.pop_front();
    origin_ = stamp_ + *std::min_element(delays_.begin(), delays_.end());
    pose_ = to_pose(message);
    acted_ = false;
    bytes_ = 0;
    diagnostics_message_ = {};
    diagnostics_message_.heard_exchange.assign(names_.size(), 0);
    diagnostics_message_.heard_planning.assign(names_.size(), 0);
    std::vector<TargetObservation> own;
    std::erase_if(pending_, [&](const TargetObservation& o) {
      if (o.stamp == stamp_.toSec()) own.push_back(o);
      return o.stamp <= stamp_.toSec();
    });
    agent_->begin_exchange(stamp_.toSec(), own);
    phase_ = Phase::exchanging;
    round_ = rounds_begun_ = 0;
    on_tick({});
  }

  void on_measurement(const mrtt_ros::Measurement& message) {
    if (message.robot != name_) return;
    const std::optional<TargetObservation> observation = to_observation(message, robot_);
    if (!observation) return;
    if (phase_ == Phase::exchanging && observation->stamp == stamp_.toSec()) agent_->measured(*observation);
    else if (observation->stamp > stamp_.toSec()) pending_.push_back(*observation);
  }

  void on_radio(const mrtt_ros::RadioMessage::ConstPtr& message) {
    online::RadioPacket packet{{message->step, traffic_of(message->traffic), static_cast<int>(message->round)},
                               static_cast<int>(message->sender), message->data};
    if (packet.sender == robot_ || !agent_) return;  // between two steps, the next one's early broadcasts wait
    if (message->traffic > mrtt_ros::RadioMessage::PLANNING) {
      ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: dropped a broadcast of unknown traffic %u", name_.c_str(), message->traffic);
      return;
    }
    const online::RadioInbox::Arrival arrival = inbox_.arrive(packet);
    if (arrival == online::RadioInbox::Arrival::now || arrival == online::RadioInbox::Arrival::late) deliver(packet);
  }

  // Begins every round due by now (more than one when this process was kept waiting).
  void on_tick(const ros::TimerEvent&) {
    if (phase_ == Phase::waiting) return;
    const double since_origin = (ros::Time::now() - origin_).toSec();
    if (since_origin >= step_deadline_) return finish_step();
    for (const int due = 1 + static_cast<int>(std::floor(since_origin / round_period_)); rounds_begun_ < due; ++rounds_begun_) {
      if (phase_ == Phase::exchanging && round_ == exchange_rounds_) start_planning();
      next_round();
      if (phase_ == Phase::planning && agent_->decided() && !acted_) act();
    }
  }

  void start_planning() {
    const std::vector<FuseResult> results = agent_->begin_planning(pose_);
    for (std::size_t k = 0; k < results.size(); ++k) {
      if (results[k] != FuseResult::fused) {
        ++unfused_;
        continue;
      }
      const TargetObservation& fused = agent_->held()[k].observation;
      diagnostics_message_.fused_taken_by.push_back(static_cast<std::uint32_t>(fused.robot));
      diagnostics_message_.fused_target.push_back(static_cast<std::uint32_t>(fused.target));
    }
    exchanged_ = round_;
    phase_ = Phase::planning;
    round_ = 0;
  }

  // Starts the next round of the current phase: what arrived early for it, then this robot's broadcast.
  void next_round() {
    ++round_;
    const RadioTraffic traffic = phase_ == Phase::exchanging ? RadioTraffic::measurements : RadioTraffic::planning;
    const std::optional<std::vector<std::uint8_t>> data =
        phase_ == Phase::exchanging ? agent_->exchange_outbox() : agent_->planning_outbox();
    for (const online::RadioPacket& packet : inbox_.enter({step_, traffic, round_})) deliver(packet);
    if (!data) return;
    mrtt_ros::RadioMessage message;
    message.header.stamp = stamp_;
    message.sender = static_cast<std::uint32_t>(robot_);
    message.step = step_;
    message.round = static_cast<std::uint32_t>(round_);
    message.traffic = traffic == RadioTraffic::planning ? mrtt_ros::RadioMessage::PLANNING : mrtt_ros::RadioMessage::MEASUREMENTS;
    message.data = *data;
    bytes_ += data->size();
    radio_out_.publish(message);
  }

  void deliver(const online::RadioPacket& packet) {
    if (packet.sender >= 0 && packet.sender < static_cast<int>(names_.size()))
      ++(packet.round.traffic == RadioTraffic::measurements ? diagnostics_message_.heard_exchange
                                                             : diagnostics_message_.heard_planning)[static_cast<std::size_t>(packet.sender)];
    try {
      if (packet.round.traffic == RadioTraffic::measurements) agent_->receive_exchange(packet.data);
      else agent_->receive_planning(packet.data);
    } catch (const InvalidInput& error) {
      ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: dropped a radio message from robot %d: %s", name_.c_str(), packet.sender,
                        error.what());
    }
  }

  static RadioTraffic traffic_of(std::uint8_t traffic) {
    return traffic == mrtt_ros::RadioMessage::PLANNING ? RadioTraffic::planning : RadioTraffic::measurements;
  }

  // Commands the base with the robot's own decision, or the idle policy's action.
  void act() {
    acted_ = true;
    if (phase_ == Phase::exchanging) start_planning();  // out of time before planning: on what it has, alone
    const RobotCommand command = agent_->command();
    const Action action = command.action >= 0 ? robot_actions(fleet_, robot_)[static_cast<std::size_t>(command.action)] : Action{};
    command_.publish(to_twist(action));
    latency_ = (ros::WallTime::now() - started_).toSec();
    mrtt_ros::RobotTeam team;
    team.header.stamp = stamp_;
    team.robot = name_;
    team.decided = agent_->decided();
    team.target = command.target;
    team.action = to_twist(action);
    if (command.status == RobotStatus::assigned) {
      for (const int member : agent_->decision().team) team.team.push_back(names_[static_cast<std::size_t>(member)]);
      team.quality = agent_->decision().quality;
    }
    team_.publish(team);
    estimates_.publish(to_message(agent_->fused(), stamp_, frame_id_));
    markers_.publish(robot_markers(name_, pose_, command.target, agent_->fused(), stamp_, frame_id_));
  }

  void finish_step() {
    if (!acted_) act();
    mrtt_ros::RobotDiagnostics& diagnostics = diagnostics_message_;
    diagnostics.header.stamp = stamp_;
    diagnostics.robot = name_;
    diagnostics.exchange_rounds = static_cast<std::uint32_t>(exchanged_);
    diagnostics.planning_rounds = static_cast<std::uint32_t>(agent_->decided() ? agent_->decided_round() : agent_->planning_rounds());
    diagnostics.decided = agent_->decided();
    diagnostics.bytes_sent = bytes_;
    diagnostics.late_messages = static_cast<std::uint32_t>(inbox_.take_late());
    diagnostics.latency = latency_;
    diagnostics_.publish(diagnostics);
    if (unfused_ > 0) ROS_WARN_THROTTLE(5.0, "mrtt_robot %s: %d measurements not fused (late or malformed)", name_.c_str(), unfused_);
    unfused_ = 0;
    phase_ = Phase::waiting;
  }

  Scenario scenario_;
  Instance fleet_;
  std::vector<std::string> names_;
  int robot_;
  std::string name_;
  RobotAgentSettings settings_;
  std::string frame_id_;
  double round_period_, step_deadline_;
  int exchange_rounds_;
  std::optional<RobotAgent> agent_{};
  online::RadioInbox inbox_{};
  std::vector<TargetObservation> pending_{};  ///< own measurements for a step not begun
  Phase phase_ = Phase::waiting;
  std::int64_t step_ = std::numeric_limits<std::int64_t>::min();
  ros::Time stamp_{};
  ros::WallTime started_{};              ///< when its odometry arrived
  ros::Time origin_{};                   ///< the step's rounds are counted from here
  std::deque<ros::Duration> delays_{};   ///< odometry delays of the last steps
  int rounds_begun_ = 0;
  Pose pose_{};
  int round_ = 0;
  int exchanged_ = 0;  ///< exchange rounds this step
  bool acted_ = false;
  std::uint64_t bytes_ = 0;
  double latency_ = 0.0;
  int unfused_ = 0;
  mrtt_ros::RobotDiagnostics diagnostics_message_{};  ///< this step's, filled as it goes
  ros::Subscriber odometry_{}, measurements_{}, radio_in_{};
  ros::Publisher radio_out_{}, command_{}, team_{}, estimates_{}, diagnostics_{}, markers_{};
  ros::Timer round_timer_{};
};

}  // namespace
}  // namespace mrtt::ros_io

int main(int argc, char** argv) {
  ros::init(argc, argv, "mrtt_robot");
  return mrtt::ros_io::run_node<mrtt::ros_io::RobotNode>("mrtt_robot");
}
