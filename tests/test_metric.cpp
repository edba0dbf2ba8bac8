#include "mrtt/estimation/metric.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace mrtt {
namespace {

TEST(Metric, ClosedFormsMatchEigenDecomposition) {
  std::mt19937_64 rng(19);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int k = 0; k < 500; ++k) {
    Eigen::Matrix2d A;
    A << u(rng), u(rng), u(rng), u(rng);
    const Eigen::Matrix2d P = A * A.transpose() + 1e-3 * Eigen::Matrix2d::Identity();
    const Eigen::Vector2d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues();
    EXPECT_NEAR(metric_value(Metric::trace, P), eig.sum(), 1e-12);
    EXPECT_NEAR(metric_value(Metric::logdet, P), std::log(eig(0)) + std::log(eig(1)), 1e-9);
    EXPECT_NEAR(metric_value(Metric::max_eigenvalue, P), eig.maxCoeff(), 1e-12);
  }
}

TEST(Metric, QualityIsPriorMinusPosterior) {
  const Eigen::Matrix2d prior = Eigen::Vector2d(2.0, 3.0).asDiagonal();
  const Eigen::Matrix2d posterior = Eigen::Vector2d(0.5, 1.0).asDiagonal();
  EXPECT_DOUBLE_EQ(quality(Metric::trace, prior, posterior), 3.5);
  EXPECT_NEAR(quality(Metric::logdet, prior, posterior), std::log(6.0 / 0.5), 1e-12);
  EXPECT_DOUBLE_EQ(quality(Metric::max_eigenvalue, prior, posterior), 2.0);
}

TEST(Metric, NamesRoundTrip) {
  for (Metric m : {Metric::trace, Metric::logdet, Metric::max_eigenvalue}) EXPECT_EQ(parse_metric(to_string(m)), m);
  EXPECT_FALSE(parse_metric("determinant"));
}

}  // namespace
}  // namespace mrtt
