#include "mrtt/quality/quality_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// Best joint action by enumerating every combination through the direct formula.
std::pair<double, std::vector<int>> brute_force_best(const Instance& instance, std::span<const int> team, int target) {
  const std::size_t n = team.size();
  std::vector<int> actions(n, 0), best_actions;
  double best = -std::numeric_limits<double>::infinity();
  while (true) {
    const double q = team_quality(instance, target, team, actions);
    if (q > best) {
      best = q;
      best_actions = actions;
    }
    std::size_t k = n;
    while (k > 0 && ++actions[k - 1] == static_cast<int>(robot_actions(instance, team[k - 1]).size())) actions[--k] = 0;
    if (k == 0) return {best, best_actions};
  }
}

TEST(QualityTable, TeamsAreLexicographicCombinations) {
  std::mt19937_64 rng(1);
  const QualityTable table = build_quality_table(test::random_test_instance(rng, 5, 1, 3));
  ASSERT_EQ(table.num_teams(), 10);
  EXPECT_EQ(std::vector<int>(table.team(0).begin(), table.team(0).end()), (std::vector{0, 1, 2}));
  EXPECT_EQ(std::vector<int>(table.team(1).begin(), table.team(1).end()), (std::vector{0, 1, 3}));
  EXPECT_EQ(std::vector<int>(table.team(9).begin(), table.team(9).end()), (std::vector{2, 3, 4}));
  EXPECT_EQ(count_teams(50, 2), 1225);
  EXPECT_EQ(count_teams(3, 4), 0);
  EXPECT_THROW(count_teams(1000, 10), InvalidInput);
}

/// Every cell against the brute force: the best quality, and the reported joint action attains it.
void expect_matches_brute_force(const Instance& instance, const std::string& label) {
  const QualityTable table = build_quality_table(instance);
  for (int t = 0; t < table.num_teams(); ++t) {
    for (int j = 0; j < table.num_targets; ++j) {
      const auto [best, actions] = brute_force_best(instance, table.team(t), j);
      ASSERT_NEAR(table.weight(t, j), best, 1e-9 * std::max(1.0, std::abs(best))) << label << " team " << t << " target " << j;
      EXPECT_NEAR(team_quality(instance, j, table.team(t), table.actions(t, j)), table.weight(t, j),
                  1e-9 * std::max(1.0, best));
      EXPECT_GE(table.weight(t, j), 0.0);
      if (best == 0.0) {
        EXPECT_EQ(table.weight(t, j), 0.0) << label << " team " << t << " target " << j;
      }
    }
  }
}

TEST(QualityTable, MatchesBruteForceOverJointActions) {
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3;
    const Metric metric = static_cast<Metric>(trial / 3 % 3);
    expect_matches_brute_force(test::random_test_instance(rng, n + 2, 2, n, metric), "trial " + std::to_string(trial));
  }
}

TEST(QualityTable, MatchesBruteForceForEveryTargetOfEveryLaneGroup) {
  // The kernels evaluate targets in groups of 2 to 8 with padded rows: every count around those
  // sizes must give each real target its own answer.
  std::mt19937_64 rng(7);
  for (int targets : {1, 3, 4, 5, 7, 8, 9, 12, 16, 17, 23})
    for (int n : {1, 2}) {
      const Metric metric = static_cast<Metric>((targets + n) % 3);
      expect_matches_brute_force(test::random_test_instance(rng, n + 3, targets, n, metric),
                                 std::to_string(targets) + " targets, n = " + std::to_string(n));
    }
}

TEST(QualityTable, MatchesBruteForceWithSensingLimits) {
  std::mt19937_64 rng(19);
  int cells = 0, zeros = 0;
  for (int trial = 0; trial < 90; ++trial) {
    const int n = 1 + trial % 3;
    const Metric metric = static_cast<Metric>(trial / 3 % 3);
    Instance instance = test::random_test_instance(rng, n + 2 + trial % 2, 3 + trial % 6, n, metric);
    test::add_random_sensing_limits(rng, instance);
    const std::string label = "trial " + std::to_string(trial);
    expect_matches_brute_force(instance, label);
    // A team none of whose members senses the target, with any action, has quality exactly 0;
    // for trace and logdet any information at all makes it positive.
    const QualityTable table = build_quality_table(instance);
    for (int t = 0; t < table.num_teams(); ++t)
      for (int j = 0; j < table.num_targets; ++j) {
        bool sensed = false;
        for (int r : table.team(t))
          for (int k = 0; k < static_cast<int>(robot_actions(instance, r).size()); ++k)
            sensed = sensed || !action_information(instance, r, k, j).isZero();
        ++cells;
        zeros += table.weight(t, j) == 0.0;
        if (!sensed) {
          EXPECT_EQ(table.weight(t, j), 0.0) << label;
        } else if (metric != Metric::max_eigenvalue) {
          EXPECT_GT(table.weight(t, j), 0.0) << label;
        }
      }
  }
  EXPECT_GT(zeros, cells / 4);  // the limits matter
  EXPECT_LT(zeros, cells);
}

/// A random instance of `sensor` robots (none: mixed) with sensing limits and a random p_D < 1.
Instance random_detection_instance(std::mt19937_64& rng, int robots, int targets, int team_size, Metric metric,
                                   std::optional<SensorKind> sensor) {
  Instance instance = test::random_test_instance(rng, robots, targets, team_size, metric);
  if (rng() % 4 != 0) test::add_random_sensing_limits(rng, instance);  // else unlimited: p0 only
  test::add_random_detection(rng, instance);
  if (sensor)
    for (RobotSpec& robot : instance.robots) robot.sensor = *sensor;
  return instance;
}

TEST(QualityTable, ExpectedInformationEqualsTheDirectFormulaInEveryInstructionSet) {
  const std::optional<SensorKind> sensors[] = {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing, std::nullopt};
  test::for_each_supported_isa([&](VectorIsa isa) {
    std::mt19937_64 rng(33);
    int weighted = 0;
    for (int trial = 0; trial < 72; ++trial) {
      const int n = 1 + trial % 3;
      const Metric metric = static_cast<Metric>(trial / 3 % 3);
      const std::optional<SensorKind> sensor = sensors[trial / 9 % 4];
      const Instance instance = random_detection_instance(rng, n + 2, 1 + trial % 11, n, metric, sensor);
      Instance certain = instance;
      certain.sensing.detection = {};
      for (RobotSpec& robot : certain.robots) robot.detection_probability.reset(), robot.edge_probability.reset();
      const QualityTable table = build_quality_table(instance), unweighted = build_quality_table(certain);
      const std::string label = std::string(to_string(isa)) + ", trial " + std::to_string(trial);
      for (int t = 0; t < table.num_teams(); ++t)
        for (int j = 0; j < table.num_targets; ++j) {
          const double best = test::direct_best_quality(instance, j, table.team(t));
          const double tolerance = 1e-9 * std::max(1.0, best);
          ASSERT_NEAR(table.weight(t, j), best, tolerance) << label << " team " << t << " target " << j;
          EXPECT_NEAR(test::direct_expected_quality(instance, j, table.team(t), table.actions(t, j)), best, tolerance) << label;
          EXPECT_NEAR(team_quality(instance, j, table.team(t), table.actions(t, j)), best, tolerance) << label;
          weighted += table.weight(t, j) < unweighted.weight(t, j) - tolerance;
        }
    }
    EXPECT_GT(weighted, 100) << "p_D < 1 lowers the qualities";
  });
}

TEST(QualityTable, CertainDetectionIsTheQualityWithoutDetectionProbabilities) {
  // p_D = 1 given explicitly (robots' own 1 and an edge of 1) is §2's quality, bit for bit.
  std::mt19937_64 rng(34);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + trial % 3;
    Instance instance = test::random_test_instance(rng, n + 3, 1 + trial % 9, n, static_cast<Metric>(trial % 3));
    test::add_random_sensing_limits(rng, instance);
    Instance certain = instance;
    if (std::isfinite(certain.sensing.max_range)) certain.sensing.detection.edge_probability = 1.0;
    for (RobotSpec& robot : certain.robots) robot.detection_probability = 1.0;
    const QualityTable expected = build_quality_table(instance), table = build_quality_table(certain);
    EXPECT_EQ(table.quality, expected.quality) << trial;
    EXPECT_EQ(table.best_actions, expected.best_actions) << trial;
  }
}

TEST(QualityTable, CloseRangeQualityIsAccurateToMachinePrecision) {
  // A bearing robot r from the target's mean: its information ~1 / (r² σ²) dwarfs the prior's.
  // Reference: the covariance form of the rank-one update in long double, which has no
  // cancellation: with h = (−d_y, d_x) / r², P⁺ = P − (P h)(P h)ᵀ / (hᵀ P h + σ²).
  using Real = long double;
  const Eigen::Matrix2d prior{{2.1, 0.3}, {0.3, 1.4}};
  for (const Metric metric : {Metric::trace, Metric::logdet, Metric::max_eigenvalue})
    for (const double r : {1.0, 1e-2, 1e-3, 1e-4})
      for (const double angle : {0.0, 0.4, 2.0, -2.9}) {
        Instance instance;
        instance.metric = metric;
        instance.actions = {{0.0, 0.0}};
        instance.robots = {{{1.0, -2.0, 0.7}, SensorKind::bearing}};
        const Eigen::Vector2d mean(1.0 + r * std::cos(angle), -2.0 + r * std::sin(angle));
        instance.targets = {{mean, prior}};
        const double quality = build_quality_table(instance).weight(0, 0);

        const Real dx = Real(mean.x()) - 1.0L, dy = Real(mean.y()) + 2.0L, r2 = dx * dx + dy * dy;
        const Real variance = Real(instance.sensor_noise.bearing.base) +
                              Real(instance.sensor_noise.bearing.per_meter) * std::sqrt(r2);
        const Real h[2] = {-dy / r2, dx / r2};
        const Real p[2][2] = {{prior(0, 0), prior(0, 1)}, {prior(1, 0), prior(1, 1)}};
        const Real ph[2] = {p[0][0] * h[0] + p[0][1] * h[1], p[1][0] * h[0] + p[1][1] * h[1]};
        const Real s = h[0] * ph[0] + h[1] * ph[1] + variance;
        const Real post_a = p[0][0] - ph[0] * ph[0] / s, post_b = p[0][1] - ph[0] * ph[1] / s,
                   post_c = p[1][1] - ph[1] * ph[1] / s;
        const auto largest = [](Real a, Real b, Real c) { return (a + c) / 2 + std::sqrt((a - c) * (a - c) / 4 + b * b); };
        Real expected = 0;
        switch (metric) {
          case Metric::trace: expected = (ph[0] * ph[0] + ph[1] * ph[1]) / s; break;
          case Metric::logdet: expected = std::log1p((s - variance) / variance); break;
          case Metric::max_eigenvalue: expected = largest(p[0][0], p[0][1], p[1][1]) - largest(post_a, post_b, post_c); break;
        }
        EXPECT_NEAR(quality, static_cast<double>(expected), 1e-12 * static_cast<double>(expected))
            << to_string(metric) << " at " << r << " m, angle " << angle;
      }
}

TEST(QualityTable, MatchesBruteForceAcrossTargetBlocks) {
  // About 5000 robot actions: the information terms of 40 targets exceed one block (4 MiB).
  std::mt19937_64 rng(8);
  expect_matches_brute_force(test::random_test_instance(rng, 1000, 40, 1), "1000 robots, 40 targets");
}

TEST(QualityTable, IdenticalForEveryThreadCount) {
  std::mt19937_64 rng(3);
  const Instance instance = test::random_test_instance(rng, 40, 7, 2);
  const QualityTable one = build_quality_table(instance, {.threads = 1});
  for (int threads : {2, 3, 8}) {
    const QualityTable many = build_quality_table(instance, {.threads = threads});
    EXPECT_EQ(many.quality, one.quality);
    EXPECT_EQ(many.best_actions, one.best_actions);
    EXPECT_EQ(many.members, one.members);
  }
}

TEST(QualityTable, RebuildingInPlaceEqualsAFreshBuild) {
  std::mt19937_64 rng(6);
  QualityTable reused;
  for (const auto& [N, M, n] : std::vector<std::tuple<int, int, int>>{{8, 3, 2}, {8, 5, 2}, {6, 2, 3}, {9, 4, 1}, {9, 4, 1}}) {
    const Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>(N % 3));
    build_quality_table(instance, reused, {.threads = 2});
    const QualityTable fresh = build_quality_table(instance);
    EXPECT_EQ(reused.members, fresh.members);
    EXPECT_EQ(reused.quality, fresh.quality);
    EXPECT_EQ(reused.best_actions, fresh.best_actions);
    EXPECT_EQ(reused.num_targets, M);
    EXPECT_EQ(reused.team_size, n);
  }
}

TEST(QualityTable, TiesGoToTheFirstJointAction) {
  // Every action of a stationary sensor with omega only changes the heading: range-only
  // information is the same for all of them, so the first action must be reported.
  Instance instance;
  instance.actions = action_grid(std::vector{0.0}, std::vector{0.0, 0.5, -0.5});
  instance.robots = {{{0, 0, 0}, SensorKind::range, {}}, {{5, 5, 1}, SensorKind::range, {}}};
  instance.targets = {{{2, 1}, Eigen::Matrix2d::Identity()}};
  instance.team_size = 2;
  const QualityTable table = build_quality_table(instance);
  EXPECT_EQ(std::vector<int>(table.actions(0, 0).begin(), table.actions(0, 0).end()), (std::vector{0, 0}));
}

TEST(QualityTable, RefusesTablesAboveTheMemoryLimit) {
  std::mt19937_64 rng(4);
  const Instance instance = test::random_test_instance(rng, 40, 10, 3);
  try {
    build_quality_table(instance, {.max_bytes = 1 << 20});
    FAIL() << "expected a refusal";
  } catch (const LimitExceeded& e) {
    EXPECT_EQ(std::string(e.what()),
              "the quality table for 40 robots in teams of 3 and 10 targets needs 2 MiB, above the limit of 1 MiB");
    EXPECT_EQ(e.kind(), Limit::memory_bytes);
    EXPECT_EQ(e.needed(), static_cast<double>(quality_table_bytes(40, 10, 3)));
    EXPECT_EQ(e.limit(), static_cast<double>(1 << 20));
  }
  EXPECT_GT(quality_table_bytes(40, 10, 3), std::size_t{1} << 20);
}

TEST(QualityTable, RejectsInvalidInstances) {
  std::mt19937_64 rng(5);
  Instance instance = test::random_test_instance(rng, 3, 2, 1);
  instance.targets[1].covariance(0, 0) = -1;
  EXPECT_THROW(build_quality_table(instance), InvalidInput);
}

TEST(QualityTable, RejectsBadSensingLimitsNamingTheField) {
  std::mt19937_64 rng(5);
  const Instance valid = test::random_test_instance(rng, 3, 2, 1);
  const auto message = [&](auto&& change) {
    Instance instance = valid;
    change(instance);
    return test::refusal_message([&] { validate(instance); });
  };
  const auto names = [&](const std::string& field, auto&& change) {
    return message(change).find(field + ":") != std::string::npos;
  };
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(names("sensing.max_range", [&](Instance& i) { i.sensing.max_range = 0.0; }));
  EXPECT_TRUE(names("sensing.max_range", [&](Instance& i) { i.sensing.max_range = -inf; }));
  EXPECT_TRUE(names("sensing.fov", [&](Instance& i) { i.sensing.fov = 7.0; }));
  EXPECT_TRUE(names("robots[1].max_range", [&](Instance& i) { i.robots[1].max_range = -1.0; }));
  EXPECT_TRUE(names("robots[2].max_range", [&](Instance& i) { i.robots[2].max_range = std::nan(""); }));
  EXPECT_TRUE(names("robots[0].fov", [&](Instance& i) { i.robots[0].fov = 0.0; }));
  EXPECT_TRUE(names("robots[0].fov", [&](Instance& i) { i.robots[0].fov = inf; }));
  EXPECT_TRUE(names("sensor_noise.bearing.per_radian", [&](Instance& i) { i.sensor_noise.bearing.per_radian = -0.1; }));
  EXPECT_EQ(message([&](Instance& i) { i.robots[0].max_range = inf, i.robots[1].fov = 2 * std::numbers::pi; }), "accepted");
  // p_D in (0, 1], NaN refused (a shared edge of NaN is DetectionModel's "none"); p_edge only
  // with a finite max_range.
  for (double p : {0.0, 1.5, -0.2, std::nan("")}) {
    EXPECT_TRUE(names("sensing.detection_probability", [&](Instance& i) { i.sensing.detection.probability = p; })) << p;
    EXPECT_TRUE(names("robots[1].detection_probability", [&](Instance& i) { i.robots[1].detection_probability = p; })) << p;
    EXPECT_TRUE(names("robots[2].p_edge", [&](Instance& i) { i.robots[2].max_range = 5.0, i.robots[2].edge_probability = p; })) << p;
    if (std::isnan(p)) continue;
    EXPECT_TRUE(names("sensing.p_edge", [&](Instance& i) {
      i.sensing.max_range = 5.0, i.sensing.detection.edge_probability = p;
    })) << p;
  }
  EXPECT_TRUE(names("sensing.p_edge", [&](Instance& i) { i.sensing.detection.edge_probability = 0.5; }));
  EXPECT_TRUE(names("robots[0].p_edge", [&](Instance& i) { i.robots[0].edge_probability = 0.5; }));
  EXPECT_TRUE(names("robots[0].p_edge", [&](Instance& i) {
    i.sensing.max_range = 5.0, i.robots[0].max_range = inf, i.robots[0].edge_probability = 0.5;
  }));
  EXPECT_EQ(message([&](Instance& i) {
    i.sensing.max_range = 5.0, i.sensing.detection = {0.9, 0.4};
    i.robots[0].max_range = inf;  // a shared p_edge does not reach a robot of unlimited range
    i.robots[1].detection_probability = 1.0, i.robots[1].edge_probability = 1.0;
  }), "accepted");
}

TEST(QualityTable, RejectsNonFiniteFieldsNamingThemWhole) {  // names are spelled out only on error
  std::mt19937_64 rng(5);
  const Instance valid = test::random_test_instance(rng, 3, 2, 1);
  const auto message = [&](auto&& change) {
    Instance instance = valid;
    change(instance);
    try {
      validate(instance);
    } catch (const InvalidInput& e) {
      return std::string(e.what()).substr(0, std::string(e.what()).find(':'));
    }
    return std::string("accepted");
  };
  const double nan = std::nan("");
  EXPECT_EQ(message([&](Instance& i) { i.robots[1].pose.theta = nan; }), "robots[1].pose[2]");
  EXPECT_EQ(message([&](Instance& i) { i.robots[2].actions = {{1.0, 0.0}, {nan, 0.0}}; }), "robots[2].actions[1][0]");
  EXPECT_EQ(message([&](Instance& i) { i.targets[0].mean.y() = nan; }), "targets[0].mean[1]");
  EXPECT_EQ(message([&](Instance& i) { i.targets[1].covariance(0, 1) = nan; }), "targets[1].covariance[0][1]");
  EXPECT_EQ(message([&](Instance& i) { i.targets[1].covariance(1, 1) = -1.0; }), "targets[1].covariance");
  EXPECT_EQ(message([&](Instance& i) { i.actions[0].omega = nan; }), "actions[0][1]");
  EXPECT_EQ(message([](Instance&) {}), "accepted");
}

}  // namespace
}  // namespace mrtt
