// The simulated world: failures, motion, measurement noise, and one seeded stream.

#include "mrtt/sim/world.hpp"

#include <gtest/gtest.h>

#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"

namespace mrtt {
namespace {

Scenario paper_limited() { return parse_scenario(*builtin_scenario("paper-limited"), "paper-limited"); }

const std::vector<TeamAssignment> pairs{{.target = 0, .robots = {0, 1}}, {.target = 1, .robots = {2, 3}},
                                        {.target = 2, .robots = {4, 5}}};

TEST(World, FailedRobotsNeitherMoveNorMeasure) {
  Scenario scenario = paper_limited();
  scenario.world.failures.push_back({.robot = 1, .step = 1, .recover_step = 3});
  World world(scenario);
  const std::vector<Action> forward(6, Action{1.5, 0.0});
  const Pose before = world.robots()[1];
  for (int k = 1; k <= 2; ++k) {
    world.advance(forward);
    const std::vector<TargetObservation> measurements = world.observe(pairs);
    EXPECT_FALSE(world.up(1));
    EXPECT_EQ(measurements.size(), 5U);
    for (const TargetObservation& m : measurements) EXPECT_NE(m.robot, 1);
  }
  EXPECT_EQ(world.robots()[1].x, before.x);
  world.advance(forward);
  EXPECT_EQ(world.observe(pairs).size(), 6U);  // recovered at step 3
  EXPECT_TRUE(world.up(1));
  EXPECT_NE(world.robots()[1].y, before.y);
  EXPECT_DOUBLE_EQ(world.time(), 1.5);
}

TEST(World, RobotsMoveAsTheUnicycleAndMeasureFromWhereTheyAre) {
  const Scenario scenario = paper_limited();
  World world(scenario);
  const Pose start = world.robots()[0];
  world.advance(std::vector<Action>(6, Action{1.5, 0.7}));
  const Pose moved = world.robots()[0];
  const Pose expected = step_unicycle(start, {1.5, 0.7}, scenario.dt);
  EXPECT_EQ(moved.x, expected.x);
  EXPECT_EQ(moved.theta, expected.theta);

  // Over many draws the range error has the sensor's variance at the true distance, and mean 0.
  const TeamAssignment team{.target = 0, .robots = {0}};
  const double distance = (world.targets()[0] - Eigen::Vector2d(moved.x, moved.y)).norm();
  const double variance = noise_variances(SensorKind::range, scenario.fleet.sensor_noise, distance)(0);
  double sum = 0.0, squares = 0.0;
  const int draws = 20000;
  for (int k = 0; k < draws; ++k) {
    const TargetObservation m = world.observe(std::span(&team, 1))[0];
    EXPECT_EQ(m.stamp, world.time());
    const double error = m.observation.value(0) - distance;
    sum += error, squares += error * error;
  }
  EXPECT_NEAR(sum / draws, 0.0, 4.0 * std::sqrt(variance / draws));
  EXPECT_NEAR(squares / draws / variance, 1.0, 0.05);
}

TEST(World, OneSeedOneWorldAndTheInitialEstimatesComeFirst) {
  const Scenario scenario = paper_limited();
  World a(scenario), b(scenario);
  EXPECT_EQ(initial_estimates(scenario)[1].mean, a.initial_estimates()[1].mean);
  for (int k = 0; k < 5; ++k) {
    a.advance({}), b.advance({});
    EXPECT_EQ(a.observe(pairs)[3].observation.value, b.observe(pairs)[3].observation.value);
  }
  EXPECT_EQ(a.targets()[2], b.targets()[2]);

  // Giving one target its initial error leaves the other targets' draws as they were.
  Scenario given = scenario;
  given.tracker.priors[0].error = Eigen::Vector2d(0.5, -0.5);
  const std::vector<Estimate> with = initial_estimates(given), without = initial_estimates(scenario);
  EXPECT_EQ(with[0].mean, scenario.world.targets[0].position + Eigen::Vector2d(0.5, -0.5));
  EXPECT_EQ(with[1].mean, without[1].mean);
  EXPECT_EQ(with[2].mean, without[2].mean);

  Scenario other = scenario;
  other.seed = 2;
  EXPECT_NE(initial_estimates(other)[0].mean, without[0].mean);
}

TEST(World, RefusesAnInvalidScenario) {
  Scenario scenario = paper_limited();
  scenario.dt = -1.0;
  EXPECT_THROW(World{scenario}, InvalidInput);
  EXPECT_THROW(initial_estimates(scenario), InvalidInput);
}

TEST(ClaimingTeams, FormedTargetsFirstThenTheOtherClaimsIncreasing) {
  // Robots 0 and 3 formed a team on target 4; robot 1 claims target 1 alone (its partner did not
  // commit), robot 2 claims target 4 too (a duplicate claim), robot 4 is idle, robot 5 down.
  const RobotCommand idle{RobotStatus::idle, 2, -1}, down{};
  const std::vector<RobotCommand> commands{{RobotStatus::assigned, 5, 4}, {RobotStatus::assigned, 1, 1},
                                           {RobotStatus::assigned, 0, 4}, {RobotStatus::assigned, 3, 4}, idle, down};
  const std::vector<int> formed{4};
  const std::vector<TeamAssignment> teams = claiming_teams(commands, formed);
  ASSERT_EQ(teams.size(), 2u);
  EXPECT_EQ(teams[0].target, 4) << "the formed team's target first, though 1 < 4";
  EXPECT_EQ(teams[0].robots, (std::vector<int>{0, 2, 3})) << "every robot claiming it, increasing";
  EXPECT_EQ(teams[0].actions, (std::vector<int>{5, 0, 3}));
  EXPECT_EQ(teams[1].target, 1);
  EXPECT_EQ(teams[1].robots, (std::vector<int>{1}));
  EXPECT_EQ(claiming_teams(commands, {}).front().target, 1) << "with nothing formed: targets increasing";
}

}  // namespace
}  // namespace mrtt
