#pragma once
/// Motion models of a target's 2-D position, as the tracker predicts them.

#include <Eigen/Core>
#include <variant>
#include <vector>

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

/// Along a polyline route at constant speed (m/s), steering towards the route point a
/// look-ahead of two steps beyond the nearest route point, so a target pushed off the route by
/// noise returns to it. `loop` closes the route (last point back to the first); an open route
/// ends at its last point, where the target stops.
struct WaypointMotion {
  std::vector<Eigen::Vector2d> points{};
  double speed = 1.0;
  bool loop = true;
};

using TargetMotion = std::variant<RandomWalk, ConstantVelocity, CircularMotion, WaypointMotion>;

/// Position after `dt` seconds: g(y).
Eigen::Vector2d propagate(const TargetMotion& motion, const Eigen::Vector2d& position, double dt);

/// Jacobian G = ∂g/∂y of `propagate` (it does not depend on the position for these models).
/// For waypoints it is the identity: the step along the route is treated as a constant
/// displacement, exact on straight legs away from corners.
Eigen::Matrix2d motion_jacobian(const TargetMotion& motion, double dt);

}  // namespace mrtt
