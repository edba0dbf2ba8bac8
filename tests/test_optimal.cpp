#include "mrtt/assign/optimal.hpp"

#include <gtest/gtest.h>

#include "mrtt/assign/exhaustive.hpp"
#include "mrtt/assign/greedy.hpp"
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

}  // namespace
}  // namespace mrtt
