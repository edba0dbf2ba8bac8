#include "mrtt/quality/team_quality.hpp"

#include <cassert>

namespace mrtt {

Pose pose_after_action(const Instance& instance, int robot, int action) {
  return step_unicycle(instance.robots[static_cast<std::size_t>(robot)].pose,
                       robot_actions(instance, robot)[static_cast<std::size_t>(action)], instance.dt, instance.unicycle);
}

bool in_reach(const Instance& instance, int robot, int target) {
  const SensingRegion region = sensing_region(instance, robot);
  if (region.unlimited()) return true;
  const Eigen::Vector2d& mean = instance.targets[static_cast<std::size_t>(target)].mean;
  for (int k = 0, A = static_cast<int>(robot_actions(instance, robot).size()); k < A; ++k)
    if (region.contains(pose_after_action(instance, robot, k), mean)) return true;
  return false;
}

Eigen::Matrix2d action_information(const Instance& instance, int robot, int action, int target) {
  return measurement_information(instance.robots[static_cast<std::size_t>(robot)].sensor, instance.sensor_noise,
                                 pose_after_action(instance, robot, action),
                                 instance.targets[static_cast<std::size_t>(target)].mean, sensing_region(instance, robot));
}

namespace {

Eigen::Matrix2d team_information(const Instance& instance, int target, std::span<const int> robots,
                                 std::span<const int> actions) {
  assert(robots.size() == actions.size());
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < robots.size(); ++k)
    information += action_information(instance, robots[k], actions[k], target);
  return information;
}

}  // namespace

double information_quality(const Instance& instance, int target, const Eigen::Matrix2d& information) {
  const Eigen::Matrix2d& prior = instance.targets[static_cast<std::size_t>(target)].covariance;
  return quality(instance.metric, prior, planning_update(prior, information));
}

double team_quality(const Instance& instance, int target, std::span<const int> robots,
                    std::span<const int> actions) {
  return information_quality(instance, target, team_information(instance, target, robots, actions));
}

}  // namespace mrtt
