#include "mrtt/model/target_motion.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace mrtt {
namespace {

WaypointMotion square_route(bool loop) {
  return {.points = {{0, 0}, {10, 0}, {10, 10}, {0, 10}}, .speed = 1.0, .loop = loop};
}

TEST(TargetMotion, ModelsPropagateAsDefined) {
  const Eigen::Vector2d y(3, 4);
  EXPECT_TRUE(propagate(RandomWalk{}, y, 0.5).isApprox(y));
  EXPECT_TRUE(propagate(ConstantVelocity{{1, -2}}, y, 0.5).isApprox(Eigen::Vector2d(3.5, 3)));
  // A quarter turn about (1, 1): (3, 4) - (1, 1) = (2, 3) becomes (-3, 2).
  const Eigen::Vector2d turned = propagate(CircularMotion{{1, 1}, std::numbers::pi / 2}, y, 1.0);
  EXPECT_TRUE(turned.isApprox(Eigen::Vector2d(-2, 3), 1e-12));
}

TEST(TargetMotion, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  const TargetMotion models[] = {RandomWalk{}, ConstantVelocity{{u(rng), u(rng)}},
                                 CircularMotion{{u(rng), u(rng)}, u(rng)}};
  for (const TargetMotion& motion : models) {
    const Eigen::Vector2d y(u(rng), u(rng));
    const double dt = 0.7, h = 1e-6;
    Eigen::Matrix2d numeric;
    for (int c = 0; c < 2; ++c) {
      const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(c);
      numeric.col(c) = (propagate(motion, y + e, dt) - propagate(motion, y - e, dt)) / (2 * h);
    }
    EXPECT_TRUE(motion_jacobian(motion, dt).isApprox(numeric, 1e-8));
  }
  // Waypoints: the identity, exact on a straight leg.
  const WaypointMotion route = square_route(true);
  const Eigen::Vector2d y(4, 0.1), e(1e-6, 0);
  EXPECT_TRUE(((propagate(route, y + e, 0.5) - propagate(route, y - e, 0.5)) / 2e-6)
                  .isApprox(motion_jacobian(route, 0.5).col(0), 1e-6));
}

TEST(TargetMotion, WaypointsAdvanceAlongTheRouteAtTheirSpeed) {
  const WaypointMotion route = square_route(true);
  const Eigen::Vector2d moved = propagate(route, {3, 0}, 0.5);
  EXPECT_TRUE(moved.isApprox(Eigen::Vector2d(3.5, 0), 1e-12));
  // Off the route, it steers back towards it while keeping its speed.
  const Eigen::Vector2d off(3, 1);
  const Eigen::Vector2d back = propagate(route, off, 0.5);
  EXPECT_NEAR((back - off).norm(), 0.5, 1e-12);
  EXPECT_LT(back.y(), off.y());
  EXPECT_GT(back.x(), off.x());
}

TEST(TargetMotion, LoopingRouteIsTravelledAroundAndOpenRouteStopsAtItsEnd) {
  for (const bool loop : {true, false}) {
    const WaypointMotion route = square_route(loop);
    Eigen::Vector2d y(0, 0);
    double max_off_route = 0.0;
    for (int step = 0; step < 90; ++step) {  // 45 m: once round the 40 m square and a bit
      y = propagate(route, y, 0.5);
      const double off = std::min({std::abs(y.y()), std::abs(y.x() - 10), std::abs(y.y() - 10), std::abs(y.x())});
      max_off_route = std::max(max_off_route, off);
    }
    EXPECT_LT(max_off_route, 0.5) << "loop " << loop;  // corners are cut by at most the look-ahead
    // Cutting the four corners shortens the lap, so the looping target is a little past x = 5.
    if (loop) EXPECT_TRUE(std::abs(y.y()) < 0.01 && y.x() > 5 && y.x() < 7) << y.transpose();
    else EXPECT_TRUE(y.isApprox(Eigen::Vector2d(0, 10), 1e-9)) << y.transpose();
  }
}

TEST(TargetMotion, CircularMotionKeepsTheRadius) {
  const CircularMotion motion{{10, 10}, 0.3};
  Eigen::Vector2d y(14, 7);
  for (int step = 0; step < 100; ++step) y = propagate(motion, y, 0.5);
  EXPECT_NEAR((y - motion.center).norm(), 5.0, 1e-9);
}

}  // namespace
}  // namespace mrtt
