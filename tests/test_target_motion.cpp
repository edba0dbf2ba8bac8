#include "mrtt/model/target_motion.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace mrtt {
namespace {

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
}

TEST(TargetMotion, CircularMotionKeepsTheRadius) {
  const CircularMotion motion{{10, 10}, 0.3};
  Eigen::Vector2d y(14, 7);
  for (int step = 0; step < 100; ++step) y = propagate(motion, y, 0.5);
  EXPECT_NEAR((y - motion.center).norm(), 5.0, 1e-9);
}

}  // namespace
}  // namespace mrtt
