// One robot's tracker of the decentralized closed loop: what it relays within the hop limit, and
// that robots holding the same measurements fuse them to the same estimates, those of one
// central bank, whatever the order they arrived in.

#include "mrtt/tracking/robot_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace mrtt {
namespace {

const SensorNoise noise{{0.01, 0.05}, {0.001, 0.01}};

TargetBank bank_of_two() {
  const Estimate a{{4.0, 2.0}, Eigen::Matrix2d::Identity()}, b{{-1.0, 3.0}, 2.0 * Eigen::Matrix2d::Identity()};
  return TargetBank({{RandomWalk{}, 0.1 * Eigen::Matrix2d::Identity()}, {RandomWalk{}, 0.1 * Eigen::Matrix2d::Identity()}},
                    {a, b}, noise, 0.5, 0.0);
}

TargetObservation range_of(int robot, int target, double range) {
  TargetObservation o{.stamp = 0.5, .target = target, .robot = robot, .observation = {SensorKind::range, {robot * 1.0, 0.0, 0.0}, {}}};
  o.observation.value.resize(1);
  o.observation.value << range;
  return o;
}

/// Rounds over `graph` until no tracker has news.
void exchange(std::vector<RobotTracker>& trackers, const std::vector<std::vector<int>>& graph) {
  for (bool news = true; news;) {
    news = false;
    std::vector<std::vector<SharedObservation>> sent;
    for (RobotTracker& tracker : trackers) sent.push_back(tracker.outbox()), news = news || !sent.back().empty();
    for (std::size_t receiver = 0; receiver < trackers.size(); ++receiver)
      for (const int sender : graph[receiver]) trackers[receiver].receive(sent[static_cast<std::size_t>(sender)]);
  }
}

TEST(RobotTracker, RelaysOnlyWithinTheHopLimit) {
  // A line 0 - 1 - 2 - 3; robot 0 measured target 0.
  const std::vector<std::vector<int>> line{{1}, {0, 2}, {1, 3}, {2}};
  const std::vector<TargetObservation> taken{range_of(0, 0, 4.0)};
  for (const int hops : {1, 2, 3}) {
    std::vector<RobotTracker> trackers;
    for (int i = 0; i < 4; ++i) trackers.emplace_back(i, bank_of_two(), hops);
    for (RobotTracker& tracker : trackers) tracker.begin_exchange(taken);
    exchange(trackers, line);
    for (int i = 0; i < 4; ++i) {
      const auto held = trackers[static_cast<std::size_t>(i)].held();
      ASSERT_EQ(held.size(), i <= hops ? 1u : 0u) << "robot " << i << ", hops " << hops;
      if (!held.empty()) {
        EXPECT_EQ(held[0].hops, i) << "one delivery per link on the line";
      }
    }
  }
}

TEST(RobotTracker, FusesLikeOneCentralBankWhateverTheArrivalOrder) {
  // A star around robot 1 (0, 2 and 3 hear only it), unlimited hops: everyone ends with all
  // four measurements, each robot with its own first, and every bank equals the central one bit
  // for bit.
  const std::vector<std::vector<int>> star{{1}, {0, 2, 3}, {1}, {1}};
  const std::vector<TargetObservation> taken{range_of(0, 0, 4.0), range_of(1, 0, 3.5), range_of(2, 1, 2.0),
                                             range_of(3, 0, 5.0)};
  std::vector<RobotTracker> trackers;
  for (int i = 0; i < 4; ++i) trackers.emplace_back(i, bank_of_two());
  for (RobotTracker& tracker : trackers) tracker.begin_exchange(taken);
  for (const RobotTracker& tracker : trackers) EXPECT_EQ(tracker.held().size(), 1u) << "each starts with its own only";
  exchange(trackers, star);
  TargetBank central = bank_of_two();
  central.fuse(taken);
  for (RobotTracker& tracker : trackers) {
    ASSERT_EQ(tracker.held().size(), 4u);
    EXPECT_EQ(tracker.held()[0].observation.robot, tracker.robot()) << "its own arrives first";
    for (const FuseResult result : tracker.fuse()) EXPECT_EQ(result, FuseResult::fused);
    for (int j = 0; j < 2; ++j) {
      EXPECT_EQ(tracker.bank().estimate(j).mean, central.estimate(j).mean) << "robot " << tracker.robot();
      EXPECT_EQ(tracker.bank().estimate(j).covariance, central.estimate(j).covariance);
    }
  }
}

TEST(RobotTracker, TakesALateOwnMeasurementOnceAndNoOneElses) {
  RobotTracker tracker(2, bank_of_two());
  tracker.begin_exchange({});
  EXPECT_TRUE(tracker.outbox().empty());
  tracker.measured(range_of(2, 1, 2.0));
  tracker.measured(range_of(2, 1, 2.0));  // the same one again
  tracker.measured(range_of(0, 1, 2.0));  // robot 0's is not this robot's to take
  const std::vector<SharedObservation> out = tracker.outbox();
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].observation.robot, 2);
  EXPECT_EQ(out[0].hops, 0);
  EXPECT_TRUE(tracker.outbox().empty()) << "sent once";
  tracker.begin_exchange({});
  EXPECT_TRUE(tracker.held().empty()) << "a new exchange forgets the last";
}

}  // namespace
}  // namespace mrtt
