// The tracker's target bank against the EKF functions it is made of.

#include "mrtt/tracking/target_bank.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace mrtt {
namespace {

const SensorNoise noise{{0.01, 0.05}, {0.001, 0.01}};
const TargetModel circling{CircularMotion{{1.0, 2.0}, 0.3}, Eigen::Vector2d(0.02, 0.01).asDiagonal()};

TargetBank bank_of_two() {
  const Estimate a{{4.0, 2.0}, Eigen::Matrix2d::Identity()}, b{{-1.0, 3.0}, 2.0 * Eigen::Matrix2d::Identity()};
  return TargetBank({circling, {RandomWalk{}, 0.1 * Eigen::Matrix2d::Identity()}}, {a, b}, noise, 0.5, 10.0);
}

Observation range_bearing(const Pose& pose, double range, double bearing) {
  Measurement z(2);
  z << range, bearing;
  return {SensorKind::range_bearing, pose, z};
}

TEST(TargetBank, PredictsInWholeStepsOfDt) {
  const TargetBank bank = bank_of_two();
  Estimate chained = bank.estimate(0);
  for (int k = 0; k < 3; ++k) chained = predict(chained, circling.motion, 0.5, circling.process_noise);
  const Estimate predicted = bank.predicted(0, 11.5);
  EXPECT_EQ(predicted.mean, chained.mean);  // bit for bit: the same steps
  EXPECT_EQ(predicted.covariance, chained.covariance);

  // The rest of a step has Q scaled to it.
  const Estimate partial = bank.predicted(0, 11.7);
  const Estimate expected = predict(chained, circling.motion, 0.2, circling.process_noise * (0.2 / 0.5));
  EXPECT_TRUE(partial.mean.isApprox(expected.mean, 1e-12));
  EXPECT_TRUE(partial.covariance.isApprox(expected.covariance, 1e-12));

  EXPECT_EQ(bank.predicted(0, 9.0).mean, bank.estimate(0).mean);  // past: as it is
}

TEST(TargetBank, PredictToGivesTheSameNumbersAsPredicted) {
  TargetBank stepped = bank_of_two();
  for (int k = 1; k <= 7; ++k) stepped.predict_to(10.0 + 0.5 * k);
  const TargetBank once = bank_of_two();
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(stepped.estimate(j).covariance, once.predicted(j, 13.5).covariance);
    EXPECT_EQ(stepped.estimate(j).mean, once.predicted(j, 13.5).mean);
    EXPECT_DOUBLE_EQ(stepped.time(j), 13.5);
  }
}

TEST(TargetBank, FusesOneStackedUpdatePerTargetAndStamp) {
  TargetBank bank = bank_of_two();
  const Pose p{0.0, 0.0, 0.1}, q{5.0, 5.0, -2.0};
  const std::array observations{
      TargetObservation{10.5, 0, 3, range_bearing(q, 3.1, -2.0)},
      TargetObservation{10.5, 1, 0, range_bearing(p, 3.0, 1.8)},
      TargetObservation{10.5, 0, 1, range_bearing(p, 4.4, 0.4)},
  };
  const std::vector<FuseResult> results = bank.fuse(observations);
  EXPECT_EQ(results, std::vector<FuseResult>(3, FuseResult::fused));

  // Target 0: one update with both rows, robot 1's first.
  const TargetBank fresh = bank_of_two();
  const std::array stacked{observations[2].observation, observations[0].observation};
  const Estimate expected = update(fresh.predicted(0, 10.5), stacked, noise);
  EXPECT_EQ(bank.estimate(0).mean, expected.mean);
  EXPECT_EQ(bank.estimate(0).covariance, expected.covariance);
  EXPECT_DOUBLE_EQ(bank.time(0), 10.5);
  const std::array single{observations[1].observation};
  EXPECT_EQ(bank.estimate(1).mean, update(fresh.predicted(1, 10.5), single, noise).mean);
}

TEST(TargetBank, RefusesMalformedAndOutOfOrderMeasurementsAndChangesNothing) {
  TargetBank bank = bank_of_two();
  const Pose p{0.0, 0.0, 0.0};
  Observation short_value = range_bearing(p, 3.0, 0.1);
  short_value.sensor = SensorKind::range;  // two values for one row
  Observation nan_value = range_bearing(p, std::nan(""), 0.1);
  const std::array observations{
      TargetObservation{9.5, 0, 0, range_bearing(p, 4.0, 0.5)},   // before the estimate
      TargetObservation{10.5, 2, 0, range_bearing(p, 4.0, 0.5)},  // no target 2
      TargetObservation{10.5, 0, 0, short_value},
      TargetObservation{10.5, 0, 0, nan_value},
      TargetObservation{INFINITY, 0, 0, range_bearing(p, 4.0, 0.5)},
  };
  const std::vector<FuseResult> results = bank.fuse(observations);
  EXPECT_EQ(results, (std::vector<FuseResult>{FuseResult::out_of_order, FuseResult::malformed, FuseResult::malformed,
                                              FuseResult::malformed, FuseResult::malformed}));
  const TargetBank fresh = bank_of_two();
  EXPECT_EQ(bank.estimate(0).mean, fresh.estimate(0).mean);
  EXPECT_DOUBLE_EQ(bank.time(0), 10.0);
  EXPECT_EQ(bank.admissible(observations[0]), FuseResult::out_of_order);
  EXPECT_EQ(bank.admissible(observations[3]), FuseResult::malformed);
}

TEST(TargetBank, AStampFarAheadIsPredictedWithoutEndlessSteps) {
  const TargetBank bank = bank_of_two();
  const Estimate far = bank.predicted(1, 1e15);  // 2e15 steps: one long step beyond the first million
  EXPECT_TRUE(far.covariance.allFinite());
  EXPECT_GT(far.covariance(0, 0), 1e13);
}

}  // namespace
}  // namespace mrtt
