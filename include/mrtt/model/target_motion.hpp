#pragma once
/// Motion models of a target's 2-D position, as the tracker predicts them.

#include <Eigen/Core>
#include <variant>

namespace mrtt {

/// Position stays put; all motion is process noise.
struct RandomWalk {};

/// Constant velocity (m/s), i.e. an additive displacement per step.
struct ConstantVelocity {
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

/// Rotation about a fixed centre at a constant turn rate (rad/s): the paper's targets.
struct CircularMotion {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double turn_rate = 0.0;
};

using TargetMotion = std::variant<RandomWalk, ConstantVelocity, CircularMotion>;

/// Position after `dt` seconds: g(y).
Eigen::Vector2d propagate(const TargetMotion& motion, const Eigen::Vector2d& position, double dt);

/// Jacobian G = ∂g/∂y of `propagate` (it does not depend on the position for these models).
Eigen::Matrix2d motion_jacobian(const TargetMotion& motion, double dt);

}  // namespace mrtt
