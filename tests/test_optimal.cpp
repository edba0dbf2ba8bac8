#include "mrtt/assign/optimal.hpp"

#include <gtest/gtest.h>

#include "mrtt/assign/exhaustive.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"
#include "assign/conflict_components.hpp"  // private (src/)
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Optimal, EqualsExhaustiveOnRandomSmallInstances) {
  std::mt19937_64 rng(41);
  int compared = 0;
  for (int trial = 0; trial < 360; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % (n == 3 ? 2 : 3));
    const int extra = static_cast<int>(rng() % 3) - (trial % 7 == 0 ? 1 : 0);  // N < n·M now and then
    const int N = std::max(n, n * M + extra);
    const Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>(trial / 3 % 3));
    const QualityTable table = build_quality_table(instance);
    const Assignment best = optimal(table);
    const Assignment enumerated = exhaustive(table);
    ASSERT_NEAR(best.value, enumerated.value, 1e-9 * std::max(1.0, enumerated.value)) << "trial " << trial;
    EXPECT_NEAR(best.value, test::brute_force_optimum(table), 1e-9 * std::max(1.0, best.value));
    EXPECT_EQ(best.status, AssignmentStatus::proven_optimal);
    EXPECT_EQ(static_cast<int>(best.teams.size()), covered_target_count(N, M, n));
    // optimal ≥ greedy ≥ optimal / (n + 1)
    const double g = greedy(table).value;
    EXPECT_LE(g, best.value + 1e-9);
    EXPECT_GE(g, best.value / (n + 1) - 1e-12);
    ++compared;
  }
  EXPECT_EQ(compared, 360);
}

TEST(Optimal, EqualsExhaustiveWithSensingLimitsAndFormsNoZeroQualityTeam) {
  std::mt19937_64 rng(119);
  int uncovered = 0;
  for (int trial = 0; trial < 240; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % (n == 3 ? 2 : 4));
    const int N = std::max(n, n * M + static_cast<int>(rng() % 3) - (trial % 5 == 0 ? 1 : 0));
    Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>(trial / 3 % 3));
    test::add_random_sensing_limits(rng, instance);
    const QualityTable table = build_quality_table(instance);
    const Assignment best = optimal(table);
    const Assignment enumerated = exhaustive(table);
    const std::string label = "trial " + std::to_string(trial);
    ASSERT_NEAR(best.value, enumerated.value, 1e-9 * std::max(1.0, enumerated.value)) << label;
    EXPECT_NEAR(best.value, test::brute_force_optimum(table), 1e-9 * std::max(1.0, best.value)) << label;
    const Assignment g = greedy(table);
    EXPECT_LE(g.value, best.value + 1e-9);
    EXPECT_GE(g.value, best.value / (n + 1) - 1e-12);
    for (const Assignment* a : {&best, &enumerated, &g}) {
      for (const TeamAssignment& team : a->teams) EXPECT_GT(team.quality, 0.0) << label << " " << to_string(a->algorithm);
      // Every robot is in a team or idle, every target covered or uncovered.
      std::size_t members = a->idle_robots.size();
      for (const TeamAssignment& team : a->teams) members += team.robots.size();
      EXPECT_EQ(members, static_cast<std::size_t>(N)) << label;
      EXPECT_EQ(a->teams.size() + a->uncovered_targets.size(), static_cast<std::size_t>(M)) << label;
    }
    uncovered += static_cast<int>(best.uncovered_targets.size());
  }
  EXPECT_GT(uncovered, 20);  // the limits leave targets without a team
}

TEST(Optimal, AssignmentIsFeasibleAndItsQualitiesAreTheTables) {
  std::mt19937_64 rng(42);
  const Instance instance = test::random_test_instance(rng, 12, 5, 2);
  const QualityTable table = build_quality_table(instance);
  const Assignment a = optimal(table, {.threads = 2});
  std::vector<int> seen(12, 0);
  double sum = 0.0;
  for (const TeamAssignment& t : a.teams) {
    for (int r : t.robots) ++seen[static_cast<std::size_t>(r)];
    EXPECT_NEAR(t.quality, team_quality(instance, t.target, t.robots, t.actions), 1e-9);
    sum += t.quality;
  }
  for (int count : seen) EXPECT_LE(count, 1);
  EXPECT_NEAR(a.value, sum, 1e-12);
  EXPECT_EQ(a.idle_robots.size(), 2u);
}

TEST(Optimal, TimeLimitedRunReturnsAFeasibleAssignment) {
  std::mt19937_64 rng(43);
  const Instance instance = test::random_test_instance(rng, 40, 20, 2);
  const QualityTable table = build_quality_table(instance);
  const Assignment a = optimal(table, {.time_limit_seconds = 1e-3});
  ASSERT_TRUE(a.from_exact_solver());
  EXPECT_EQ(a.teams.size(), 20u);
  EXPECT_GE(a.value, greedy(table).value - 1e-9);  // CBC starts from the greedy solution
  if (a.status == AssignmentStatus::time_limited) {
    EXPECT_GT(a.gap, 0.0);
  }
}

TEST(SparseOptimal, EqualsTheDenseOptimum) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 330; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = test::limited_instance(rng, n + trial % 8, 1 + trial % 5, n, test::reach_ranges[trial % 6]);
    const QualityTable dense = build_quality_table(instance);
    const Assignment expected = optimal(dense), sparse = optimal(build_sparse_quality_table(instance));
    EXPECT_NEAR(sparse.value, expected.value, 1e-9 * (1 + expected.value)) << "trial " << trial;
    EXPECT_EQ(sparse.status, AssignmentStatus::proven_optimal);
    test::expect_feasible_on_dense(sparse, instance, dense);
  }
}

TEST(Decomposition, TheTimeLimitBoundsTheWholeCallNotEachComponent) {
  std::mt19937_64 rng(23);
  Instance instance = test::random_test_instance(rng, 8, 4, 2);
  instance.sensing.max_range = 1e3;  // finite, yet one component of every target
  const SparseQualityTable table = build_sparse_quality_table(instance);
  const Assignment proven = optimal(table);
  ASSERT_EQ(proven.status, AssignmentStatus::proven_optimal);
  // The limit is spent before the first component starts: none is searched, none proven.
  const Assignment out_of_time = optimal(table, {.time_limit_seconds = 1e-12});
  EXPECT_EQ(out_of_time.status, AssignmentStatus::time_limited);
  EXPECT_LE(out_of_time.value, proven.value + 1e-9);
  EXPECT_GT(out_of_time.gap, 0.0);
  EXPECT_EQ(optimal(table, {.time_limit_seconds = 1e6}).value, proven.value);
}

/// Robots and targets in `clusters` groups 100 m apart (range 3 m): one component per group.
Instance clustered_instance(std::mt19937_64& rng, int clusters, int team_size) {
  Instance instance = test::random_test_instance(rng, clusters * (team_size + 2), clusters * 2, team_size);
  instance.sensing.max_range = 3.0;
  for (std::size_t i = 0; i < instance.robots.size(); ++i) instance.robots[i].pose.x += 100.0 * static_cast<double>(i % clusters);
  for (std::size_t j = 0; j < instance.targets.size(); ++j) instance.targets[j].mean.x() += 100.0 * static_cast<double>(j % clusters);
  return instance;
}

TEST(Decomposition, ComponentsSolvedApartEqualTheWholeOptimum) {
  std::mt19937_64 rng(19);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 1 + trial % 2;
    const Instance instance = clustered_instance(rng, 6, n);
    const SparseQualityTable table = build_sparse_quality_table(instance);
    const auto components = detail::conflict_components(table);
    EXPECT_GE(components.size(), 4u) << "trial " << trial;
    for (const auto& c : components)  // no robot is a sensing member for two components
      for (int j : c)
        for (int r : table.in_reach(j)) EXPECT_EQ(r % 6, j % 6);
    const Assignment whole = optimal(build_quality_table(instance));
    const Assignment one = optimal(table), parallel = optimal(table, {.threads = 3});
    EXPECT_NEAR(one.value, whole.value, 1e-9 * (1 + whole.value)) << "trial " << trial;
    EXPECT_EQ(test::teams_of(parallel), test::teams_of(one));
  }
}

}  // namespace
}  // namespace mrtt
