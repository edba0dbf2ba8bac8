#include "mrtt/model/target_motion.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace mrtt {

namespace {

Eigen::Matrix2d rotation(double angle) { return Eigen::Rotation2Dd(angle).toRotationMatrix(); }

/// The route as segments a → b, closed when it loops (validated scenarios give a looping
/// route at least three points, an open one at least two).
struct Route {
  const WaypointMotion& motion;
  std::size_t segments() const { return motion.loop ? motion.points.size() : motion.points.size() - 1; }
  const Eigen::Vector2d& start(std::size_t s) const { return motion.points[s]; }
  const Eigen::Vector2d& end(std::size_t s) const { return motion.points[(s + 1) % motion.points.size()]; }
  double length(std::size_t s) const { return (end(s) - start(s)).norm(); }

  /// Arc length of the route point nearest to y.
  double nearest_arc_length(const Eigen::Vector2d& y) const {
    double best_distance = std::numeric_limits<double>::infinity(), best_arc = 0.0, arc = 0.0;
    for (std::size_t s = 0; s < segments(); ++s) {
      const Eigen::Vector2d leg = end(s) - start(s);
      const double squared = leg.squaredNorm();
      const double u = squared > 0.0 ? std::clamp((y - start(s)).dot(leg) / squared, 0.0, 1.0) : 0.0;
      const double distance = (start(s) + u * leg - y).norm();
      if (distance < best_distance) best_distance = distance, best_arc = arc + u * std::sqrt(squared);
      arc += std::sqrt(squared);
    }
    return best_arc;
  }

  /// The route point at arc length `arc`: wrapped when looping, clamped to the ends otherwise.
  Eigen::Vector2d point_at(double arc) const {
    double total = 0.0;
    for (std::size_t s = 0; s < segments(); ++s) total += length(s);
    if (total == 0.0) return start(0);
    arc = motion.loop ? std::fmod(arc, total) : std::min(arc, total);
    for (std::size_t s = 0; s < segments(); ++s) {
      const double l = length(s);
      if (arc <= l && l > 0.0) return start(s) + (arc / l) * (end(s) - start(s));
      arc -= l;
    }
    return end(segments() - 1);
  }
};

Eigen::Vector2d follow_route(const WaypointMotion& m, const Eigen::Vector2d& y, double dt) {
  if (m.points.empty()) return y;
  const double step = m.speed * dt;
  const Eigen::Vector2d aim =
      m.points.size() == 1 ? m.points[0] : Route{m}.point_at(Route{m}.nearest_arc_length(y) + 2.0 * step);
  const Eigen::Vector2d towards = aim - y;
  const double distance = towards.norm();
  return distance <= step ? aim : Eigen::Vector2d(y + (step / distance) * towards);
}

struct Propagate {
  const Eigen::Vector2d& y;
  double dt;
  Eigen::Vector2d operator()(const RandomWalk&) const { return y; }
  Eigen::Vector2d operator()(const ConstantVelocity& m) const { return y + m.velocity * dt; }
  Eigen::Vector2d operator()(const CircularMotion& m) const {
    return m.center + rotation(m.turn_rate * dt) * (y - m.center);
  }
  Eigen::Vector2d operator()(const WaypointMotion& m) const { return follow_route(m, y, dt); }
};

struct Jacobian {
  double dt;
  Eigen::Matrix2d operator()(const RandomWalk&) const { return Eigen::Matrix2d::Identity(); }
  Eigen::Matrix2d operator()(const ConstantVelocity&) const { return Eigen::Matrix2d::Identity(); }
  Eigen::Matrix2d operator()(const CircularMotion& m) const { return rotation(m.turn_rate * dt); }
  Eigen::Matrix2d operator()(const WaypointMotion&) const { return Eigen::Matrix2d::Identity(); }
};

}  // namespace

Eigen::Vector2d propagate(const TargetMotion& motion, const Eigen::Vector2d& position, double dt) {
  return std::visit(Propagate{position, dt}, motion);
}

Eigen::Matrix2d motion_jacobian(const TargetMotion& motion, double dt) {
  return std::visit(Jacobian{dt}, motion);
}

}  // namespace mrtt
