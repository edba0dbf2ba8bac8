// The planner's and the world's bookkeeping, without ROS.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/scenario.hpp"
#include "online/planner.hpp"
#include "online/world.hpp"

namespace mrtt::online {
namespace {

Scenario paper_limited() { return parse_scenario(*builtin_scenario("paper-limited"), "paper-limited"); }

TargetMeasurement range_of(const World& world, int robot, int target, double stamp) {
  const Pose pose = world.robots()[static_cast<std::size_t>(robot)];
  return {.stamp = stamp, .robot = robot, .target = target, .kind = SensorKind::range,
          .range = (world.targets()[static_cast<std::size_t>(target)] - Eigen::Vector2d(pose.x, pose.y)).norm(),
          .range_variance = 0.01, .sensor_pose = pose};
}

TEST(RobotRoster, RobotsAreUpWhileTheirPosesAreFresh) {
  RobotRoster roster(3, 1.0);
  EXPECT_TRUE(roster.up_robots(0.0).empty());
  EXPECT_TRUE(roster.report(0, {1, 2, 0}, 10.0));
  EXPECT_TRUE(roster.report(2, {3, 4, 0}, 10.5));
  EXPECT_EQ(roster.up_robots(11.0), (std::vector<int>{0, 2}));
  EXPECT_EQ(roster.up_robots(11.2), (std::vector<int>{2}));
  EXPECT_TRUE(roster.report(0, {1, 2, 0}, 11.3));  // rejoins
  EXPECT_EQ(roster.up_robots(11.4), (std::vector<int>{0, 2}));
  EXPECT_FALSE(roster.report(0, {std::nan(""), 0, 0}, 12.0));
  EXPECT_FALSE(roster.report(3, {0, 0, 0}, 12.0));
  EXPECT_DOUBLE_EQ(roster.pose(0)->x, 1.0);
}

TEST(TargetBank, DropsMalformedAndOutOfOrderMeasurements) {
  const Scenario scenario = paper_limited();
  Planner planner(scenario, 1.0);
  const World world(scenario);
  EXPECT_EQ(planner.fuse(range_of(world, 0, 0, 0.0)), FuseResult::out_of_order);  // clock not started
  planner.plan(0.0);
  EXPECT_EQ(planner.fuse(range_of(world, 0, 0, 1.0)), FuseResult::fused);
  EXPECT_EQ(planner.fuse(range_of(world, 1, 0, 1.0)), FuseResult::fused);  // same stamp is fine
  EXPECT_EQ(planner.fuse(range_of(world, 0, 0, 0.5)), FuseResult::out_of_order);
  EXPECT_EQ(planner.fuse(range_of(world, 0, 1, 0.5)), FuseResult::fused);  // other targets keep their own time

  TargetMeasurement bad = range_of(world, 0, 2, 2.0);
  bad.range_variance = 0.0;
  EXPECT_EQ(planner.fuse(bad), FuseResult::malformed);
  bad = range_of(world, 0, 2, 2.0);
  bad.range = std::numeric_limits<double>::infinity();
  EXPECT_EQ(planner.fuse(bad), FuseResult::malformed);
  bad = range_of(world, 0, 3, 2.0);
  EXPECT_EQ(planner.fuse(bad), FuseResult::malformed);
  bad = range_of(world, 0, 2, 2.0);
  bad.kind = SensorKind::bearing;  // no bearing variance
  EXPECT_EQ(planner.fuse(bad), FuseResult::malformed);
}

TEST(Planner, PlansOnlyForRobotsUpAndReassignsTheRest) {
  const Scenario scenario = paper_limited();
  Planner planner(scenario, 1.0);
  const World world(scenario);
  for (int i = 0; i < 6; ++i) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], 0.0);

  const Plan all = planner.plan(0.5);
  EXPECT_EQ(all.assignment.teams.size(), 3U);
  EXPECT_TRUE(all.failed_robots.empty());
  for (const TeamAssignment& team : all.assignment.teams) EXPECT_EQ(team.robots.size(), 2U);

  for (int i = 0; i < 6; ++i)
    if (i != 4) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], 1.0);
  const Plan five = planner.plan(1.5);
  EXPECT_EQ(five.failed_robots, std::vector<int>{4});
  EXPECT_EQ(five.assignment.teams.size(), 2U);
  EXPECT_EQ(five.assignment.uncovered_targets.size(), 1U);
  for (const TeamAssignment& team : five.assignment.teams)
    for (int robot : team.robots) EXPECT_NE(robot, 4);
  EXPECT_EQ(five.commands[4].v, 0.0);
  EXPECT_EQ(five.commands[4].omega, 0.0);
  EXPECT_EQ(five.assignment.idle_robots.size(), 1U);
}

TEST(Planner, NoTeamWhenTooFewRobotsAreUp) {
  Planner planner(paper_limited(), 1.0);
  planner.roster().report(0, {1, 1, 0}, 0.0);
  const Plan plan = planner.plan(0.1);
  EXPECT_TRUE(plan.assignment.teams.empty());
  EXPECT_EQ(plan.assignment.idle_robots, std::vector<int>{0});
  EXPECT_EQ(plan.assignment.uncovered_targets.size(), 3U);
}

// The whole loop without ROS: plan, act, measure, fuse; the estimates converge on the truth.
TEST(PlannerAndWorld, TrackTheTargetsInClosedLoop) {
  const Scenario scenario = paper_limited();
  Planner planner(scenario, 1.0);
  World world(scenario);
  const double initial_trace = planner.targets().estimate(0).covariance.trace();
  for (int k = 0; k < 120; ++k) {
    for (int i = 0; i < 6; ++i) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], world.time());
    const Plan plan = planner.plan(world.time());
    std::vector<int> target_of(6, -1);
    for (const TeamAssignment& team : plan.assignment.teams)
      for (int robot : team.robots) target_of[static_cast<std::size_t>(robot)] = team.target;
    for (const TargetMeasurement& m : world.advance(plan.commands, target_of))
      ASSERT_EQ(planner.fuse(m), FuseResult::fused);
  }
  for (int j = 0; j < 3; ++j) {
    const Estimate& estimate = planner.targets().estimate(j);
    EXPECT_LT(estimate.covariance.trace(), 0.25 * initial_trace) << "target " << j;
    EXPECT_LT((estimate.mean - world.targets()[static_cast<std::size_t>(j)]).norm(), 1.0) << "target " << j;
  }
}

TEST(World, FailedRobotsNeitherMoveNorMeasure) {
  Scenario scenario = paper_limited();
  scenario.failures.push_back({.robot = 1, .step = 1, .recover_step = 3});
  World world(scenario);
  const std::vector<Action> forward(6, Action{1.5, 0.0});
  const std::vector<int> target_of{0, 0, 1, 1, 2, 2};
  const Pose before = world.robots()[1];
  for (int k = 1; k <= 2; ++k) {
    const std::vector<TargetMeasurement> measurements = world.advance(forward, target_of);
    EXPECT_FALSE(world.up(1));
    EXPECT_EQ(measurements.size(), 5U);
    for (const TargetMeasurement& m : measurements) EXPECT_NE(m.robot, 1);
  }
  EXPECT_EQ(world.robots()[1].x, before.x);
  EXPECT_EQ(world.advance(forward, target_of).size(), 6U);  // recovered at step 3
  EXPECT_TRUE(world.up(1));
  EXPECT_NE(world.robots()[1].y, before.y);
  EXPECT_DOUBLE_EQ(world.time(), 1.5);
}

}  // namespace
}  // namespace mrtt::online
