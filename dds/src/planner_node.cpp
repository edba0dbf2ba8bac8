/// mrtt_dds_planner: the central planner as a ROS 2 participant on Cyclone DDS, without ROS 2
/// (docs/ros2.md lists its topics and options). It tracks the targets from the robots'
/// labelled detections and at every step assigns the robots with actions: the same
/// online::TeamPlanner as the ROS 1 planner node, clocked by the odometry stamps.

#include <mrtt_msgs/msg/Assignment.h>
#include <mrtt_msgs/msg/Measurement.h>
#include <mrtt_msgs/msg/TargetEstimates.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "messages.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "node_options.hpp"
#include "online/team_planner.hpp"
#include "participant.hpp"
#include "step_trigger.hpp"

namespace mrtt::dds_io {
namespace {

constexpr const char* node = "mrtt_dds_planner";

struct PlannerOptions {
  NodeOptions node;
  online::TrackerOverrides tracker{};
  std::optional<double> pose_timeout{}, time_limit{}, step_wait{};
};

double positive(const std::optional<double>& value, double fallback, const char* name) {
  const double seconds = value.value_or(fallback);
  if (!(std::isfinite(seconds) && seconds > 0.0))
    throw InvalidInput(name, "must be finite and > 0 seconds, got " + std::to_string(seconds));
  return seconds;
}

class PlannerNode {
 public:
  explicit PlannerNode(const PlannerOptions& options)
      : planner_(make_planner(options)),
        names_(robot_names(options.node, scenario().fleet.robots.size())),
        frame_id_(options.node.frame_id),
        participant_(domain(options.node)),
        trigger_(static_cast<int>(names_.size()), scenario().dt,
                 positive(options.step_wait, 0.5 * scenario().dt, "--step-wait")),
        priors_(participant_, mrtt_msgs_msg_dds__TargetEstimates__desc, "/mrtt/priors", Qos::latched),
        tracks_(participant_, mrtt_msgs_msg_dds__TargetEstimates__desc, "/mrtt/tracks", Qos::ros_default),
        assignment_(participant_, mrtt_msgs_msg_dds__Assignment__desc, "/mrtt/assignment", Qos::latched),
        waitset_(dds_create_waitset(participant_.get()), "waitset") {
    for (const std::string& name : names_) {
      odometry_.emplace_back(participant_, nav_msgs_msg_dds__Odometry__desc, name + "/odom", Qos::ros_default);
      detections_.emplace_back(participant_, mrtt_msgs_msg_dds__Measurement__desc, name + "/detections", Qos::ros_default);
      commands_.emplace_back(participant_, geometry_msgs_msg_dds__Twist__desc, name + "/cmd_vel", Qos::ros_default);
    }
    attach(priors_.get());
    for (std::size_t i = 0; i < names_.size(); ++i) {
      attach(odometry_[i].get());
      attach(detections_[i].get());
    }
    std::fprintf(stderr, "%s: %zu robots, %zu targets, %s with teams of %d, on DDS domain %d\n", node, names_.size(),
                 scenario().world.targets.size(), std::string(to_string(scenario().tracker.algorithm)).c_str(),
                 scenario().tracker.team_size, participant_.domain());
  }

  void run() {
    while (!stop_requested) {
      double wait = 0.1;
      if (const std::optional<double> deadline = trigger_.deadline())
        wait = std::clamp(*deadline - wall_seconds(), 0.0, wait);
      dds_waitset_wait(waitset_.get(), nullptr, 0, static_cast<dds_duration_t>(wait * 1e9));
      receive();
      if (const std::optional<double> time = trigger_.due(wall_seconds())) {
        if (planner_.has_priors()) {
          plan(*time);
          trigger_.planned();
        } else {
          priors_warning_.log(node, "waiting for the targets' priors on mrtt/priors");
          trigger_.skipped();
        }
      }
    }
  }

 private:
  static online::TeamPlanner make_planner(const PlannerOptions& options) {
    Scenario scenario = load_scenario(options.node);
    online::apply(options.tracker, scenario, option_name);
    // TeamPlanner would track such a scenario's scans, which the DDS nodes do not carry yet.
    if (tracks_detections(scenario))
      throw InvalidInput("tracker.association", "the DDS planner fuses labelled measurements only (known), got " +
                                                    std::string(association_name(scenario.tracker.association)));
    const double pose_timeout = positive(options.pose_timeout, 3.0 * scenario.dt, "--pose-timeout");
    const double time_limit = positive(options.time_limit, 0.5 * scenario.dt, "--time-limit");
    return online::TeamPlanner(std::move(scenario), pose_timeout, time_limit);
  }

  const Scenario& scenario() const { return planner_.scenario(); }

  void attach(dds_entity_t reader) {
    const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);  // deleted with its reader
    const dds_return_t result = condition < 0 ? condition : dds_waitset_attach(waitset_.get(), condition, 0);
    if (result < 0) throw IoError("waitset", std::string("DDS: ") + dds_strretcode(result));
  }

  // The detections before the odometry: a step's odometry completes it, so whatever a robot
  // published before its odometry (and the reader held when the odometry came) is fused in it.
  void receive() {
    priors_.take_each([&](const TargetEstimates& message) {
      try {
        planner_.set_priors(to_estimates(message));
      } catch (const InvalidInput& error) {
        priors_warning_.log(node, std::string("dropped the priors: ") + error.what());
      }
    });
    for (std::size_t i = 0; i < names_.size(); ++i)
      detections_[i].take_each([&](const MeasurementMessage& message) { on_detection(static_cast<int>(i), message); });
    const double wall = wall_seconds();
    for (std::size_t i = 0; i < names_.size(); ++i)
      odometry_[i].take_each([&](const Odometry& message) {
        const double stamp = to_seconds(message.header.stamp);
        if (!planner_.roster().report(static_cast<int>(i), to_pose(message), stamp))
          pose_warning_.log(node, "dropped a non-finite pose of " + names_[i]);
        else
          trigger_.report(static_cast<int>(i), stamp, wall);
      });
  }

  void on_detection(int robot, const MeasurementMessage& message) {
    const std::string& name = names_[static_cast<std::size_t>(robot)];
    const bool named = message.robot == nullptr || *message.robot == '\0' || name == message.robot;
    std::optional<TargetObservation> measurement;
    if (named) measurement = to_observation(message, robot);
    const FuseResult result = measurement ? planner_.receive(*measurement) : FuseResult::malformed;
    if (result == FuseResult::malformed)
      detection_warning_.log(node, "dropped a malformed detection on " + name + "/detections (robot \"" +
                                       (message.robot ? message.robot : "") + "\", target " +
                                       std::to_string(message.target) + ", kind " + std::to_string(message.kind) + ")");
    else if (result == FuseResult::out_of_order)
      detection_warning_.log(node, "dropped an out-of-order detection of target " + std::to_string(message.target) +
                                       " by " + name + " (stamp " + std::to_string(to_seconds(message.header.stamp)) + ")");
  }

  void plan(double time) {
    try {
      const online::TeamPlan plan = planner_.plan(time);
      for (std::size_t i = 0; i < commands_.size(); ++i) commands_[i].write(to_twist(plan.commands[i]));
      tracks_.write(*to_message(planner_.targets()->predicted(time), time, frame_id_));
      assignment_.write(*to_message(plan, names_, time));
    } catch (const std::exception& error) {
      plan_warning_.log(node, std::string("planning failed, robots not commanded this step: ") + error.what());
    }
  }

  online::TeamPlanner planner_;
  std::vector<std::string> names_;
  std::string frame_id_;
  Participant participant_;
  StepTrigger trigger_;
  Reader<TargetEstimates> priors_;
  Writer<TargetEstimates> tracks_;
  Writer<AssignmentMessage> assignment_;
  std::vector<Reader<Odometry>> odometry_{};
  std::vector<Reader<MeasurementMessage>> detections_{};
  std::vector<Writer<Twist>> commands_{};
  Entity waitset_;
  Throttle pose_warning_{}, detection_warning_{}, priors_warning_{}, plan_warning_{};
};

}  // namespace
}  // namespace mrtt::dds_io

int main(int argc, char** argv) {
  using namespace mrtt::dds_io;
  CLI::App app("The mrtt central planner on DDS, with ROS 2's topics and types (docs/ros2.md)", "mrtt_dds_planner");
  PlannerOptions options;
  add_node_options(app, options.node);
  app.add_option("--algorithm", options.tracker.algorithm, "greedy, optimal, exhaustive or random (default: the scenario's)");
  app.add_option("--team-size", options.tracker.team_size, "robots per target (default: the scenario's)");
  app.add_option("--metric", options.tracker.metric, "trace, logdet or max_eigenvalue (default: the scenario's)");
  app.add_option("--pose-timeout", options.pose_timeout, "seconds of odometry stamps after which a silent robot is down (default 3 dt)");
  app.add_option("--time-limit", options.time_limit, "seconds optimal may search (default dt / 2)");
  app.add_option("--step-wait", options.step_wait, "wall seconds a step waits for every robot's odometry (default dt / 2)");
  return run_node(app, argc, argv, [&] { PlannerNode(options).run(); });
}
