#include "world.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <utility>

#include "mrtt/sim/simulator.hpp"

namespace mrtt::online {

World::World(Scenario scenario) : scenario_(std::move(scenario)), random_(scenario_.seed) {
  const StepRecord start = Simulator(scenario_).current();  // validates, places the robots
  for (const RobotRecord& robot : start.robots) robots_.push_back(robot.pose);
  for (const TargetRecord& target : start.targets) targets_.push_back(target.truth);
  for (const ScenarioTarget& target : scenario_.targets)
    noise_factors_.push_back(target.process_noise.llt().matrixL());
}

bool World::up(int robot) const {
  for (const RobotFailure& failure : scenario_.failures)
    if (failure.robot == robot && step_ >= failure.step && step_ < failure.recover_step.value_or(step_ + 1))
      return false;
  return true;
}

std::vector<TargetMeasurement> World::advance(std::span<const Action> commands, std::span<const int> target_of_robot) {
  const double dt = scenario_.dt;
  ++step_;  // a robot down at the new step neither moves into it nor measures in it
  for (std::size_t i = 0; i < robots_.size(); ++i)
    if (up(static_cast<int>(i)) && i < commands.size()) robots_[i] = step_unicycle(robots_[i], commands[i], dt);
  for (std::size_t j = 0; j < targets_.size(); ++j) {
    const Eigen::Vector2d w(normal_(random_), normal_(random_));
    targets_[j] = propagate(scenario_.targets[j].motion, targets_[j], dt) + noise_factors_[j] * w;
  }

  std::vector<TargetMeasurement> measurements;
  for (std::size_t i = 0; i < robots_.size() && i < target_of_robot.size(); ++i) {
    const int j = target_of_robot[i];
    if (j < 0 || j >= static_cast<int>(targets_.size()) || !up(static_cast<int>(i))) continue;
    const SensorKind kind = scenario_.robots[i].sensor;
    const double distance = (targets_[j] - Eigen::Vector2d(robots_[i].x, robots_[i].y)).norm();
    const Measurement variances = noise_variances(kind, scenario_.sensor_noise, distance);
    Measurement z = measure(kind, robots_[i], targets_[j]);
    for (int k = 0; k < z.size(); ++k) z(k) += std::sqrt(variances(k)) * normal_(random_);

    TargetMeasurement m{.stamp = time(), .robot = static_cast<int>(i), .target = j, .kind = kind,
                        .sensor_pose = robots_[i]};
    if (kind == SensorKind::bearing) {
      m.bearing = wrap_angle(z(0));
      m.bearing_variance = variances(0);
    } else {
      m.range = std::max(z(0), 0.0);
      m.range_variance = variances(0);
    }
    if (kind == SensorKind::range_bearing) {
      m.bearing = wrap_angle(z(1));
      m.bearing_variance = variances(1);
    }
    measurements.push_back(m);
  }
  return measurements;
}

}  // namespace mrtt::online
