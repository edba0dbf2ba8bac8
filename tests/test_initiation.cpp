// Track initiation against the geometry: points measured without noise, and covariances
// against numerical derivatives of the measurement-to-point map.

#include "mrtt/tracking/initiation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mrtt {
namespace {

const SensorNoise noise{{0.01, 0.02}, {0.001, 0.002}};
const Eigen::Matrix2d birth = 0.5 * Eigen::Matrix2d::Identity();
constexpr double ten_degrees = 10.0 * std::numbers::pi / 180.0;

Measurement measured(SensorKind kind, const Pose& pose, const Eigen::Vector2d& point) { return measure(kind, pose, point); }

/// Central differences of `point_of` (measurement pair → point) at (a, b), times the variances.
template <class PointOf>
Eigen::Matrix2d numerical_covariance(const PointOf& point_of, double a, double b, double va, double vb) {
  const double h = 1e-6;
  Eigen::Matrix2d J;
  J.col(0) = (point_of(a + h, b) - point_of(a - h, b)) / (2 * h);
  J.col(1) = (point_of(a, b + h) - point_of(a, b - h)) / (2 * h);
  return J * Eigen::Vector2d(va, vb).asDiagonal() * J.transpose();
}

TEST(Initiation, RangeAndBearingStartsAtTheMeasuredPoint) {
  const Pose pose{1.0, -2.0, 0.7};
  const Eigen::Vector2d target(5.0, 3.0);
  const Measurement z = measured(SensorKind::range_bearing, pose, target);
  const Estimate start = initiate_range_bearing(pose, z, noise, birth);
  EXPECT_TRUE(start.mean.isApprox(target, 1e-12));
  const Measurement v = noise_variances(SensorKind::range_bearing, noise, pose, target);
  const auto point_of = [&](double r, double b) {
    return Eigen::Vector2d(pose.x + r * std::cos(pose.theta + b), pose.y + r * std::sin(pose.theta + b));
  };
  EXPECT_TRUE(start.covariance.isApprox(numerical_covariance(point_of, z(0), z(1), v(0), v(1)) + birth, 1e-6));
}

TEST(Initiation, TwoBearingsStartWhereTheRaysCross) {
  const Pose a{0.0, 0.0, 0.2}, b{10.0, 0.0, 2.0};
  const Eigen::Vector2d target(4.0, 6.0);
  const Measurement za = measured(SensorKind::bearing, a, target), zb = measured(SensorKind::bearing, b, target);
  const auto start = initiate_bearing_pair(a, za, b, zb, noise, birth, ten_degrees);
  ASSERT_TRUE(start);
  EXPECT_TRUE(start->mean.isApprox(target, 1e-12));
  const auto point_of = [&](double ba, double bb) {
    Measurement x(1), y(1);
    x << ba;
    y << bb;
    return initiate_bearing_pair(a, x, b, y, noise, birth, ten_degrees)->mean;
  };
  const double va = noise_variances(SensorKind::bearing, noise, a, target)(0);
  const double vb = noise_variances(SensorKind::bearing, noise, b, target)(0);
  EXPECT_TRUE(start->covariance.isApprox(numerical_covariance(point_of, za(0), zb(0), va, vb) + birth, 1e-6));
}

TEST(Initiation, TwoBearingsStartNothingAtAShallowAngleOrBehindARobot) {
  const Pose a{0.0, 0.0, 0.0}, b{0.0, 1.0, 0.0};
  const Eigen::Vector2d far(20.0, 0.5);  // the rays cross at about 5.7°
  EXPECT_FALSE(initiate_bearing_pair(a, measured(SensorKind::bearing, a, far), b, measured(SensorKind::bearing, b, far),
                                     noise, birth, ten_degrees));
  const Eigen::Vector2d near(3.0, 0.5);  // about 18.9°: starts
  EXPECT_TRUE(initiate_bearing_pair(a, measured(SensorKind::bearing, a, near), b, measured(SensorKind::bearing, b, near),
                                    noise, birth, ten_degrees));
  // Rays pointing away from each other's side: their lines cross behind both robots.
  Measurement up(1), down(1);
  up << -std::numbers::pi / 4;
  down << std::numbers::pi / 4;
  EXPECT_FALSE(initiate_bearing_pair(a, up, b, down, noise, birth, ten_degrees));
}

TEST(Initiation, TwoRangesStartAtBothCircleIntersections) {
  const Pose a{0.0, 0.0, 0.0}, b{8.0, 2.0, 1.0};
  const Eigen::Vector2d target(3.0, 5.0);
  const Measurement za = measured(SensorKind::range, a, target), zb = measured(SensorKind::range, b, target);
  const std::vector<Estimate> starts = initiate_range_pair(a, za, b, zb, noise, birth, ten_degrees);
  ASSERT_EQ(starts.size(), 2u);
  // The other intersection: the target mirrored in the line through the robots.
  const Eigen::Vector2d pa(a.x, a.y), axis = (Eigen::Vector2d(b.x, b.y) - pa).normalized();
  const Eigen::Vector2d foot = pa + axis * axis.dot(target - pa), mirror = 2 * foot - target;
  const bool first = starts[0].mean.isApprox(target, 1e-10);
  EXPECT_TRUE(starts[first ? 0 : 1].mean.isApprox(target, 1e-10));
  EXPECT_TRUE(starts[first ? 1 : 0].mean.isApprox(mirror, 1e-10));
  const Estimate& at_target = starts[first ? 0 : 1];
  const bool side = first;  // which intersection the numeric derivative follows
  const auto point_of = [&](double ra, double rb) {
    Measurement x(1), y(1);
    x << ra;
    y << rb;
    const std::vector<Estimate> s = initiate_range_pair(a, x, b, y, noise, birth, ten_degrees);
    return s[side ? 0 : 1].mean;
  };
  const double va = noise_variances(SensorKind::range, noise, a, target)(0);
  const double vb = noise_variances(SensorKind::range, noise, b, target)(0);
  EXPECT_TRUE(at_target.covariance.isApprox(numerical_covariance(point_of, za(0), zb(0), va, vb) + birth, 1e-6));

  Measurement short_range(1);
  short_range << 1.0;  // the circles do not meet
  EXPECT_TRUE(initiate_range_pair(a, short_range, b, zb, noise, birth, ten_degrees).empty());
}

Scan scan_of(int robot, SensorKind kind, const Pose& pose, const std::vector<Eigen::Vector2d>& targets) {
  Scan s{robot, pose, kind, {}, {}};
  for (const Eigen::Vector2d& t : targets) s.detections.push_back(measure(kind, pose, t));
  return s;
}

TEST(Initiation, LeftoverDetectionsStartTracksByTheirSensors) {
  const Eigen::Vector2d target(4.0, 6.0);
  const Scan bearing_a = scan_of(0, SensorKind::bearing, {0.0, 0.0, 0.0}, {target});
  const Scan bearing_b = scan_of(1, SensorKind::bearing, {10.0, 0.0, 0.0}, {target});
  const Scan bearing_a_again = scan_of(0, SensorKind::bearing, {0.0, 1.0, 0.0}, {target});
  const Scan range_bearing = scan_of(2, SensorKind::range_bearing, {0.0, 0.0, 0.0}, {target, {1.0, 1.0}});

  // A lone bearing starts nothing, nor do two bearings of one robot.
  EXPECT_TRUE(initiate_tracks({bearing_a}, {{0}}, noise, birth, ten_degrees).empty());
  EXPECT_TRUE(initiate_tracks({bearing_a, bearing_a_again}, {{0}, {0}}, noise, birth, ten_degrees).empty());
  // Two robots' bearings start one track; only the leftover detections count.
  const std::vector<Estimate> pair = initiate_tracks({bearing_a, bearing_b}, {{0}, {0}}, noise, birth, ten_degrees);
  ASSERT_EQ(pair.size(), 1u);
  EXPECT_TRUE(pair[0].mean.isApprox(target, 1e-12));
  EXPECT_TRUE(initiate_tracks({bearing_a, bearing_b}, {{0}, {}}, noise, birth, ten_degrees).empty());
  // Each leftover range-and-bearing detection starts one.
  EXPECT_EQ(initiate_tracks({range_bearing}, {{1}}, noise, birth, ten_degrees).size(), 1u);
  EXPECT_EQ(initiate_tracks({range_bearing}, {{0, 1}}, noise, birth, ten_degrees).size(), 2u);
  // A crossing outside a robot's region starts nothing.
  Scan limited = bearing_b;
  limited.region.max_range = 5.0;
  EXPECT_TRUE(initiate_tracks({bearing_a, limited}, {{0}, {0}}, noise, birth, ten_degrees).empty());
}

}  // namespace
}  // namespace mrtt
