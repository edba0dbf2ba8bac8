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

namespace mrtt {
namespace {

// --- detections (DESIGN.md §9) -------------------------------------------------------------------

/// A world of robots that stay, with `measure: region`, for the detection statistics.
Scenario detection_world(double p_d, double clutter_rate) {
  Scenario s = paper_limited();
  for (RobotSpec& robot : s.fleet.robots) robot.sensor = SensorKind::range_bearing;
  s.fleet.measure = Measure::region;
  s.fleet.sensing.max_range = 8.0;
  s.world.detection.probability = p_d;
  s.world.clutter_rate = clutter_rate;
  s.tracker.association = Association::gnn;
  return s;
}

/// Bounds of 5 standard errors of a mean of `n` draws of variance `variance` around its
/// expectation: a correct world fails one in 1.7 million seeds.
double five_sigma(double variance, double n) { return 5.0 * std::sqrt(variance / n); }

TEST(WorldDetections, DetectedFractionIsPdAndClutterIsPoissonUniformOverTheMeasurementSpace) {
  const double p_d = 0.7, lambda = 3.0;
  World world(detection_world(p_d, lambda));
  const std::vector<Action> stay(6, Action{0.0, 0.0});
  double in_region = 0, detected = 0, scans = 0, clutter = 0, clutter_sq = 0, ranges = 0;
  for (int k = 0; k < 2000; ++k) {
    world.advance(stay);
    const WorldDetections d = world.detect({});
    for (std::size_t i = 0; i < d.scans.size(); ++i) {
      const Scan& scan = d.scans[i];
      for (int j = 0; j < static_cast<int>(world.targets().size()); ++j)
        in_region += scan.region.contains(scan.pose, world.targets()[static_cast<std::size_t>(j)]);
      double false_here = 0;
      for (std::size_t z = 0; z < scan.detections.size(); ++z) {
        if (d.sources[i][z] >= 0) {
          ++detected;
          continue;
        }
        ++false_here;
        ranges += scan.detections[z](0);
        EXPECT_LE(std::abs(scan.detections[z](1)), 0.5 * scan.region.fov);
      }
      ++scans, clutter += false_here, clutter_sq += false_here * false_here;
    }
  }
  ASSERT_GT(in_region, 1000);
  EXPECT_NEAR(detected / in_region, p_d, five_sigma(p_d * (1 - p_d), in_region));
  EXPECT_NEAR(clutter / scans, lambda, five_sigma(lambda, scans));                           // Poisson mean
  EXPECT_NEAR(clutter_sq / scans - std::pow(clutter / scans, 2), lambda, 0.1 * lambda);     // and variance
  EXPECT_NEAR(ranges / clutter, 4.0, five_sigma(64.0 / 12.0, clutter));  // uniform on [0, 8]
}

TEST(WorldDetections, DefaultsDrawNothingMoreThanLabelledMeasurements) {
  Scenario s = paper_limited();
  World labelled(s);
  s.tracker.association = Association::gnn;  // p_D = 1, no clutter: the same stream
  World detecting(s);
  const std::vector<Action> forward(6, Action{1.5, 0.3});
  for (int k = 0; k < 20; ++k) {
    labelled.advance(forward), detecting.advance(forward);
    const std::vector<TargetObservation> a = labelled.observe(pairs);
    const WorldDetections b = detecting.detect(pairs);
    std::size_t n = 0;
    for (const Scan& scan : b.scans) n += scan.detections.size();
    ASSERT_EQ(n, a.size());
    for (const TargetObservation& o : a) {
      const auto scan = std::ranges::find(b.scans, o.robot, &Scan::robot);
      EXPECT_NE(std::ranges::find(scan->detections, o.observation.value), scan->detections.end());
    }
    EXPECT_EQ(labelled.targets(), detecting.targets());
  }
}

TEST(WorldDetections, TargetsExistBetweenTheirBirthAndDeathAndBirthsArePoisson) {
  Scenario s = detection_world(1.0, 0.0);
  s.world.targets[0].birth = 1.0;
  s.world.targets[0].death = 2.0;
  s.world.births = BirthProcess{.rate = 2.0, .low = {1.0, 1.0}, .high = {3.0, 4.0}};
  World world(s);
  const std::vector<Action> stay(6, Action{0.0, 0.0});
  const Eigen::Vector2d start = s.world.targets[0].position;
  for (int k = 1; k <= 400; ++k) {
    world.advance(stay);
    EXPECT_EQ(world.alive(0), world.time() >= 1.0 && world.time() < 2.0) << world.time();
    if (world.time() <= 1.0) {
      EXPECT_EQ(world.targets()[0], start);  // appears where it is described
    }
    for (const TargetObservation& o : world.observe({}))
      EXPECT_TRUE(world.alive(0) || o.target != 0);  // nothing measures a target not there
  }
  const double born = static_cast<double>(world.targets().size() - s.world.targets.size());
  EXPECT_NEAR(born / 200.0, 2.0, five_sigma(2.0, 200.0));  // 200 s at 2 per second
  for (std::size_t j = s.world.targets.size(); j < world.targets().size(); ++j) {
    EXPECT_GT(*world.target(static_cast<int>(j)).birth, 0.0);
    EXPECT_TRUE(world.alive(static_cast<int>(j)));  // no lifetime: to the end
  }
}

}  // namespace
}  // namespace mrtt
