#include "mrtt/estimation/ekf.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <numbers>
#include <random>

namespace mrtt {
namespace {

Eigen::Matrix2d random_spd(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix2d A;
  A << u(rng), u(rng), u(rng), u(rng);
  return A * A.transpose() + 0.1 * Eigen::Matrix2d::Identity();
}

bool is_spd(const Eigen::Matrix2d& P) {
  return P.isApprox(P.transpose(), 1e-12) && P(0, 0) > 0 && P.determinant() > 0;
}

TEST(Ekf, PredictAppliesMotionAndProcessNoise) {
  const Estimate e{{2, 1}, Eigen::Vector2d(1.0, 0.5).asDiagonal()};
  const Eigen::Matrix2d Q = 0.01 * Eigen::Matrix2d::Identity();
  const CircularMotion motion{{0, 0}, 0.4};
  const Estimate p = predict(e, motion, 0.5, Q);
  const Eigen::Matrix2d G = motion_jacobian(motion, 0.5);
  EXPECT_TRUE(p.mean.isApprox(propagate(motion, e.mean, 0.5)));
  EXPECT_TRUE(p.covariance.isApprox(G * e.covariance * G.transpose() + Q));
}

TEST(Ekf, PlanningUpdateEqualsCovarianceFormUpdate) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> coord(-5, 5);
  const SensorNoise noise{{0.002, 0.05}, {0.001, 0.03}};
  const SensorKind kinds[] = {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing};
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Matrix2d P = random_spd(rng);
    const Eigen::Vector2d y(coord(rng), coord(rng));
    const int robots = 1 + trial % 3;
    Eigen::MatrixXd H(0, 2);
    Eigen::VectorXd variances(0);
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
    for (int r = 0; r < robots; ++r) {
      const SensorKind kind = kinds[(trial + r) % 3];
      const Pose pose{coord(rng), coord(rng), coord(rng)};
      const MeasurementJacobian Hi = measurement_jacobian(kind, pose, y);
      const Measurement vi = noise_variances(kind, noise, (y - Eigen::Vector2d(pose.x, pose.y)).norm());
      H.conservativeResize(H.rows() + Hi.rows(), 2);
      H.bottomRows(Hi.rows()) = Hi;
      variances.conservativeResize(variances.size() + vi.size());
      variances.tail(vi.size()) = vi;
      information += measurement_information(kind, noise, pose, y);
    }
    const Eigen::MatrixXd R = variances.asDiagonal();
    const Eigen::MatrixXd S = H * P * H.transpose() + R;
    const Eigen::Matrix2d expected = P - P * H.transpose() * S.inverse() * H * P;
    EXPECT_TRUE(planning_update(P, information).isApprox(expected, 1e-9)) << "trial " << trial;
  }
}

TEST(Ekf, UpdateCovarianceMatchesPlanningUpdateAndStaysSpd) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coord(-5, 5);
  const SensorNoise noise{{0.002, 0.05}, {0.001, 0.03}};
  Estimate estimate{{1, 2}, 2.1 * Eigen::Matrix2d::Identity()};
  for (int step = 0; step < 300; ++step) {
    std::vector<Observation> observations;
    Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
    for (SensorKind kind : {SensorKind::range, SensorKind::bearing}) {
      const Pose pose{coord(rng), coord(rng), coord(rng)};
      const Eigen::Vector2d truth = estimate.mean + Eigen::Vector2d(0.1, -0.05);
      observations.push_back({kind, pose, measure(kind, pose, truth)});
      information += measurement_information(kind, noise, pose, estimate.mean);
    }
    const Estimate posterior = update(estimate, observations, noise);
    ASSERT_TRUE(posterior.covariance.isApprox(planning_update(estimate.covariance, information), 1e-8));
    ASSERT_TRUE(is_spd(posterior.covariance)) << "step " << step;
    estimate = predict(posterior, RandomWalk{}, 0.5, 1e-3 * Eigen::Matrix2d::Identity());
  }
}

TEST(Ekf, UpdateMeanMatchesKalmanGain) {
  // One range-and-bearing measurement: mean + P Hᵀ S⁻¹ ν, with the bearing innovation wrapped.
  const Estimate prior{{-3, 0.01}, Eigen::Vector2d(0.5, 0.3).asDiagonal()};
  const Pose pose{0, 0, 0};
  const SensorNoise noise{{0.01, 0.0}, {0.001, 0.0}};
  Measurement z(2);
  z << 3.2, -std::numbers::pi + 0.02;  // just across the ±pi cut from the predicted bearing
  const Estimate posterior = update(prior, std::vector{Observation{SensorKind::range_bearing, pose, z}}, noise);
  const MeasurementJacobian H = measurement_jacobian(SensorKind::range_bearing, pose, prior.mean);
  Eigen::Vector2d nu = z - measure(SensorKind::range_bearing, pose, prior.mean);
  nu(1) = wrap_angle(nu(1));
  EXPECT_LT(std::abs(nu(1)), 0.1);
  const Eigen::Matrix2d S = H * prior.covariance * H.transpose() + Eigen::Vector2d(0.01, 0.001).asDiagonal().toDenseMatrix();
  const Eigen::Vector2d expected = prior.mean + prior.covariance * H.transpose() * S.inverse() * nu;
  EXPECT_TRUE(posterior.mean.isApprox(expected, 1e-12));
}

TEST(Ekf, ObservationAtZeroRangeChangesNothing) {
  const Estimate prior{{1, 1}, Eigen::Matrix2d::Identity()};
  Measurement z(1);
  z << 0.5;
  const Estimate posterior = update(prior, std::vector{Observation{SensorKind::range, {1, 1, 0}, z}}, SensorNoise{{0, 0.1}, {0, 0.1}});
  EXPECT_EQ(posterior.mean, prior.mean);
  EXPECT_EQ(posterior.covariance, prior.covariance);
}

}  // namespace
}  // namespace mrtt
