#include "mrtt/model/sensor.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <fstream>
#include <nlohmann/json.hpp>
#include <limits>
#include <numbers>
#include <random>

namespace mrtt {
namespace {

constexpr double pi = std::numbers::pi;

TEST(Sensor, WrapAngleIsInHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(3 * pi), pi);
  EXPECT_NEAR(wrap_angle(2 * pi + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * pi - 0.1), -0.1, 1e-12);
  std::mt19937_64 rng(3);
  for (int k = 0; k < 1000; ++k) {
    const double a = std::uniform_real_distribution<double>(-50, 50)(rng);
    const double w = wrap_angle(a);
    EXPECT_GT(w, -pi);
    EXPECT_LE(w, pi);
    EXPECT_NEAR(std::remainder(a - w, 2 * pi), 0.0, 1e-9);
  }
}

TEST(Sensor, MeasurementAndJacobianMatchReference) {
  std::ifstream file(MRTT_REFERENCE_DIR "/models.json");
  if (!file) GTEST_SKIP() << "no reference models.json";
  const auto models = nlohmann::json::parse(file);
  ASSERT_FALSE(models["jacobians"].empty());
  for (const auto& c : models["jacobians"]) {
    const Pose pose{c["robot_pose"][0], c["robot_pose"][1], c["robot_pose"][2]};
    const Eigen::Vector2d target(c["target"][0], c["target"][1]);
    const Measurement z = measure(SensorKind::range_bearing, pose, target);
    EXPECT_NEAR(z(0), c["range"].get<double>(), 1e-12);
    EXPECT_NEAR(z(1), c["bearing"].get<double>(), 1e-12);
    const MeasurementJacobian H = measurement_jacobian(SensorKind::range_bearing, pose, target);
    for (int col = 0; col < 2; ++col) {
      EXPECT_NEAR(H(0, col), c["H_range"][col].get<double>(), 1e-12);
      EXPECT_NEAR(H(1, col), c["H_bearing"][col].get<double>(), 1e-12);
    }
  }
}

TEST(Sensor, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-5, 5), angle(-pi, pi);
  for (SensorKind kind : {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}) {
    for (int k = 0; k < 200; ++k) {
      const Pose pose{coord(rng), coord(rng), angle(rng)};
      const Eigen::Vector2d y(coord(rng), coord(rng));
      if ((y - Eigen::Vector2d(pose.x, pose.y)).norm() < 0.5) continue;
      const MeasurementJacobian H = measurement_jacobian(kind, pose, y);
      ASSERT_EQ(H.rows(), measurement_size(kind));
      const double h = 1e-6;
      for (int col = 0; col < 2; ++col) {
        const Eigen::Vector2d e = h * Eigen::Vector2d::Unit(col);
        Measurement diff = measure(kind, pose, y + e) - measure(kind, pose, y - e);
        if (kind != SensorKind::range) diff(diff.size() - 1) = wrap_angle(diff(diff.size() - 1));
        for (int row = 0; row < H.rows(); ++row) EXPECT_NEAR(H(row, col), diff(row) / (2 * h), 1e-6);
      }
    }
  }
}

TEST(Sensor, BearingIsRelativeToHeadingAndWrapped) {
  // Target straight behind a robot heading along +x, approached from both sides of ±pi.
  const Pose pose{0, 0, 0};
  EXPECT_NEAR(measure(SensorKind::bearing, pose, {-1, 1e-9})(0), pi, 1e-8);
  EXPECT_NEAR(measure(SensorKind::bearing, pose, {-1, -1e-9})(0), -pi, 1e-8);
  EXPECT_NEAR(measure(SensorKind::bearing, {0, 0, pi / 2}, {1, 0})(0), -pi / 2, 1e-12);
  EXPECT_NEAR(measure(SensorKind::bearing, {0, 0, 3 * pi}, {1, 0})(0), pi, 1e-12);
}

TEST(Sensor, NoiseGrowsLinearlyWithDistance) {
  const SensorNoise noise{{0.01, 0.1}, {0.002, 0.05}};
  const Measurement v = noise_variances(SensorKind::range_bearing, noise, 4.0);
  EXPECT_DOUBLE_EQ(v(0), 0.01 + 0.4);
  EXPECT_DOUBLE_EQ(v(1), 0.002 + 0.2);
  EXPECT_DOUBLE_EQ(noise_variances(SensorKind::bearing, noise, 2.0)(0), 0.002 + 0.1);
}

TEST(Sensor, InformationEqualsHtRinvH) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coord(-5, 5);
  const SensorNoise noise{{0.003, 0.07}, {0.001, 0.02}};
  for (SensorKind kind : {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}) {
    for (int k = 0; k < 100; ++k) {
      const Pose pose{coord(rng), coord(rng), coord(rng)};
      const Eigen::Vector2d y(coord(rng), coord(rng));
      const MeasurementJacobian H = measurement_jacobian(kind, pose, y);
      const Measurement var = noise_variances(kind, noise, (y - Eigen::Vector2d(pose.x, pose.y)).norm());
      const Eigen::Matrix2d expected = H.transpose() * var.cwiseInverse().asDiagonal() * H;
      EXPECT_TRUE(measurement_information(kind, noise, pose, y).isApprox(expected, 1e-12));
    }
  }
}

TEST(Sensor, ZeroRangeCarriesNoInformation) {
  const Pose pose{1, 2, 0.3};
  for (SensorKind kind : {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}) {
    EXPECT_TRUE(measurement_jacobian(kind, pose, {1, 2}).isZero());
    EXPECT_TRUE(measurement_information(kind, SensorNoise{}, pose, {1, 2}).isZero());
  }
}

/// Point at distance r and relative bearing beta from `pose`.
Eigen::Vector2d seen_at(const Pose& pose, double r, double beta) {
  return {pose.x + r * std::cos(pose.theta + beta), pose.y + r * std::sin(pose.theta + beta)};
}

TEST(Sensor, UnlimitedRegionContainsEverything) {
  const SensingRegion region;
  EXPECT_TRUE(region.unlimited());
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> coord(-1e6, 1e6), angle(-10, 10);
  for (int k = 0; k < 1000; ++k)
    EXPECT_TRUE(region.contains({coord(rng), coord(rng), angle(rng)}, {coord(rng), coord(rng)}));
  EXPECT_TRUE(region.contains({1, 2, 0.3}, {1, 2}));
}

TEST(Sensor, RegionEndsAtMaxRangeAndAtTheFieldOfViewEdges) {
  const SensingRegion disc{5.0};
  EXPECT_FALSE(disc.unlimited());
  // Headings around the circle, including ±π and beyond, and fields of view that wrap through ±π.
  for (double heading : {0.3, pi, -pi, pi - 0.2, -pi + 0.2, 3 * pi, -2.5}) {
    const Pose pose{1, -2, heading};
    for (double beta : {0.0, 1.0, -2.0, pi}) {
      EXPECT_TRUE(disc.contains(pose, seen_at(pose, 5.0 * (1 - 1e-9), beta)));
      EXPECT_FALSE(disc.contains(pose, seen_at(pose, 5.0 * (1 + 1e-9), beta)));
    }
    for (double fov : {1.0, 0.01, 2 * pi - 0.1}) {
      const SensingRegion wedge{std::numeric_limits<double>::infinity(), fov};
      for (double side : {1.0, -1.0}) {
        EXPECT_TRUE(wedge.contains(pose, seen_at(pose, 3.0, side * (fov / 2 - 1e-6)))) << heading << " " << fov;
        EXPECT_FALSE(wedge.contains(pose, seen_at(pose, 3.0, side * (fov / 2 + 1e-6)))) << heading << " " << fov;
      }
      EXPECT_TRUE(wedge.contains(pose, seen_at(pose, 1e5, 0.0)));
    }
  }
}

TEST(Sensor, InformationIsZeroJustOutsideTheRegionAndNotJustInside) {
  const SensorNoise noise{{0.003, 0.07}, {0.001, 0.02}};
  const SensingRegion region{4.0, 1.2};
  for (SensorKind kind : {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}) {
    for (double heading : {0.3, pi, -pi + 0.1, 2.9}) {  // the last three wedges wrap through ±π
      const Pose pose{0.5, 1.5, heading};
      const auto information = [&](double r, double beta) {
        return measurement_information(kind, noise, pose, seen_at(pose, r, beta), region);
      };
      const auto unlimited = [&](double r, double beta) {
        return measurement_information(kind, noise, pose, seen_at(pose, r, beta));
      };
      EXPECT_TRUE(information(4.0 * (1 + 1e-9), 0.1).isZero());
      EXPECT_TRUE(information(4.0 * (1 - 1e-9), 0.1).isApprox(unlimited(4.0 * (1 - 1e-9), 0.1), 1e-15));
      for (double side : {1.0, -1.0}) {
        EXPECT_TRUE(information(2.0, side * (0.6 + 1e-7)).isZero());
        const Eigen::Matrix2d inside = information(2.0, side * (0.6 - 1e-7));
        EXPECT_GT(inside.trace(), 0.0);
        EXPECT_TRUE(inside.isApprox(unlimited(2.0, side * (0.6 - 1e-7)), 1e-15));
      }
    }
  }
}

TEST(Sensor, BearingNoiseGrowsWithTheAbsoluteRelativeBearing) {
  const SensorNoise noise{{0.01, 0.1, 0.03}, {0.002, 0.05, 0.2}};
  const Pose pose{1, 1, pi - 0.1};
  for (double beta : {0.0, 0.4, -0.4, 3.0, -3.0}) {
    const Eigen::Vector2d y = seen_at(pose, 4.0, beta);
    const Measurement v = noise_variances(SensorKind::range_bearing, noise, pose, y);
    EXPECT_NEAR(v(0), 0.01 + 0.1 * 4.0 + 0.03 * std::abs(beta), 1e-12);
    EXPECT_NEAR(v(1), 0.002 + 0.05 * 4.0 + 0.2 * std::abs(beta), 1e-12);
    for (SensorKind kind : {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}) {
      const MeasurementJacobian H = measurement_jacobian(kind, pose, y);
      const Eigen::Matrix2d expected =
          H.transpose() * noise_variances(kind, noise, pose, y).cwiseInverse().asDiagonal() * H;
      EXPECT_TRUE(measurement_information(kind, noise, pose, y).isApprox(expected, 1e-12));
    }
  }
  // Without per_radian both overloads are the distance-only model, bit for bit.
  const SensorNoise plain{{0.01, 0.1}, {0.002, 0.05}};
  const Eigen::Vector2d y = seen_at(pose, 4.0, 0.4);
  EXPECT_EQ(noise_variances(SensorKind::range_bearing, plain, pose, y),
            noise_variances(SensorKind::range_bearing, plain, (y - Eigen::Vector2d(pose.x, pose.y)).norm()));
}

}  // namespace
}  // namespace mrtt
