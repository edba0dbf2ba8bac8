// mrtt_dds_check_planner: the cross-vendor test's peer (docs/ros2.md). On Fast DDS it plays the
// robots for mrtt_dds_planner on Cyclone DDS: per step it publishes each robot's odometry, takes
// its cmd_vel and the tracks, then moves the library's World by those commands and publishes the
// measurements it takes as detections. Beside it runs the library's Simulator on the same
// scenario: every command must be the action the simulator's robot executed, and the tracks its
// estimates, bit for bit, step after step; judged per step, never by the wall clock (which only
// bounds how long it waits for a step's output).
//
// Usage: mrtt_dds_check_planner SCENARIO STEPS   (domain: $ROS_DOMAIN_ID; robots robot0, robot1, ...)

#include <fastdds/dds/publisher/DataWriter.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "fastdds_peer.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"
#include "mrtt/sim/world.hpp"

namespace mrtt {
namespace {

using fastdds_types::Peer;
using fastdds_types::matched;
namespace fd = fastdds_types;
using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::DataWriter;

constexpr double step_timeout = 30.0;  // s: a step's output not there by then fails the check

fd::Header header(double stamp) {
  const double whole = std::floor(stamp);
  return {.stamp = {static_cast<std::int32_t>(whole), static_cast<std::uint32_t>(std::lround((stamp - whole) * 1e9))},
          .frame_id = "world"};
}

fd::Odometry odometry(const Pose& pose, double stamp, const std::string& robot) {
  fd::Odometry message;
  message.header = header(stamp);
  message.child_frame_id = robot + "/base_link";
  message.pose.pose.position = {pose.x, pose.y, 0.0};
  message.pose.pose.orientation = {0.0, 0.0, std::sin(pose.theta / 2.0), std::cos(pose.theta / 2.0)};
  return message;
}

fd::Measurement detection(const TargetObservation& m, const std::string& robot) {
  const Observation& z = m.observation;
  fd::Measurement message{.header = header(m.stamp), .robot = robot, .target = static_cast<std::uint32_t>(m.target),
                          .kind = static_cast<std::uint8_t>(z.sensor == SensorKind::range ? 0 : z.sensor == SensorKind::bearing ? 1 : 2),
                          .sensor_pose = {z.pose.x, z.pose.y, z.pose.theta}};
  if (measures_range(z.sensor)) message.range = z.value(0);
  if (measures_bearing(z.sensor)) message.bearing = z.value(z.value.size() - 1);
  return message;
}

fd::TargetEstimates priors(const std::vector<Estimate>& estimates) {
  fd::TargetEstimates message;
  message.header = header(0.0);
  for (const Estimate& estimate : estimates) {
    fd::PoseWithCovariance& target = message.targets.emplace_back();
    target.pose.position = {estimate.mean.x(), estimate.mean.y(), 0.0};
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 2; ++c) target.covariance[static_cast<std::size_t>(6 * r + c)] = estimate.covariance(r, c);
  }
  return message;
}

int fail(const std::string& what) {
  std::fprintf(stderr, "mrtt_dds_check_planner: FAILED: %s\n", what.c_str());
  return 1;
}

int check(const std::string& name, int steps) {
  const Scenario scenario = resolve_scenario(name);
  const auto robots = static_cast<int>(scenario.fleet.robots.size());
  Peer peer;
  peer.register_type<fd::Odometry>("nav_msgs::msg::dds_::Odometry_");
  peer.register_type<fd::Twist>("geometry_msgs::msg::dds_::Twist_");
  peer.register_type<fd::Measurement>("mrtt_msgs::msg::dds_::Measurement_");
  peer.register_type<fd::TargetEstimates>("mrtt_msgs::msg::dds_::TargetEstimates_");
  // Readers first, and the priors' writer last: see the discovery below.
  std::vector<std::string> names;
  std::vector<DataReader*> commands_in;
  for (int i = 0; i < robots; ++i) {
    names.push_back("robot" + std::to_string(i));
    commands_in.push_back(peer.reader("/" + names.back() + "/cmd_vel", "geometry_msgs::msg::dds_::Twist_"));
  }
  DataReader* tracks_in = peer.reader("/mrtt/tracks", "mrtt_msgs::msg::dds_::TargetEstimates_");
  std::vector<DataWriter*> odometry_out, detections_out;
  for (const std::string& robot : names) {
    odometry_out.push_back(peer.writer("/" + robot + "/odom", "nav_msgs::msg::dds_::Odometry_"));
    detections_out.push_back(peer.writer("/" + robot + "/detections", "mrtt_msgs::msg::dds_::Measurement_"));
  }
  DataWriter* priors_out = peer.writer("/mrtt/priors", "mrtt_msgs::msg::dds_::TargetEstimates_", /*latched=*/true);

  // Discovery: exactly one planner (a second one would be another test's on this domain).
  const auto all_matched = [&] {
    bool all = matched(priors_out) == 1 && matched(tracks_in) == 1;
    for (int i = 0; i < robots; ++i)
      all = all && matched(odometry_out[static_cast<std::size_t>(i)]) == 1 &&
            matched(detections_out[static_cast<std::size_t>(i)]) == 1 && matched(commands_in[static_cast<std::size_t>(i)]) == 1;
    return all;
  };
  for (int waited = 0; !all_matched(); ++waited) {
    if (waited == 600) return fail("the planner's endpoints were not all matched, once each, within 60 s");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }

  // The planner acknowledging the priors has matched their writer, announced after the others
  // on the same reliable discovery writer, so its readers of our odometry and detections exist.
  // Its writers learn of our readers from a second discovery writer: a settling time covers them.
  fd::TargetEstimates prior = priors(initial_estimates(scenario));
  priors_out->write(&prior);
  if (priors_out->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(step_timeout)) !=
      eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return fail("the priors were not acknowledged");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  Simulator simulator(scenario);
  World world(scenario);
  const Instance fleet = planning_instance(scenario);
  int commands_checked = 0;
  std::vector<double> latencies;  // s, per step: the first odometry written to the last cmd_vel taken, for information
  for (int k = 1; k <= steps; ++k) {
    const double now = world.time();
    const auto sent = std::chrono::steady_clock::now();
    for (int i = 0; i < robots; ++i)  // a robot down for the step to come sends no odometry
      if (!is_down(scenario, i, k)) {
        fd::Odometry message = odometry(world.robots()[static_cast<std::size_t>(i)], now, names[static_cast<std::size_t>(i)]);
        odometry_out[static_cast<std::size_t>(i)]->write(&message);
      }
    std::vector<Action> commands;
    for (int i = 0; i < robots; ++i) {
      const std::optional<fd::Twist> twist = fd::take<fd::Twist>(commands_in[static_cast<std::size_t>(i)], step_timeout);
      if (!twist) return fail("no cmd_vel of " + names[static_cast<std::size_t>(i)] + " at step " + std::to_string(k));
      commands.push_back({twist->linear.x, twist->angular.z});
    }
    latencies.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count());
    const std::optional<fd::TargetEstimates> tracks = fd::take<fd::TargetEstimates>(tracks_in, step_timeout);
    if (!tracks) return fail("no tracks at step " + std::to_string(k));
    if (tracks->targets.size() != scenario.world.targets.size())
      return fail(std::to_string(tracks->targets.size()) + " tracks at step " + std::to_string(k));
    if (k > 1)  // the planner's estimates, predicted to the step, are the simulator's after the last step
      for (std::size_t j = 0; j < tracks->targets.size(); ++j) {
        const Estimate& sim = simulator.current().targets[j].estimate;
        const fd::PoseWithCovariance& got = tracks->targets[j];
        const bool same = got.pose.position.x == sim.mean.x() && got.pose.position.y == sim.mean.y() &&
                          got.covariance[0] == sim.covariance(0, 0) && got.covariance[1] == sim.covariance(0, 1) &&
                          got.covariance[6] == sim.covariance(1, 0) && got.covariance[7] == sim.covariance(1, 1);
        if (!same) return fail("step " + std::to_string(k - 1) + ", target " + std::to_string(j) + ": tracks differ from the simulator's estimate");
      }

    const StepRecord& record = simulator.step();
    std::vector<TeamAssignment> teams;
    for (std::size_t j = 0; j < record.targets.size(); ++j)
      if (!record.targets[j].robots.empty()) teams.push_back({.target = static_cast<int>(j), .robots = record.targets[j].robots});
    for (int i = 0; i < robots; ++i) {
      const RobotRecord& robot = record.robots[static_cast<std::size_t>(i)];
      const Action executed = robot.action < 0 ? Action{} : robot_actions(fleet, i)[static_cast<std::size_t>(robot.action)];
      const Action& got = commands[static_cast<std::size_t>(i)];
      if (got.v != executed.v || got.omega != executed.omega)
        return fail("step " + std::to_string(k) + ", " + names[static_cast<std::size_t>(i)] + ": cmd_vel (" + std::to_string(got.v) +
                    ", " + std::to_string(got.omega) + "), the simulator's robot executed (" + std::to_string(executed.v) + ", " +
                    std::to_string(executed.omega) + ")");
      ++commands_checked;
    }

    world.advance(commands);
    for (const TargetObservation& measurement : world.observe(teams)) {
      fd::Measurement message = detection(measurement, names[static_cast<std::size_t>(measurement.robot)]);
      detections_out[static_cast<std::size_t>(measurement.robot)]->write(&message);
    }
    // Acknowledged by the planner before the next odometry, which completes the step that fuses them.
    for (DataWriter* writer : detections_out)
      if (writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(step_timeout)) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
        return fail("detections not acknowledged at step " + std::to_string(k));
  }
  std::printf("mrtt_dds_check_planner: %s, %d steps: %d commands over DDS equal the simulator's actions, the tracks its estimates\n",
              name.c_str(), steps, commands_checked);
  std::ranges::sort(latencies);
  std::printf("mrtt_dds_check_planner: step latency, odometry out to every cmd_vel in: median %.2f ms, max %.2f ms\n",
              1e3 * latencies[latencies.size() / 2], 1e3 * latencies.back());
  return 0;
}

}  // namespace
}  // namespace mrtt

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: mrtt_dds_check_planner SCENARIO STEPS\n");
    return 2;
  }
  try {
    return mrtt::check(argv[1], std::atoi(argv[2]));
  } catch (const std::exception& error) {
    return mrtt::fail(error.what());
  }
}
