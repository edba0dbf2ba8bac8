#include "mrtt/model/target_motion.hpp"

#include <Eigen/Geometry>

namespace mrtt {

namespace {

Eigen::Matrix2d rotation(double angle) { return Eigen::Rotation2Dd(angle).toRotationMatrix(); }

struct Propagate {
  const Eigen::Vector2d& y;
  double dt;
  Eigen::Vector2d operator()(const RandomWalk&) const { return y; }
  Eigen::Vector2d operator()(const ConstantVelocity& m) const { return y + m.velocity * dt; }
  Eigen::Vector2d operator()(const CircularMotion& m) const {
    return m.center + rotation(m.turn_rate * dt) * (y - m.center);
  }
};

struct Jacobian {
  double dt;
  Eigen::Matrix2d operator()(const RandomWalk&) const { return Eigen::Matrix2d::Identity(); }
  Eigen::Matrix2d operator()(const ConstantVelocity&) const { return Eigen::Matrix2d::Identity(); }
  Eigen::Matrix2d operator()(const CircularMotion& m) const { return rotation(m.turn_rate * dt); }
};

}  // namespace

Eigen::Vector2d propagate(const TargetMotion& motion, const Eigen::Vector2d& position, double dt) {
  return std::visit(Propagate{position, dt}, motion);
}

Eigen::Matrix2d motion_jacobian(const TargetMotion& motion, double dt) {
  return std::visit(Jacobian{dt}, motion);
}

}  // namespace mrtt
