// mrtt_dds_check_closed_loop: the closed-loop test's judge (docs/ros2.md). On Fast DDS it takes
// the world's truth (rt/mrtt/ground_truth) and the planner's tracks (rt/mrtt/tracks) for STEPS
// steps and compares their mean tracking error, per step by stamp, with the library's simulation
// of the same scenario: within 1.5 times it. The wall clock only bounds the wait for a step.
//
// Usage: mrtt_dds_check_closed_loop SCENARIO STEPS   (domain: $ROS_DOMAIN_ID)

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>

#include "fastdds_peer.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt {
namespace {

namespace fd = fastdds_types;

constexpr double step_timeout = 30.0;  // s: a step's output not there by then fails the check

int fail(const std::string& what) {
  std::fprintf(stderr, "mrtt_dds_check_closed_loop: FAILED: %s\n", what.c_str());
  return 1;
}

using Stamp = std::pair<std::int32_t, std::uint32_t>;

int check(const std::string& name, int steps) {
  const Scenario scenario = resolve_scenario(name);
  const char* domain_text = std::getenv("ROS_DOMAIN_ID");
  fd::Peer peer(domain_text ? std::atoi(domain_text) : 0);
  peer.register_type<fd::PoseArray>("geometry_msgs::msg::dds_::PoseArray_");
  peer.register_type<fd::TargetEstimates>("mrtt_msgs::msg::dds_::TargetEstimates_");
  eprosima::fastdds::dds::DataReader* truth_in = peer.reader("/mrtt/ground_truth", "geometry_msgs::msg::dds_::PoseArray_");
  eprosima::fastdds::dds::DataReader* tracks_in = peer.reader("/mrtt/tracks", "mrtt_msgs::msg::dds_::TargetEstimates_");

  // The world's step s (stamp start + s dt) against the simulator's record of step s.
  std::map<Stamp, fd::PoseArray> truths;
  std::map<Stamp, double> errors;  // per step: mean over the targets
  std::optional<Stamp> first;
  while (static_cast<int>(errors.size()) < steps + 1) {
    const std::optional<fd::TargetEstimates> tracks = fd::take<fd::TargetEstimates>(tracks_in, step_timeout);
    if (!tracks) return fail("no tracks after " + std::to_string(errors.size()) + " steps");
    const Stamp stamp{tracks->header.stamp.sec, tracks->header.stamp.nanosec};
    while (!truths.contains(stamp)) {
      const std::optional<fd::PoseArray> truth = fd::take<fd::PoseArray>(truth_in, step_timeout);
      if (!truth) return fail("no truth for the tracks stamped " + std::to_string(stamp.first));
      truths.emplace(Stamp{truth->header.stamp.sec, truth->header.stamp.nanosec}, *truth);
    }
    const fd::PoseArray& truth = truths.at(stamp);
    if (tracks->targets.size() != truth.poses.size() || truth.poses.size() != scenario.targets.size())
      return fail("tracks of " + std::to_string(tracks->targets.size()) + " targets, truth of " + std::to_string(truth.poses.size()));
    double sum = 0.0;
    for (std::size_t j = 0; j < truth.poses.size(); ++j)
      sum += std::hypot(tracks->targets[j].pose.position.x - truth.poses[j].position.x,
                        tracks->targets[j].pose.position.y - truth.poses[j].position.y);
    if (!first) first = stamp;
    errors.emplace(stamp, sum / static_cast<double>(truth.poses.size()));
  }
  if (errors.begin()->first != *first) return fail("tracks arrived out of order");

  Simulator simulator(scenario);
  double library = 0.0, dds = 0.0;
  auto step = std::next(errors.begin());  // the first tracks are the priors, before any step
  for (int k = 1; k <= steps; ++k, ++step) {
    const StepRecord& record = simulator.step();
    double sum = 0.0;
    for (const TargetRecord& target : record.targets) sum += (target.estimate.mean - target.truth).norm();
    library += sum / static_cast<double>(record.targets.size());
    dds += step->second;
  }
  library /= steps;
  dds /= steps;
  std::printf("mrtt_dds_check_closed_loop: %s, %d steps: mean tracking error over DDS %.6f m, library %.6f m (ratio %.4f, at most 1.5)\n",
              name.c_str(), steps, dds, library, dds / library);
  return dds <= 1.5 * library ? 0 : fail("the tracking error over DDS is above 1.5 times the library's");
}

}  // namespace
}  // namespace mrtt

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: mrtt_dds_check_closed_loop SCENARIO STEPS\n");
    return 2;
  }
  try {
    return mrtt::check(argv[1], std::atoi(argv[2]));
  } catch (const std::exception& error) {
    return mrtt::fail(error.what());
  }
}
