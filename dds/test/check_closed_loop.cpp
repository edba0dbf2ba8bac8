// mrtt_dds_check_closed_loop: the closed-loop tests' judge (docs/ros2.md). On Fast DDS it takes
// the world's truth (rt/mrtt/ground_truth) and the estimates, the planner's tracks
// (rt/mrtt/tracks) or with --robots N every robot's own (rt/robot<i>/estimates), and compares
// their mean tracking error over STEPS steps, matched by stamp (step k: stamp k dt, the world
// started at 0), with the library's simulation of the same scenario over the same steps: within
// 1.5 times it. The wall clock only bounds the wait for a step.
//
// Usage: mrtt_dds_check_closed_loop SCENARIO STEPS [--robots N]   (domain: $ROS_DOMAIN_ID)

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <thread>
#include <utility>

#include "fastdds_peer.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt {
namespace {

namespace fd = fastdds_types;

constexpr double step_timeout = 30.0;  // s without a new complete step fails the check

int fail(const std::string& what) {
  std::fprintf(stderr, "mrtt_dds_check_closed_loop: FAILED: %s\n", what.c_str());
  return 1;
}

double mean_error(const std::vector<Eigen::Vector2d>& estimates, const std::vector<Eigen::Vector2d>& truth) {
  double sum = 0.0;
  for (std::size_t j = 0; j < truth.size(); ++j) sum += (estimates[j] - truth[j]).norm();
  return sum / static_cast<double>(truth.size());
}

int check(const std::string& name, int steps, int robots) {
  const Scenario scenario = resolve_scenario(name);
  const std::size_t targets = scenario.world.targets.size();
  fd::Peer peer;
  peer.register_type<fd::PoseArray>("geometry_msgs::msg::dds_::PoseArray_");
  peer.register_type<fd::TargetEstimates>("mrtt_msgs::msg::dds_::TargetEstimates_");
  eprosima::fastdds::dds::DataReader* truth_in = peer.reader("/mrtt/ground_truth", "geometry_msgs::msg::dds_::PoseArray_");
  std::vector<eprosima::fastdds::dds::DataReader*> sources;
  if (robots == 0) sources.push_back(peer.reader("/mrtt/tracks", "mrtt_msgs::msg::dds_::TargetEstimates_"));
  for (int i = 0; i < robots; ++i)
    sources.push_back(peer.reader("/robot" + std::to_string(i) + "/estimates", "mrtt_msgs::msg::dds_::TargetEstimates_"));

  const auto step_of = [&](const fd::Time& stamp) {
    return static_cast<int>(std::lround((stamp.sec + 1e-9 * stamp.nanosec) / scenario.dt));
  };
  std::map<int, std::vector<Eigen::Vector2d>> truths;                     // by step
  std::vector<std::map<int, std::vector<Eigen::Vector2d>>> estimates(sources.size());  // per source, by step
  std::vector<int> complete;  // steps ≥ 1 with the truth and every source's estimates
  auto progress = std::chrono::steady_clock::now();
  std::size_t seen = 0;  // complete steps at the last progress
  while (static_cast<int>(complete.size()) < steps) {
    while (const std::optional<fd::PoseArray> truth = fd::take<fd::PoseArray>(truth_in, 0.0)) {
      std::vector<Eigen::Vector2d>& positions = truths[step_of(truth->header.stamp)];
      positions.clear();
      for (const fd::Pose& pose : truth->poses) positions.emplace_back(pose.position.x, pose.position.y);
    }
    for (std::size_t s = 0; s < sources.size(); ++s)
      while (const std::optional<fd::TargetEstimates> tracks = fd::take<fd::TargetEstimates>(sources[s], 0.0)) {
        std::vector<Eigen::Vector2d>& means = estimates[s][step_of(tracks->header.stamp)];
        means.clear();
        for (const fd::PoseWithCovariance& target : tracks->targets) means.emplace_back(target.pose.position.x, target.pose.position.y);
      }
    complete.clear();
    for (const auto& [k, truth] : truths) {
      bool all = k >= 1 && truth.size() == targets;
      for (const auto& source : estimates) all = all && source.contains(k) && source.at(k).size() == targets;
      if (all) complete.push_back(k);
    }
    if (complete.size() > seen) seen = complete.size(), progress = std::chrono::steady_clock::now();
    if (std::chrono::steady_clock::now() - progress > std::chrono::duration<double>(step_timeout))
      return fail("no new step in " + std::to_string(step_timeout) + " s, after " + std::to_string(complete.size()));
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  complete.resize(static_cast<std::size_t>(steps));

  // The library over the same steps: its filter (centralized) or every robot's own (decentralized).
  Simulator simulator(scenario);
  std::map<int, double> library_errors;
  for (int k = 1; k <= complete.back(); ++k) {
    const StepRecord& record = simulator.step();
    std::vector<Eigen::Vector2d> truth;
    for (const TargetRecord& target : record.targets) truth.push_back(target.truth);
    const auto means = [](const std::vector<Estimate>& beliefs) {
      std::vector<Eigen::Vector2d> out;
      for (const Estimate& estimate : beliefs) out.push_back(estimate.mean);
      return out;
    };
    double error = 0.0;
    if (robots == 0) {
      std::vector<Estimate> central;
      for (const TargetRecord& target : record.targets) central.push_back(target.estimate);
      error = mean_error(means(central), truth);
    } else {
      for (const std::vector<Estimate>& beliefs : record.beliefs) error += mean_error(means(beliefs), truth);
      error /= static_cast<double>(record.beliefs.size());
    }
    library_errors[k] = error;
  }
  double library = 0.0, dds = 0.0;
  for (const int k : complete) {
    double error = 0.0;
    for (const auto& source : estimates) error += mean_error(source.at(k), truths.at(k));
    dds += error / static_cast<double>(estimates.size());
    library += library_errors.at(k);
  }
  library /= steps;
  dds /= steps;
  std::printf("mrtt_dds_check_closed_loop: %s, steps %d-%d: mean tracking error over DDS %.6f m, library %.6f m (ratio %.4f, at most 1.5)\n",
              name.c_str(), complete.front(), complete.back(), dds, library, dds / library);
  return dds <= 1.5 * library ? 0 : fail("the tracking error over DDS is above 1.5 times the library's");
}

}  // namespace
}  // namespace mrtt

int main(int argc, char** argv) {
  const bool decentralized = argc == 5 && std::string(argv[3]) == "--robots";
  if (argc != 3 && !decentralized) {
    std::fprintf(stderr, "usage: mrtt_dds_check_closed_loop SCENARIO STEPS [--robots N]\n");
    return 2;
  }
  try {
    return mrtt::check(argv[1], std::atoi(argv[2]), decentralized ? std::atoi(argv[4]) : 0);
  } catch (const std::exception& error) {
    return mrtt::fail(error.what());
  }
}
