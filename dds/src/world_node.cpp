/// mrtt_dds_world: the simulator's world (mrtt::World) as a ROS 2 participant on Cyclone DDS, so
/// a team runs closed loop without ROS (docs/ros2.md). Each step it publishes the robots'
/// detections of the step (the labelled measurements of the teams the planner assigned), then
/// their odometry and the targets' truth; it moves on once the planner answered the step (every
/// robot's cmd_vel and the assignment stamped with the step), or after --step-wait without it,
/// and never faster than --speed times real time. Stamps are --start-time + k dt. With a
/// scenario `communication` section the team is decentralized (mrtt_dds_robot): each robot
/// measures the target its own <robot>/team claims, and the answer is every robot's cmd_vel and
/// team of the step.

#include <mrtt_msgs/msg/Assignment.h>
#include <mrtt_msgs/msg/Measurement.h>
#include <mrtt_msgs/msg/RobotTeam.h>
#include <mrtt_msgs/msg/TargetEstimates.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "messages.hpp"
#include "mrtt/error.hpp"
#include "mrtt/sim/world.hpp"
#include "node_options.hpp"
#include "online/team_claims.hpp"
#include "participant.hpp"

namespace mrtt::dds_io {
namespace {

constexpr const char* node = "mrtt_dds_world";

struct WorldOptions {
  NodeOptions node;
  double speed = 1.0;                 ///< times real time; 0: as fast as the planner answers
  std::optional<double> step_wait{};  ///< wall seconds a step waits for the planner (default dt)
  std::optional<double> start_time{}; ///< stamp of step 0 (default: the system clock's whole seconds)
};

class WorldNode {
 public:
  explicit WorldNode(const WorldOptions& options)
      : world_(load_scenario(options.node)),
        names_(robot_names(options.node, world_.robots().size())),
        frame_id_(options.node.frame_id),
        speed_(options.speed),
        step_wait_(options.step_wait.value_or(world_.scenario().dt)),
        start_time_(options.start_time.value_or(std::floor(
            std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count()))),
        participant_(domain(options.node)),
        priors_(participant_, mrtt_msgs_msg_dds__TargetEstimates__desc, "/mrtt/priors", Qos::latched),
        truth_(participant_, geometry_msgs_msg_dds__PoseArray__desc, "/mrtt/ground_truth", Qos::ros_default),
        assignment_(participant_, mrtt_msgs_msg_dds__Assignment__desc, "/mrtt/assignment", Qos::latched),
        waitset_(dds_create_waitset(participant_.get()), "waitset"),
        decentralized_(world_.scenario().fleet.communication.has_value()),
        commands_(names_.size()),
        teamed_(names_.size()),
        claims_(static_cast<int>(names_.size()), static_cast<int>(world_.targets().size()), 2.0 * world_.scenario().dt) {
    if (!(std::isfinite(speed_) && speed_ >= 0.0))
      throw InvalidInput("--speed", "must be finite and >= 0, got " + std::to_string(speed_));
    if (!(std::isfinite(step_wait_) && step_wait_ > 0.0))
      throw InvalidInput("--step-wait", "must be finite and > 0 seconds, got " + std::to_string(step_wait_));
    if (!std::isfinite(start_time_)) throw InvalidInput("--start-time", "not finite");
    for (const std::string& name : names_) {
      odometry_.emplace_back(participant_, nav_msgs_msg_dds__Odometry__desc, name + "/odom", Qos::ros_default);
      detections_.emplace_back(participant_, mrtt_msgs_msg_dds__Measurement__desc, name + "/detections", Qos::ros_default);
      command_readers_.emplace_back(participant_, geometry_msgs_msg_dds__Twist__desc, name + "/cmd_vel", Qos::ros_default);
      attach(command_readers_.back().get());
      if (!decentralized_) continue;
      team_readers_.emplace_back(participant_, mrtt_msgs_msg_dds__RobotTeam__desc, name + "/team", Qos::ros_default);
      attach(team_readers_.back().get());
    }
    attach(assignment_.get());
    // The trackers' priors, as a deployment would supply them: this world's own draw of them.
    priors_.write(*to_message(world_.initial_estimates(), start_time_, frame_id_));
    std::fprintf(stderr, "%s: scenario %s, %zu robots, %zu targets, dt %.3g s, on DDS domain %d; waiting for the planner\n",
                 node, world_.scenario().name.c_str(), names_.size(), world_.targets().size(), world_.scenario().dt,
                 participant_.domain());
  }

  void run() {
    std::vector<TargetObservation> detections;
    const double began = wall_seconds();
    while (!stop_requested) {
      publish_step(detections);
      if (await_answer() == Answer::none && !started_) continue;  // holds still, repeating step 0, until a first answer
      started_ = true;
      if (speed_ > 0.0) {  // step k + 1 not before (k + 1) dt / speed of wall time
        const double due = began + (world_.step() + 1) * world_.scenario().dt / speed_;
        std::this_thread::sleep_for(std::chrono::duration<double>(std::max(0.0, due - wall_seconds())));
      }
      std::vector<Action> actions;
      for (const std::optional<Action>& command : commands_) actions.push_back(command.value_or(Action{}));
      world_.advance(actions);
      detections = world_.observe(decentralized_ ? claims_.measuring(wall_seconds()) : teams_);
    }
  }

 private:
  void attach(dds_entity_t reader) {
    const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);  // deleted with its reader
    const dds_return_t result = condition < 0 ? condition : dds_waitset_attach(waitset_.get(), condition, 0);
    if (result < 0) throw IoError("waitset", std::string("DDS: ") + dds_strretcode(result));
  }

  double stamp() const { return start_time_ + world_.time(); }

  // The detections first, acknowledged, so the planner holds them when the odometry completes its step.
  void publish_step(const std::vector<TargetObservation>& detections) {
    for (TargetObservation m : detections) {
      m.stamp += start_time_;
      detections_[static_cast<std::size_t>(m.robot)].write(*to_message(m, names_[static_cast<std::size_t>(m.robot)], frame_id_));
    }
    for (const Writer<MeasurementMessage>& writer : detections_)
      if (!writer.acknowledged(step_wait_)) ack_warning_.log(node, "detections on " + writer.topic() + " not acknowledged in time");
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (world_.up(static_cast<int>(i)))
        odometry_[i].write(*to_odometry(world_.robots()[i], stamp(), frame_id_, names_[i] + "/base_link"));
    truth_.write(*to_pose_array(world_.targets(), stamp(), frame_id_));
  }

  // The answer to this step: a cmd_vel for every robot and the planner's assignment stamped with
  // the step, or decentralized every robot's team of the step. Partial when --step-wait passed
  // with only some of it (the commands missing are zero), none without a command.
  enum class Answer { none, partial, complete };
  Answer await_answer() {
    std::fill(commands_.begin(), commands_.end(), std::nullopt);
    std::fill(teamed_.begin(), teamed_.end(), false);
    bool assigned = decentralized_;
    const double until = wall_seconds() + step_wait_;
    for (;;) {
      for (std::size_t i = 0; i < names_.size(); ++i)
        command_readers_[i].take_each([&](const Twist& twist) { commands_[i] = to_action(twist); });
      assignment_.take_each([&](const AssignmentMessage& message) {
        if (std::abs(to_seconds(message.header.stamp) - stamp()) > 1e-6) return;  // another step's
        teams_ = to_teams(message, names_, world_.targets().size());
        assigned = true;
      });
      for (std::size_t i = 0; i < team_readers_.size(); ++i)
        team_readers_[i].take_each([&](const mrtt_msgs_msg_dds__RobotTeam_& message) { on_team(i, message); });
      if (assigned && std::all_of(commands_.begin(), commands_.end(), [](const auto& c) { return c.has_value(); }) &&
          (!decentralized_ || std::all_of(teamed_.begin(), teamed_.end(), [](bool t) { return t; })))
        return Answer::complete;
      const double left = until - wall_seconds();
      if (left <= 0.0 || stop_requested)
        return std::any_of(commands_.begin(), commands_.end(), [](const auto& c) { return c.has_value(); }) ? Answer::partial
                                                                                                        : Answer::none;
      dds_waitset_wait(waitset_.get(), nullptr, 0, static_cast<dds_duration_t>(std::min(left, 0.1) * 1e9));
    }
  }

  // Decentralized: robot i measures the target its own decision claims.
  void on_team(std::size_t robot, const mrtt_msgs_msg_dds__RobotTeam_& message) {
    std::vector<int> team;
    for (std::uint32_t k = 0; k < message.team._length; ++k) {
      const auto name = std::find(names_.begin(), names_.end(), message.team._buffer[k]);
      if (name != names_.end()) team.push_back(static_cast<int>(name - names_.begin()));
    }
    claims_.claim(static_cast<int>(robot), message.target, std::move(team), message.decided && message.quality > 0.0,
                  wall_seconds());
    if (std::abs(to_seconds(message.header.stamp) - stamp()) <= 1e-6) teamed_[robot] = true;
  }

  World world_;
  std::vector<std::string> names_;
  std::string frame_id_;
  double speed_, step_wait_, start_time_;
  Participant participant_;
  Writer<TargetEstimates> priors_;
  Writer<PoseArray> truth_;
  Reader<AssignmentMessage> assignment_;
  std::vector<Writer<Odometry>> odometry_{};
  std::vector<Writer<MeasurementMessage>> detections_{};
  std::vector<Reader<Twist>> command_readers_{};
  std::vector<Reader<mrtt_msgs_msg_dds__RobotTeam_>> team_readers_{};
  Entity waitset_;
  bool decentralized_;
  std::vector<std::optional<Action>> commands_;
  std::vector<bool> teamed_;  ///< decentralized: whose team of this step came
  online::TeamClaims claims_;
  std::vector<TeamAssignment> teams_{};
  bool started_ = false;
  Throttle ack_warning_{};
};

}  // namespace
}  // namespace mrtt::dds_io

int main(int argc, char** argv) {
  using namespace mrtt::dds_io;
  CLI::App app("The mrtt simulated world on DDS, with ROS 2's topics and types (docs/ros2.md)", "mrtt_dds_world");
  WorldOptions options;
  add_node_options(app, options.node);
  app.add_option("--speed", options.speed, "times real time (default 1); 0: as fast as the planner answers");
  app.add_option("--step-wait", options.step_wait, "wall seconds a step waits for the planner's answer (default dt)");
  app.add_option("--start-time", options.start_time, "stamp of step 0, s (default: the system clock)");
  return run_node(app, argc, argv, [&] { WorldNode(options).run(); });
}
