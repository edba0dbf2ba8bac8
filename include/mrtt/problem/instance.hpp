#pragma once
/// One planning step: robots with their sensors and actions, and the targets' a priori estimates.

#include <span>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/estimation/metric.hpp"

namespace mrtt {

struct RobotSpec {
  Pose pose{};
  SensorKind sensor = SensorKind::range_bearing;
  std::vector<Action> actions{};  ///< the robot's own action set; empty: the instance's shared list
};

struct Instance {
  int team_size = 1;                ///< robots per target (n)
  double dt = 0.5;                  ///< seconds each action is held
  Metric metric = Metric::trace;    ///< f in q = f(P⁻) − f(P⁺)
  std::vector<Action> actions{};    ///< shared action set
  SensorNoise sensor_noise{};
  std::vector<RobotSpec> robots{};
  std::vector<Estimate> targets{};  ///< a priori (already predicted) estimates ŷ⁻, P⁻
};

/// The actions a robot chooses from: its own list, or the shared one when it has none.
std::span<const Action> robot_actions(const RobotSpec& robot, std::span<const Action> shared);
inline std::span<const Action> robot_actions(const Instance& instance, int robot) {
  return robot_actions(instance.robots[static_cast<std::size_t>(robot)], instance.actions);
}

/// Throws InvalidInput naming the first offending field (e.g. `targets[3].covariance: not
/// positive definite`): non-finite numbers, team_size < 1, fewer robots than team_size, an empty
/// action set, negative noise, non-positive dt, or a covariance that is not symmetric positive definite.
void validate(const Instance& instance);

/// Throws InvalidInput unless `covariance` is finite, symmetric (to rounding) and positive definite.
void validate_covariance(const Eigen::Matrix2d& covariance, const std::string& where);

}  // namespace mrtt
