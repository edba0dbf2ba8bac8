#include "mrtt/quality/team_quality.hpp"

#include <cassert>

namespace mrtt {

Pose pose_after_action(const Instance& instance, int robot, int action) {
  return step_unicycle(instance.robots[static_cast<std::size_t>(robot)].pose,
                       robot_actions(instance, robot)[static_cast<std::size_t>(action)], instance.dt);
}

Eigen::Matrix2d action_information(const Instance& instance, int robot, int action, int target) {
  return measurement_information(instance.robots[static_cast<std::size_t>(robot)].sensor, instance.sensor_noise,
                                 pose_after_action(instance, robot, action),
                                 instance.targets[static_cast<std::size_t>(target)].mean);
}

Eigen::Matrix2d team_posterior(const Instance& instance, int target, std::span<const int> robots,
                               std::span<const int> actions) {
  assert(robots.size() == actions.size());
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (std::size_t k = 0; k < robots.size(); ++k)
    information += action_information(instance, robots[k], actions[k], target);
  return planning_update(instance.targets[static_cast<std::size_t>(target)].covariance, information);
}

double team_quality(const Instance& instance, int target, std::span<const int> robots,
                    std::span<const int> actions) {
  const Eigen::Matrix2d& prior = instance.targets[static_cast<std::size_t>(target)].covariance;
  return quality(instance.metric, prior, team_posterior(instance, target, robots, actions));
}

}  // namespace mrtt
