/// mrtt_dds_robot: one robot's own tracker and planner (mrtt::RobotAgent through
/// online::RobotRounds, as the ROS 1 mrtt_robot) as a ROS 2 participant on Cyclone DDS
/// (docs/ros2.md). It fuses its own detections with those its neighbours relay, plans with them
/// over the radio topic /mrtt/radio, and commands its own base every step; it shares nothing
/// with the other robots but what the radio carries. Rounds are paced by the system clock: round
/// k of a step begins --round-period (k - 1) after the step's origin; at --step-deadline the
/// robot acts on what it has (undecided: the idle policy).

#include <mrtt_msgs/msg/RadioMessage.h>
#include <mrtt_msgs/msg/RobotDiagnostics.h>
#include <mrtt_msgs/msg/RobotTeam.h>

#include <algorithm>
#include <charconv>
#include <chrono>

#include "messages.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "node_options.hpp"
#include "online/node_overrides.hpp"
#include "online/robot_rounds.hpp"
#include "participant.hpp"

namespace mrtt::dds_io {
namespace {

constexpr const char* node = "mrtt_dds_robot";
using RadioMessage = mrtt_msgs_msg_dds__RadioMessage_;
using RobotTeamMessage = mrtt_msgs_msg_dds__RobotTeam_;
using Diagnostics = mrtt_msgs_msg_dds__RobotDiagnostics_;

struct RobotOptions {
  NodeOptions node;
  std::string robot;  ///< its index in the scenario, or its name
  std::optional<std::string> algorithm{};
  online::RoundOverrides rounds{};
};

// The system clock in seconds: the odometry stamps' clock, on which the rounds are paced.
double now_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

int robot_index(const std::string& robot, const std::vector<std::string>& names) {
  const auto found = std::ranges::find(names, robot);
  if (found != names.end()) return static_cast<int>(found - names.begin());
  int index = -1;
  const auto [end, error] = std::from_chars(robot.data(), robot.data() + robot.size(), index);
  if (error != std::errc{} || end != robot.data() + robot.size() || index < 0 || index >= static_cast<int>(names.size()))
    throw InvalidInput("--robot", "\"" + robot + "\" is neither one of --robots nor an index in [0, " +
                                      std::to_string(names.size()) + ")");
  return index;
}

class RobotNode final : public online::RobotRounds::Sink {
 public:
  explicit RobotNode(const RobotOptions& options)
      : scenario_(load_scenario(options.node)),
        fleet_(planning_instance(scenario_)),
        names_(robot_names(options.node, scenario_.fleet.robots.size())),
        robot_(robot_index(options.robot, names_)),
        name_(names_[static_cast<std::size_t>(robot_)]),
        settings_(online::robot_agent_settings(scenario_, options.algorithm, option_name)),
        timing_(online::round_timing(scenario_, settings_, options.rounds, option_name)),
        frame_id_(options.node.frame_id),
        rounds_(scenario_, robot_, settings_, timing_, *this),
        participant_(domain(options.node)),
        odometry_(participant_, nav_msgs_msg_dds__Odometry__desc, name_ + "/odom", Qos::ros_default),
        detections_(participant_, mrtt_msgs_msg_dds__Measurement__desc, name_ + "/detections", Qos::ros_default),
        priors_(participant_, mrtt_msgs_msg_dds__TargetEstimates__desc, "/mrtt/priors", Qos::latched),
        radio_in_(participant_, mrtt_msgs_msg_dds__RadioMessage__desc, "/mrtt/radio", Qos::ros_default, 200),
        radio_out_(participant_, mrtt_msgs_msg_dds__RadioMessage__desc, "/mrtt/radio", Qos::ros_default, 200),
        command_(participant_, geometry_msgs_msg_dds__Twist__desc, name_ + "/cmd_vel", Qos::ros_default),
        team_(participant_, mrtt_msgs_msg_dds__RobotTeam__desc, name_ + "/team", Qos::ros_default),
        estimates_(participant_, mrtt_msgs_msg_dds__TargetEstimates__desc, name_ + "/estimates", Qos::ros_default),
        diagnostics_(participant_, mrtt_msgs_msg_dds__RobotDiagnostics__desc, name_ + "/diagnostics", Qos::ros_default),
        waitset_(dds_create_waitset(participant_.get()), "waitset") {
    for (const dds_entity_t reader : {odometry_.get(), detections_.get(), priors_.get(), radio_in_.get()}) {
      const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);  // deleted with its reader
      const dds_return_t result = condition < 0 ? condition : dds_waitset_attach(waitset_.get(), condition, 0);
      if (result < 0) throw IoError("waitset", std::string("DDS: ") + dds_strretcode(result));
    }
    std::fprintf(stderr, "%s %s: robot %d of %zu, %s with teams of %d, a round every %.3g s, acting by %.3g s into a step, on DDS domain %d\n",
                 node, name_.c_str(), robot_, names_.size(), std::string(to_string(settings_.algorithm)).c_str(),
                 scenario_.tracker.team_size, timing_.round_period, timing_.step_deadline, participant_.domain());
  }

  void run() {
    while (!stop_requested) {
      dds_waitset_wait(waitset_.get(), nullptr, 0, static_cast<dds_duration_t>(timing_.round_period / 4 * 1e9));
      priors_.take_each([&](const TargetEstimates& message) {
        try {
          rounds_.set_priors(to_estimates(message));
        } catch (const InvalidInput& error) {
          warning_.log(node, name_ + ": dropped the priors: " + error.what());
        }
      });
      detections_.take_each([&](const MeasurementMessage& message) {
        if (message.robot != nullptr && *message.robot != '\0' && name_ != message.robot) return;
        if (const std::optional<TargetObservation> observation = to_observation(message, robot_)) rounds_.measured(*observation);
      });
      odometry_.take_each([&](const Odometry& message) {  // a new stamp starts a step
        received_ = to_seconds(message.header.stamp);
        received_at_ = wall_seconds();
        rounds_.odometry(received_, to_pose(message), now_seconds());
      });
      radio_in_.take_each([&](const RadioMessage& message) { on_radio(message); });
      rounds_.tick(now_seconds());
    }
  }

 private:
  void on_radio(const RadioMessage& message) {
    if (message.traffic > mrtt_msgs_msg_dds__RadioMessage_Constants_PLANNING) {
      warning_.log(node, name_ + ": dropped a broadcast of unknown traffic " + std::to_string(message.traffic));
      return;
    }
    const RadioTraffic traffic =
        message.traffic == mrtt_msgs_msg_dds__RadioMessage_Constants_PLANNING ? RadioTraffic::planning : RadioTraffic::measurements;
    rounds_.arrive({{message.step, traffic, static_cast<int>(message.round)},
                    static_cast<int>(message.sender),
                    std::vector<std::uint8_t>(message.data._buffer, message.data._buffer + message.data._length)});
  }

  void began() override { stamp_ = received_, started_ = received_at_; }

  void broadcast(const online::RadioPacket& packet) override {
    Sample<RadioMessage> message(mrtt_msgs_msg_dds__RadioMessage__desc);
    message->header = header(stamp_, frame_id_);
    message->sender = static_cast<std::uint32_t>(packet.sender);
    message->step = packet.round.step;
    message->round = static_cast<std::uint32_t>(packet.round.round);
    message->traffic = packet.round.traffic == RadioTraffic::planning ? mrtt_msgs_msg_dds__RadioMessage_Constants_PLANNING
                                                                      : mrtt_msgs_msg_dds__RadioMessage_Constants_MEASUREMENTS;
    assign(message->data, packet.data);
    radio_out_.write(*message);
  }

  // Commands the base with the robot's own decision, or the idle policy's action.
  void act() override {
    const RobotAgent& agent = *rounds_.agent();
    const RobotCommand command = agent.command();
    const Action action = command.action >= 0 ? robot_actions(fleet_, robot_)[static_cast<std::size_t>(command.action)] : Action{};
    command_.write(to_twist(action));
    latency_ = wall_seconds() - started_;
    Sample<RobotTeamMessage> team(mrtt_msgs_msg_dds__RobotTeam__desc);
    team->header = header(stamp_, frame_id_);
    team->robot = copy(name_);
    team->decided = agent.decided();
    team->target = command.target;
    team->action = to_twist(action);
    std::vector<char*> members;
    if (command.status == RobotStatus::assigned) {
      for (const int member : agent.decision().team) members.push_back(copy(names_[static_cast<std::size_t>(member)]));
      team->quality = agent.decision().quality;
    }
    assign(team->team, members);
    team_.write(*team);
    estimates_.write(*to_message(agent.fused(), stamp_, frame_id_));
  }

  void finish(const online::StepDiagnostics& step) override {
    Sample<Diagnostics> diagnostics(mrtt_msgs_msg_dds__RobotDiagnostics__desc);
    diagnostics->header = header(stamp_, frame_id_);
    diagnostics->robot = copy(name_);
    diagnostics->exchange_rounds = static_cast<std::uint32_t>(step.exchange_rounds);
    diagnostics->planning_rounds = static_cast<std::uint32_t>(step.planning_rounds);
    diagnostics->decided = step.decided;
    diagnostics->bytes_sent = step.bytes_sent;
    diagnostics->late_messages = static_cast<std::uint32_t>(step.late_messages);
    diagnostics->latency = latency_;
    assign(diagnostics->heard_exchange, step.heard_exchange);
    assign(diagnostics->heard_planning, step.heard_planning);
    assign(diagnostics->fused_taken_by, step.fused_taken_by);
    assign(diagnostics->fused_target, step.fused_target);
    diagnostics_.write(*diagnostics);
    if (step.unfused > 0) warning_.log(node, name_ + ": " + std::to_string(step.unfused) + " detections not fused (late or malformed)");
  }

  void refused(int sender, const std::string& why) override {
    warning_.log(node, name_ + ": dropped a radio message from robot " + std::to_string(sender) + ": " + why);
  }

  Scenario scenario_;
  Instance fleet_;
  std::vector<std::string> names_;
  int robot_;
  std::string name_;
  RobotAgentSettings settings_;
  online::RoundTiming timing_;
  std::string frame_id_;
  online::RobotRounds rounds_;
  Participant participant_;
  Reader<Odometry> odometry_;
  Reader<MeasurementMessage> detections_;
  Reader<TargetEstimates> priors_;
  Reader<RadioMessage> radio_in_;
  Writer<RadioMessage> radio_out_;
  Writer<Twist> command_;
  Writer<RobotTeamMessage> team_;
  Writer<TargetEstimates> estimates_;
  Writer<Diagnostics> diagnostics_;
  Entity waitset_;
  double received_ = 0.0, stamp_ = 0.0;        ///< the last odometry's stamp, the current step's
  double received_at_ = 0.0, started_ = 0.0;   ///< when they arrived (steady clock)
  double latency_ = 0.0;
  Throttle warning_{};
};

}  // namespace
}  // namespace mrtt::dds_io

int main(int argc, char** argv) {
  using namespace mrtt::dds_io;
  CLI::App app("One mrtt robot's own tracker and planner on DDS, with ROS 2's topics and types (docs/ros2.md)", "mrtt_dds_robot");
  RobotOptions options;
  add_node_options(app, options.node);
  app.add_option("--robot", options.robot, "this robot: its index in the scenario, or its name")->required();
  app.add_option("--algorithm", options.algorithm, "gather, distributed-greedy or auction (default: the scenario's)");
  app.add_option("--round-period", options.rounds.round_period, "s, one round of radio messages (default 0.008)");
  app.add_option("--step-deadline", options.rounds.step_deadline, "s from the step's origin to acting on what it has (default 0.8 dt)");
  app.add_option("--exchange-rounds", options.rounds.exchange_rounds, "rounds of measurement exchange (default: the scenario's hops, else N - 1)");
  return run_node(app, argc, argv, [&] { RobotNode(options).run(); });
}
