#include <gtest/gtest.h>

#include "mrtt/assign/greedy.hpp"
#include "mrtt/error.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// Greedy's primary teams, and every idle robot a backup of a random covered target with a
/// random action.
Assignment random_plan(std::mt19937_64& rng, const Instance& instance) {
  Assignment plan = greedy(build_quality_table(instance));
  if (plan.teams.empty()) return plan;
  for (int robot : plan.idle_robots) {
    const int team = std::uniform_int_distribution<int>(0, static_cast<int>(plan.teams.size()) - 1)(rng);
    const int actions = static_cast<int>(robot_actions(instance, robot).size());
    plan.backups.push_back({plan.teams[static_cast<std::size_t>(team)].target, robot,
                            std::uniform_int_distribution<int>(0, actions - 1)(rng)});
  }
  plan.idle_robots.clear();
  return plan;
}

/// Σ_j q(S_j \ removed, j) by team_quality on each target's surviving robots.
double recount(const Instance& instance, const Assignment& plan, const std::vector<int>& removed) {
  const auto gone = [&](int r) { return std::find(removed.begin(), removed.end(), r) != removed.end(); };
  std::vector<std::vector<int>> robots(instance.targets.size()), actions(instance.targets.size());
  const auto add = [&](int j, int r, int a) {
    if (gone(r)) return;
    robots[static_cast<std::size_t>(j)].push_back(r);
    actions[static_cast<std::size_t>(j)].push_back(a);
  };
  for (const TeamAssignment& team : plan.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k) add(team.target, team.robots[k], team.actions[k]);
  for (const Backup& b : plan.backups) add(b.target, b.robot, b.action);
  double value = 0.0;
  for (std::size_t j = 0; j < robots.size(); ++j)
    value += team_quality(instance, static_cast<int>(j), robots[j], actions[j]);
  return value;
}

/// The naive worst case: every set of at most α robots of the whole fleet.
double naive_robust_value(const Instance& instance, const Assignment& plan, int attacks) {
  const int N = static_cast<int>(instance.robots.size());
  double worst = recount(instance, plan, {});
  for (int mask = 0; mask < (1 << N); ++mask) {
    if (std::popcount(static_cast<unsigned>(mask)) > attacks) continue;
    std::vector<int> removed;
    for (int r = 0; r < N; ++r)
      if (mask >> r & 1) removed.push_back(r);
    worst = std::min(worst, recount(instance, plan, removed));
  }
  return worst;
}

TEST(RobustValue, MatchesANaiveRecountOverEveryRemovalSet) {
  std::mt19937_64 rng(2101);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 3, M = 1 + trial % 4, N = std::min(10, n * M + trial % 4);
    const Instance instance = test::random_test_instance(rng, std::max(N, n), M, n,
                                                         trial % 2 ? Metric::logdet : Metric::trace);
    const Assignment plan = random_plan(rng, instance);
    EXPECT_NEAR(plan_value(instance, plan), recount(instance, plan, {}), 1e-9);
    for (int attacks = 0; attacks <= 3; ++attacks) {
      const Attack worst = robust_value(instance, plan, attacks);
      EXPECT_NEAR(worst.value, naive_robust_value(instance, plan, attacks), 1e-9) << trial << " " << attacks;
      EXPECT_NEAR(worst.value, recount(instance, plan, worst.robots), 1e-9);
      EXPECT_LE(static_cast<int>(worst.robots.size()), attacks);
      EXPECT_TRUE(std::is_sorted(worst.robots.begin(), worst.robots.end()));
    }
  }
}

TEST(RobustValue, TheGreedyAttackIsAnUpperBoundItsRemovalSetAttains) {
  std::mt19937_64 rng(2102);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 2, M = 1 + trial % 5, N = n * M + trial % 5;
    const Instance instance = test::random_test_instance(rng, N, M, n);
    const Assignment plan = random_plan(rng, instance);
    for (int attacks = 0; attacks <= 4; ++attacks) {
      const Attack greedy_worst = greedy_attack(instance, plan, attacks);
      const Attack worst = robust_value(instance, plan, attacks);
      EXPECT_GE(greedy_worst.value, worst.value - 1e-12) << trial << " " << attacks;
      EXPECT_LE(greedy_worst.value, plan_value(instance, plan) + 1e-12);
      EXPECT_NEAR(greedy_worst.value, recount(instance, plan, greedy_worst.robots), 1e-9);
      if (attacks == 1) {
        EXPECT_EQ(greedy_worst.value, worst.value);  // one removal: greedy tries them all
      }
    }
  }
}

TEST(RobustValue, RemovingEveryPlannedRobotLeavesNothing) {
  std::mt19937_64 rng(2103);
  const Instance instance = test::random_test_instance(rng, 4, 2, 2);
  const Assignment plan = greedy(build_quality_table(instance));
  const Attack worst = robust_value(instance, plan, 9);
  EXPECT_EQ(worst.value, 0.0);
  EXPECT_EQ(worst.robots, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(greedy_attack(instance, plan, 9).value, 0.0);
  EXPECT_NEAR(robust_value(instance, plan, 0).value, plan.value, 1e-12);
}

TEST(RobustValue, RefusesMoreRemovalSetsThanTheLimitAndNegativeAttacks) {
  std::mt19937_64 rng(2104);
  const Instance instance = test::random_test_instance(rng, 12, 6, 2);
  const Assignment plan = greedy(build_quality_table(instance));
  try {
    robust_value(instance, plan, 3, 100);
    FAIL() << "expected a refusal";
  } catch (const LimitExceeded& e) {
    EXPECT_EQ(e.kind(), Limit::assignments);
    EXPECT_EQ(e.needed(), 220.0);  // C(12, 3)
    EXPECT_EQ(std::string(e.what()), "robust value: 220 sets of 3 among the plan's 12 robots, above the limit of 100");
  }
  const Robustness bound = evaluate_robustness(instance, plan, 3, 100);
  EXPECT_FALSE(bound.attack_exact);
  EXPECT_EQ(bound.robust_value, greedy_attack(instance, plan, 3).value);
  const Robustness exact = evaluate_robustness(instance, plan, 3);
  EXPECT_TRUE(exact.attack_exact);
  EXPECT_EQ(exact.robust_value, robust_value(instance, plan, 3).value);
  EXPECT_NEAR(exact.value_no_failure, plan.value, 1e-12);
  EXPECT_THROW(robust_value(instance, plan, -1), InvalidInput);
  EXPECT_THROW(greedy_attack(instance, plan, -1), InvalidInput);
}

}  // namespace
}  // namespace mrtt
