// Numerical edge cases across the models, the quality table and the closed loop: degenerate
// geometry, angle wrap, extreme coordinates and covariances, long runs. Every number stays
// finite, trace qualities stay in [0, tr(P⁻)], covariances stay symmetric positive definite.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <numbers>
#include <regex>

#include "mrtt/error.hpp"
#include "mrtt/estimation/ekf.hpp"
#include "mrtt/report/simulation_files.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/sim/simulator.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

constexpr double kPi = std::numbers::pi;

Instance two_robot_instance(SensorKind sensor, int team_size) {
  Instance instance;
  instance.team_size = team_size;
  instance.actions = paper_actions();
  instance.robots = {{.pose = {0.0, 0.0, 0.0}, .sensor = sensor}, {.pose = {2.0, 0.0, kPi / 2}, .sensor = sensor}};
  instance.targets = {{.mean = {5.0, 0.0}, .covariance = Eigen::Matrix2d::Identity()},
                      {.mean = {0.0, 4.0}, .covariance = Eigen::Matrix2d::Identity()}};
  return instance;
}

bool positive_definite(const Eigen::Matrix2d& P) {
  return P.allFinite() && P(0, 1) == P(1, 0) && P(0, 0) > 0.0 && P.determinant() > 0.0;
}

/// Every entry finite, and for the trace metric within [0, tr(P⁻)] (no team removes more
/// uncertainty than there is).
void expect_sane_table(const Instance& instance, const QualityTable& table) {
  for (int t = 0; t < table.num_teams(); ++t)
    for (int j = 0; j < table.num_targets; ++j) {
      const double w = table.weight(t, j);
      ASSERT_TRUE(std::isfinite(w)) << "team " << t << " target " << j;
      if (instance.metric == Metric::trace) {
        EXPECT_GE(w, 0.0) << "team " << t << " target " << j;
        EXPECT_LE(w, instance.targets[static_cast<std::size_t>(j)].covariance.trace() * (1 + 1e-12));
      }
    }
}

TEST(EdgeCases, RobotExactlyOnTheEstimateAddsNoInformation) {
  for (const SensorKind sensor : {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}) {
    Instance instance = two_robot_instance(sensor, 1);
    instance.actions = {{0.0, 0.0}};  // it stays on the estimate
    instance.robots[0].pose = {5.0, 0.0, 0.3};
    const QualityTable table = build_quality_table(instance);
    expect_sane_table(instance, table);
    EXPECT_EQ(table.weight(0, 0), 0.0) << to_string(sensor);
    const int robot = 0, action = 0;
    EXPECT_EQ(team_quality(instance, 0, std::span(&robot, 1), std::span(&action, 1)), 0.0);
    const Estimate prior = instance.targets[0];
    const Observation at_zero_range{sensor, instance.robots[0].pose, measure(sensor, instance.robots[0].pose, {5.1, 0.0})};
    const Estimate posterior = update(prior, std::span(&at_zero_range, 1), instance.sensor_noise);
    EXPECT_EQ(posterior.mean, prior.mean);
    EXPECT_EQ(posterior.covariance, prior.covariance);
  }
}

TEST(EdgeCases, CollinearRangePairLearnsNothingAcrossTheLine) {
  Instance instance = two_robot_instance(SensorKind::range, 2);
  instance.robots[1].pose = {2.0, 0.0, 0.0};  // both on the x axis with target 0
  const std::vector<int> team{0, 1}, still{0, 0};
  const Eigen::Matrix2d P = test::planned_posterior(instance, 0, team, still);
  EXPECT_TRUE(positive_definite(0.5 * (P + P.transpose())));
  EXPECT_NEAR(P(1, 1), 1.0, 1e-12) << "range along x says nothing about y";
  EXPECT_LT(P(0, 0), 0.5);
  expect_sane_table(instance, build_quality_table(instance));
}

TEST(EdgeCases, BearingInnovationWrapsAtPi) {
  // The target is straight behind the robot: the true bearing is just below +π, the estimate's
  // just above −π. Unwrapped, the innovation would be ≈ 2π and throw the estimate far off.
  const Pose pose{0.0, 0.0, 0.0};
  const Estimate prior{{-5.0, -1e-3}, 0.04 * Eigen::Matrix2d::Identity()};
  const Eigen::Vector2d truth(-5.0, 1e-3);
  const Measurement z = measure(SensorKind::bearing, pose, truth);
  ASSERT_GT(z(0), 3.0);
  ASSERT_LT(measure(SensorKind::bearing, pose, prior.mean)(0), -3.0);
  const Observation observation{SensorKind::bearing, pose, z};
  const Estimate posterior = update(prior, std::span(&observation, 1), SensorNoise{});
  EXPECT_LT((posterior.mean - truth).norm(), (prior.mean - truth).norm()) << posterior.mean.transpose();
  EXPECT_TRUE(positive_definite(posterior.covariance));
}

TEST(EdgeCases, QualitiesDoNotDependOnWhereTheOriginIs) {
  std::vector<SensorKind> sensors{SensorKind::range, SensorKind::bearing, SensorKind::range_bearing};
  for (const SensorKind sensor : sensors) {
    const Instance near = two_robot_instance(sensor, 1);
    Instance far = near;
    for (RobotSpec& robot : far.robots) robot.pose.x += 1e6, robot.pose.y -= 1e6;
    for (Estimate& target : far.targets) target.mean += Eigen::Vector2d(1e6, -1e6);
    const QualityTable a = build_quality_table(near), b = build_quality_table(far);
    expect_sane_table(far, b);
    for (std::size_t k = 0; k < a.quality.size(); ++k)
      EXPECT_NEAR(a.quality[k], b.quality[k], 1e-6 * a.quality[k]) << to_string(sensor) << " entry " << k;
  }
}

TEST(EdgeCases, CovariancesFromNanoToMegaGiveSaneQualities) {
  for (const Metric metric : {Metric::trace, Metric::logdet, Metric::max_eigenvalue})
    for (const double scale : {1e-9, 1e-6, 1e-3, 1.0, 1e3, 1e6}) {
      for (const int n : {1, 2}) {
        Instance instance = two_robot_instance(SensorKind::range_bearing, n);
        instance.metric = metric;
        for (Estimate& target : instance.targets) target.covariance << 2.0 * scale, 0.5 * scale, 0.5 * scale, scale;
        expect_sane_table(instance, build_quality_table(instance));
        const std::vector<int> team = n == 1 ? std::vector<int>{0} : std::vector<int>{0, 1};
        const std::vector<int> actions(team.size(), 4);
        const Eigen::Matrix2d P = test::planned_posterior(instance, 0, team, actions);
        EXPECT_TRUE(positive_definite(0.5 * (P + P.transpose()))) << "scale " << scale;
        EXPECT_LE(P.trace(), instance.targets[0].covariance.trace() * (1 + 1e-12));
      }
    }
}

/// Simulates and checks every step: finite poses, SPD covariances.
SimulationResult simulate_checked(const Scenario& scenario) {
  SimulationResult result = simulate(scenario);
  for (const StepRecord& step : result.steps) {
    for (const TargetRecord& target : step.targets) {
      EXPECT_TRUE(positive_definite(target.estimate.covariance)) << "step " << step.step;
      EXPECT_TRUE(target.estimate.mean.allFinite() && target.truth.allFinite()) << "step " << step.step;
    }
    for (const RobotRecord& robot : step.robots)
      EXPECT_TRUE(std::isfinite(robot.pose.x) && std::isfinite(robot.pose.y) && std::isfinite(robot.pose.theta));
  }
  return result;
}

Scenario small_scenario() {
  Scenario s;
  s.name = "edge";
  s.steps = 100;
  s.fleet.robots = {{.pose = {1.0, 1.0, 0.0}, .sensor = SensorKind::range},
              {.pose = {19.0, 1.0, kPi}, .sensor = SensorKind::bearing},
              {.pose = {10.0, 19.0, -kPi / 2}, .sensor = SensorKind::range_bearing}};
  s.world.targets = {{.position = {10.0, 10.0}, .motion = CircularMotion{{10.0, 14.0}, 0.3}, .process_noise = 0.01 * Eigen::Matrix2d::Identity()},
               {.position = {5.0, 5.0}, .motion = RandomWalk{}, .process_noise = 0.02 * Eigen::Matrix2d::Identity()}};
  return s;
}

TEST(EdgeCases, TargetsMayLeaveTheWorld) {
  Scenario s = small_scenario();
  s.world.targets[1].motion = ConstantVelocity{{4.0, 3.0}};  // 5 m/s: gone after a few seconds
  const SimulationResult result = simulate_checked(s);
  EXPECT_GT(result.steps.back().targets[1].truth.x(), 100.0);
  EXPECT_LT(result.steps.back().targets[1].estimate.covariance.trace(), 1e6);
}

TEST(EdgeCases, ZeroLengthActionsOnly) {
  Scenario s = small_scenario();
  s.fleet.actions = {{0.0, 0.0}};
  const SimulationResult result = simulate_checked(s);
  for (std::size_t i = 0; i < s.fleet.robots.size(); ++i) {
    EXPECT_EQ(result.steps.back().robots[i].pose.x, s.fleet.robots[i].pose.x);
    EXPECT_EQ(result.steps.back().robots[i].pose.theta, s.fleet.robots[i].pose.theta);
  }
  EXPECT_LT(mean_covariance_trace(result.steps.back()), mean_covariance_trace(result.steps.front()));
}

TEST(EdgeCases, CovariancesStayPositiveDefiniteOverAHundredThousandSteps) {
  Scenario s = small_scenario();
  s.steps = 100000;
  s.fleet.actions = action_grid(std::vector{0.0, 1.5}, std::vector{0.0, 0.7});
  // Long outages: one target goes unobserved for a while, its covariance grows, then shrinks.
  s.world.failures = {{.robot = 0, .step = 20000, .recover_step = 30000}, {.robot = 1, .step = 25000, .recover_step = 60000}};
  Simulator simulator(s);
  double largest_trace = 0.0, smallest_trace = 1e300;
  while (!simulator.done()) {
    const StepRecord& step = simulator.step();
    for (const TargetRecord& target : step.targets) {
      ASSERT_TRUE(positive_definite(target.estimate.covariance)) << "step " << step.step;
      ASSERT_TRUE(target.estimate.mean.allFinite()) << "step " << step.step;
      largest_trace = std::max(largest_trace, target.estimate.covariance.trace());
      smallest_trace = std::min(smallest_trace, target.estimate.covariance.trace());
    }
  }
  EXPECT_GT(smallest_trace, 0.0);
  EXPECT_LT(largest_trace, 1e4);
}

TEST(EdgeCases, AFilterThatOverflowsStopsTheRunNamingStepAndTarget) {
  Scenario s = small_scenario();
  s.fleet.robots.resize(1);  // target 1 is never seen, and its prediction grows without bound
  s.world.targets[1].process_noise = 1e306 * Eigen::Matrix2d::Identity();
  Simulator simulator(s);
  try {
    while (!simulator.done()) simulator.step();
    FAIL() << "the covariance should have overflowed";
  } catch (const SolverError& error) {  // an mrtt::Error: the CLI reports it as such (exit 1)
    const std::string message = error.what();
    EXPECT_NE(message.find("target 1"), std::string::npos) << message;
    EXPECT_NE(message.find("step " + std::to_string(simulator.current().step + 1)), std::string::npos) << message;
  }
  for (const TargetRecord& target : simulator.current().targets) EXPECT_TRUE(target.estimate.covariance.allFinite());
}

TEST(EdgeCases, OutputFilesNeverHoldNanOrInf) {
  Scenario s = small_scenario();
  s.steps = 40;
  s.tracker.priors = {{.covariance = 1e6 * Eigen::Matrix2d::Identity()},
                      {.covariance = 1e-9 * Eigen::Matrix2d::Identity(), .error = Eigen::Vector2d::Zero()}};
  s.world.failures = {{.robot = 2, .step = 5}};
  const SimulationResult result = simulate_checked(s);
  const std::regex non_finite(R"((^|[^A-Za-z])(nan|-?inf)([^A-Za-z]|$))", std::regex::icase);
  for (const std::string& text : {steps_csv(result), robots_csv(result), summary_json(result)})
    EXPECT_FALSE(std::regex_search(text, non_finite)) << text.substr(0, 400);
}

}  // namespace
}  // namespace mrtt
