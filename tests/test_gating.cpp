// Gating against the chi-square distribution's own CDF and the Gaussian density written out.

#include "mrtt/tracking/gating.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <numbers>

#include "mrtt/error.hpp"

namespace mrtt {
namespace {

TEST(ChiSquareQuantile, InvertsTheCdfOfOneAndTwoDegreesOfFreedom) {
  for (const double p : {1e-6, 0.1, 0.5, 0.9, 0.95, 0.99, 0.999, 1 - 1e-12}) {
    const double one = chi_square_quantile(p, 1), two = chi_square_quantile(p, 2);
    EXPECT_NEAR(std::erfc(std::sqrt(one / 2.0)), 1.0 - p, 4e-16 + 1e-14 * (1.0 - p)) << p;  // P(X² > γ) = 1 − p
    EXPECT_NEAR(std::exp(-two / 2.0), 1.0 - p, 1e-14 * (1.0 - p) + 1e-16) << p;
  }
  // Tabulated values (any statistics table).
  EXPECT_NEAR(chi_square_quantile(0.95, 1), 3.841458820694124, 1e-12);
  EXPECT_NEAR(chi_square_quantile(0.99, 1), 6.634896601021214, 1e-12);
  EXPECT_NEAR(chi_square_quantile(0.99, 2), 9.210340371976182, 1e-12);
}

TEST(ChiSquareQuantile, RefusesProbabilitiesOutsideTheOpenInterval) {
  for (const double p : {0.0, 1.0, -0.5, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(chi_square_quantile(p, 2), InvalidInput);
  EXPECT_THROW(chi_square_quantile(0.9, 3), InvalidInput);
}

TEST(Gating, DistanceAndDensityAreTheDirectFormulas) {
  const Estimate track{{6.0, 4.0}, Eigen::Matrix2d{{0.8, 0.3}, {0.3, 0.5}}};
  const Pose pose{1.0, 2.0, 0.4};
  const SensorNoise noise{{0.01, 0.02}, {0.001, 0.003}};
  const auto m = predict_measurement(track, SensorKind::range_bearing, pose, noise);
  ASSERT_TRUE(m);

  const Eigen::Vector2d offset = track.mean - Eigen::Vector2d(pose.x, pose.y);
  const double r = offset.norm();
  EXPECT_NEAR(m->value(0), r, 1e-12);
  EXPECT_NEAR(m->value(1), std::atan2(offset.y(), offset.x()) - pose.theta, 1e-12);
  Eigen::Matrix2d H;
  H << offset.x() / r, offset.y() / r, -offset.y() / (r * r), offset.x() / (r * r);
  const double beta = std::abs(m->value(1));
  const Eigen::Matrix2d R = Eigen::Vector2d(0.01 + 0.02 * r, 0.001 + 0.003 * r + 0.0 * beta).asDiagonal();
  const Eigen::Matrix2d S = H * track.covariance * H.transpose() + R;
  EXPECT_TRUE(m->S.isApprox(S, 1e-12));

  Measurement z(2);
  z << r + 0.3, m->value(1) - 0.05;
  const Measurement nu = m->innovation(z);
  const double d2 = nu.dot(S.inverse() * nu);
  EXPECT_NEAR(m->squared_distance(nu), d2, 1e-10);
  const double density = std::exp(-0.5 * d2) / std::sqrt((2 * std::numbers::pi * S).determinant());
  EXPECT_NEAR(m->log_density(nu), std::log(density), 1e-10);

  const double p_d = 0.8, kappa = 0.02;
  EXPECT_NEAR(log_likelihood_ratio(p_d, m->log_density(nu), kappa),
              std::log(p_d * density / ((kappa + 1e-12) * (1 - p_d + 1e-12))), 1e-10);
  EXPECT_EQ(log_likelihood_ratio(0.0, m->log_density(nu), kappa), -std::numeric_limits<double>::infinity());
}

TEST(Gating, WrapsTheBearingInnovation) {
  // A target straight behind the robot: predicted bearing π, a detection at −π + 0.01.
  const Estimate track{{-5.0, 0.0}, Eigen::Matrix2d::Identity()};
  const auto m = predict_measurement(track, SensorKind::bearing, Pose{}, SensorNoise{});
  ASSERT_TRUE(m);
  Measurement z(1);
  z << -std::numbers::pi + 0.01;
  EXPECT_NEAR(m->innovation(z)(0), 0.01, 1e-12);
}

TEST(Gating, AZeroRangeMeasurementIsNotPredicted) {
  const Estimate track{{1.0, 2.0}, Eigen::Matrix2d::Identity()};
  EXPECT_FALSE(predict_measurement(track, SensorKind::range, Pose{1.0, 2.0, 0.0}, SensorNoise{}));
}

}  // namespace
}  // namespace mrtt
