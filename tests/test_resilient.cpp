#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mrtt/assign/greedy.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// Greedy's primary teams, and every idle robot a backup of a random covered target with a
/// random action.
ResilientPlan random_plan(std::mt19937_64& rng, const Instance& instance) {
  ResilientPlan plan{greedy(build_quality_table(instance))};
  if (plan.assignment.teams.empty()) return plan;
  for (int robot : plan.assignment.idle_robots) {
    const int team = std::uniform_int_distribution<int>(0, static_cast<int>(plan.assignment.teams.size()) - 1)(rng);
    const int actions = static_cast<int>(robot_actions(instance, robot).size());
    plan.backups.push_back({plan.assignment.teams[static_cast<std::size_t>(team)].target, robot,
                            std::uniform_int_distribution<int>(0, actions - 1)(rng)});
  }
  plan.assignment.idle_robots.clear();
  return plan;
}

using QualityOf = double (*)(const Instance&, int, std::span<const int>, std::span<const int>);

/// Σ_j q(S_j \ removed, j) by `quality` (team_quality) on each target's surviving robots.
double recount(const Instance& instance, const ResilientPlan& plan, const std::vector<int>& removed,
               QualityOf quality = team_quality) {
  const auto gone = [&](int r) { return std::find(removed.begin(), removed.end(), r) != removed.end(); };
  std::vector<std::vector<int>> robots(instance.targets.size()), actions(instance.targets.size());
  const auto add = [&](int j, int r, int a) {
    if (gone(r)) return;
    robots[static_cast<std::size_t>(j)].push_back(r);
    actions[static_cast<std::size_t>(j)].push_back(a);
  };
  for (const TeamAssignment& team : plan.assignment.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k) add(team.target, team.robots[k], team.actions[k]);
  for (const Backup& b : plan.backups) add(b.target, b.robot, b.action);
  double value = 0.0;
  for (std::size_t j = 0; j < robots.size(); ++j)
    value += robots[j].empty() ? 0.0 : quality(instance, static_cast<int>(j), robots[j], actions[j]);
  return value;
}

/// The naive worst case: every set of at most α robots of the whole fleet.
double naive_robust_value(const Instance& instance, const ResilientPlan& plan, int attacks,
                          QualityOf quality = team_quality) {
  const int N = static_cast<int>(instance.robots.size());
  double worst = recount(instance, plan, {}, quality);
  for (int mask = 0; mask < (1 << N); ++mask) {
    if (std::popcount(static_cast<unsigned>(mask)) > attacks) continue;
    std::vector<int> removed;
    for (int r = 0; r < N; ++r)
      if (mask >> r & 1) removed.push_back(r);
    worst = std::min(worst, recount(instance, plan, removed, quality));
  }
  return worst;
}

TEST(RobustValue, MatchesANaiveRecountOverEveryRemovalSet) {
  std::mt19937_64 rng(2101);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial % 3, M = 1 + trial % 4, N = std::min(10, n * M + trial % 4);
    const Instance instance = test::random_test_instance(rng, std::max(N, n), M, n,
                                                         trial % 2 ? Metric::logdet : Metric::trace);
    const ResilientPlan plan = random_plan(rng, instance);
    for (int attacks = 0; attacks <= 3; ++attacks) {
      const Attack worst = robust_value(instance, plan, attacks);
      EXPECT_NEAR(worst.value, naive_robust_value(instance, plan, attacks), 1e-9) << trial << " " << attacks;
      EXPECT_NEAR(worst.value, recount(instance, plan, worst.robots), 1e-9);
      EXPECT_LE(static_cast<int>(worst.robots.size()), attacks);
      EXPECT_TRUE(std::is_sorted(worst.robots.begin(), worst.robots.end()));
    }
  }
}

TEST(RobustValue, WithDetectionProbabilitiesMatchesTheDirectFormulaOverEveryRemovalSet) {
  std::mt19937_64 rng(2111);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 1 + trial % 3, M = 1 + trial % 4, N = std::min(9, n * M + trial % 4);
    Instance instance = test::random_test_instance(rng, std::max(N, n), M, n, static_cast<Metric>(trial % 3));
    if (trial % 2) test::add_random_sensing_limits(rng, instance);
    test::add_random_detection(rng, instance);
    const ResilientPlan plan = random_plan(rng, instance);
    for (int attacks = 0; attacks <= 2; ++attacks)
      EXPECT_NEAR(robust_value(instance, plan, attacks).value,
                  naive_robust_value(instance, plan, attacks, test::direct_expected_quality), 1e-9)
          << trial << " " << attacks;
  }
}

TEST(RobustValue, TheGreedyAttackIsAnUpperBoundItsRemovalSetAttains) {
  std::mt19937_64 rng(2102);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 2, M = 1 + trial % 5, N = n * M + trial % 5;
    const Instance instance = test::random_test_instance(rng, N, M, n);
    const ResilientPlan plan = random_plan(rng, instance);
    for (int attacks = 0; attacks <= 4; ++attacks) {
      const Attack greedy_worst = greedy_attack(instance, plan, attacks);
      const Attack worst = robust_value(instance, plan, attacks);
      EXPECT_GE(greedy_worst.value, worst.value - 1e-12) << trial << " " << attacks;
      EXPECT_LE(greedy_worst.value, robust_value(instance, plan, 0).value + 1e-12);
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
  const ResilientPlan plan{greedy(build_quality_table(instance))};
  const Attack worst = robust_value(instance, plan, 9);
  EXPECT_EQ(worst.value, 0.0);
  EXPECT_EQ(worst.robots, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(greedy_attack(instance, plan, 9).value, 0.0);
  EXPECT_NEAR(robust_value(instance, plan, 0).value, plan.assignment.value, 1e-12);
}

TEST(RobustValue, RefusesMoreRemovalSetsThanTheLimitAndNegativeAttacks) {
  std::mt19937_64 rng(2104);
  const Instance instance = test::random_test_instance(rng, 12, 6, 2);
  const ResilientPlan plan{greedy(build_quality_table(instance))};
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
  const Robustness exact = evaluate_robustness(instance, plan, 3);
  EXPECT_TRUE(exact.attack_exact);
  EXPECT_NEAR(exact.robust_value, naive_robust_value(instance, plan, 3), 1e-9);
  EXPECT_GE(bound.robust_value, exact.robust_value);  // the greedy attack is an upper bound
  EXPECT_NEAR(exact.value_no_failure, plan.assignment.value, 1e-12);
  EXPECT_THROW(robust_value(instance, plan, -1), InvalidInput);
  EXPECT_THROW(greedy_attack(instance, plan, -1), InvalidInput);
}

using Planner = std::function<ResilientPlan(const Instance&, const QualityTable&, int)>;

/// The four resilient algorithms by name.
std::vector<std::pair<std::string, Planner>> resilient_planners() {
  return {{"resilient-greedy", [](const Instance& instance, const QualityTable& table, int attacks) { return resilient_greedy(instance, table, attacks); }},
          {"backup-greedy", [](const Instance& instance, const QualityTable& table, int attacks) { return backup_greedy(instance, table, attacks); }},
          {"robust-local-search",
           [](const Instance& instance, const QualityTable& table, int attacks) { return robust_local_search(instance, table, attacks); }},
          {"robust-optimal", [](const Instance& instance, const QualityTable&, int attacks) { return robust_optimal(instance, attacks); }}};
}

/// Each robot in at most one team (primary or backup), primary teams of n distinct increasing
/// robots, min(M, ⌊N/n⌋) targets covered (at most that many with sensing limits), backups only
/// on covered targets, the rest idle.
void expect_feasible(const Instance& instance, const ResilientPlan& plan, const std::string& name, bool all_in_reach = true) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size()), n = instance.team_size;
  std::vector<int> uses(static_cast<std::size_t>(N), 0);
  std::vector<bool> covered(static_cast<std::size_t>(M), false);
  for (const TeamAssignment& team : plan.assignment.teams) {
    EXPECT_EQ(static_cast<int>(team.robots.size()), n) << name;
    EXPECT_TRUE(std::is_sorted(team.robots.begin(), team.robots.end())) << name;
    EXPECT_FALSE(covered[static_cast<std::size_t>(team.target)]) << name;
    covered[static_cast<std::size_t>(team.target)] = true;
    for (std::size_t k = 0; k < team.robots.size(); ++k) {
      ++uses[static_cast<std::size_t>(team.robots[k])];
      EXPECT_LT(team.actions[k], static_cast<int>(robot_actions(instance, team.robots[k]).size())) << name;
    }
  }
  if (all_in_reach)
    EXPECT_EQ(static_cast<int>(plan.assignment.teams.size()), covered_target_count(N, M, n)) << name;
  else
    EXPECT_LE(static_cast<int>(plan.assignment.teams.size()), covered_target_count(N, M, n)) << name;
  for (const Backup& b : plan.backups) {
    EXPECT_TRUE(covered[static_cast<std::size_t>(b.target)]) << name;
    EXPECT_LT(b.action, static_cast<int>(robot_actions(instance, b.robot).size())) << name;
    ++uses[static_cast<std::size_t>(b.robot)];
  }
  for (int r : plan.assignment.idle_robots) ++uses[static_cast<std::size_t>(r)];
  for (int r = 0; r < N; ++r) EXPECT_EQ(uses[static_cast<std::size_t>(r)], 1) << name << " robot " << r;
  EXPECT_NEAR(plan.assignment.value, robust_value(instance, plan, 0).value, 1e-9) << name;
}

TEST(ResilientAlgorithms, EveryPlanIsFeasibleAndRobustOptimalIsBestOnSmallInstances) {
  std::mt19937_64 rng(2105);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 1 + trial % 2, M = 1 + (trial / 2) % 2, N = std::min(6, n * M + 1 + trial % 3);
    const Instance instance = trial % 3 == 0 ? random_instance({.robots = N, .targets = M, .team_size = n, .seed = static_cast<std::uint64_t>(trial)})
                                             : test::random_test_instance(rng, N, M, n);
    const QualityTable table = build_quality_table(instance);
    for (int attacks = 0; attacks <= 3; ++attacks) {
      const double optimum = robust_value(instance, robust_optimal(instance, attacks), attacks).value;
      const double baseline = robust_value(instance, {greedy(table)}, attacks).value;
      EXPECT_GE(optimum, baseline - 1e-9) << trial << " " << attacks;
      for (const auto& [name, plan_for] : resilient_planners()) {
        const ResilientPlan plan = plan_for(instance, table, attacks);
        EXPECT_EQ(to_string(plan.assignment.algorithm), name);
        expect_feasible(instance, plan, name);
        EXPECT_GE(optimum, robust_value(instance, plan, attacks).value - 1e-9) << name << " " << trial << " " << attacks;
      }
      const double searched = robust_value(instance, robust_local_search(instance, table, attacks), attacks).value;
      EXPECT_GE(searched, robust_value(instance, resilient_greedy(instance, table, attacks), attacks).value - 1e-9);
      EXPECT_GE(searched, robust_value(instance, backup_greedy(instance, table, attacks), attacks).value - 1e-9);
    }
  }
}

// DESIGN.md §7 for the resilient algorithms (issue 30, item 8): they formed teams of quality 0
// on targets nobody reaches and kept robots that sense nothing as backups, so none went looking.
TEST(ResilientAlgorithms, WithSensingLimitsNoTeamHasQualityZeroAndEveryBackupSensesItsTarget) {
  std::mt19937_64 rng(2107);
  int uncovered = 0, idle = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 1 + trial % 2, M = 1 + (trial / 2) % 3, N = std::min(5, n * M + 1 + trial % 3);
    Instance instance = test::random_test_instance(rng, N, M, n);
    test::add_random_sensing_limits(rng, instance);
    instance.actions = action_grid(std::vector{0.0, 1.5}, std::vector{0.0, 0.7, -0.7});
    for (RobotSpec& robot : instance.robots) robot.actions.clear();
    const QualityTable table = build_quality_table(instance);
    for (int attacks = 0; attacks <= 2; ++attacks)
      for (const auto& [name, plan_for] : resilient_planners()) {
        const ResilientPlan plan = plan_for(instance, table, attacks);
        const std::string where = name + " trial " + std::to_string(trial) + " attacks " + std::to_string(attacks);
        expect_feasible(instance, plan, where, false);
        // Quality > 0 means information > 0 here: the update's round-off leaves ~1e-16 without any.
        const auto informed = [&](int j, const std::vector<int>& robots, const std::vector<int>& actions) {
          Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
          for (std::size_t k = 0; k < robots.size(); ++k) information += action_information(instance, robots[k], actions[k], j);
          return !information.isZero(0.0);
        };
        for (const TeamAssignment& team : plan.assignment.teams) {
          std::vector<int> robots = team.robots, actions = team.actions;
          for (const Backup& b : plan.backups)
            if (b.target == team.target) robots.push_back(b.robot), actions.push_back(b.action);
          EXPECT_TRUE(informed(team.target, robots, actions)) << where << " target " << team.target;
        }
        for (const Backup& b : plan.backups)
          EXPECT_TRUE(informed(b.target, {b.robot}, {b.action})) << where << " backup robot " << b.robot;
        // With n = 1 a robot left idle that reaches an uncovered target would cover one more.
        if (name == "robust-optimal" && n == 1) {
          for (int j : plan.assignment.uncovered_targets)
            for (int r : plan.assignment.idle_robots) EXPECT_FALSE(in_reach(instance, r, j)) << where << " robot " << r << " target " << j;
        }
        uncovered += static_cast<int>(plan.assignment.uncovered_targets.size());
        idle += static_cast<int>(plan.assignment.idle_robots.size());
      }
  }
  EXPECT_GT(uncovered, 0);  // the limits left targets out of reach: the test saw the rule apply
  EXPECT_GT(idle, 0);
}

TEST(ResilientAlgorithms, ATargetNobodyReachesIsUncoveredWithItsReasonAndItsRobotsBackUpTheOther) {
  // Five range sensors 1 m around target 0; target 1 is 50 m away, beyond their 3 m.
  Instance instance = random_instance({.robots = 5, .targets = 2, .team_size = 2, .sensors = {SensorKind::range}, .seed = 3});
  instance.targets[0].mean = {5.0, 5.0};
  instance.targets[1].mean = {55.0, 5.0};
  for (int r = 0; r < 5; ++r) {
    const double angle = 2 * std::numbers::pi * r / 5;
    instance.robots[static_cast<std::size_t>(r)].pose = {5.0 + std::cos(angle), 5.0 + std::sin(angle), 0.0};
  }
  instance.sensing.max_range = 3.0;
  for (const Algorithm algorithm : {Algorithm::resilient_greedy, Algorithm::backup_greedy, Algorithm::robust_local_search,
                                    Algorithm::robust_optimal}) {
    const SolveResult plan = solve(instance, {.algorithm = algorithm, .attacks = 2});
    const std::string name(to_string(algorithm));
    ASSERT_EQ(plan.assignment.teams.size(), 1u) << name;
    EXPECT_EQ(plan.assignment.teams[0].target, 0) << name;
    EXPECT_EQ(plan.assignment.uncovered_targets, std::vector{1}) << name;
    EXPECT_EQ(plan.assignment.uncovered_reasons, (std::map<int, UncoveredReason>{{1, UncoveredReason::nothing_in_reach}})) << name;
    EXPECT_EQ(plan.backups.size(), 3u) << name;  // the other three back up target 0, none is wasted on target 1
    EXPECT_TRUE(plan.assignment.idle_robots.empty()) << name;
    ASSERT_TRUE(plan.robustness) << name;
    EXPECT_GT(plan.robustness->robust_value, 0.0) << name;  // two failures leave three robots on target 0
  }
}

TEST(ResilientAlgorithms, NoTargetsGiveAnEmptyPlan) {
  // robust-optimal lowered its goal until it found a non-empty plan: with M = 0, for ever.
  const Instance instance = random_instance({.robots = 4, .targets = 0, .team_size = 2, .seed = 5});
  for (const Algorithm algorithm : {Algorithm::resilient_greedy, Algorithm::backup_greedy, Algorithm::robust_local_search,
                                    Algorithm::robust_optimal}) {
    const SolveResult plan = solve(instance, {.algorithm = algorithm, .attacks = 1});
    const std::string name(to_string(algorithm));
    EXPECT_TRUE(plan.assignment.teams.empty()) << name;
    EXPECT_TRUE(plan.backups.empty()) << name;
    EXPECT_EQ(plan.assignment.value, 0.0) << name;
    EXPECT_EQ(plan.assignment.idle_robots.size(), 4u) << name;
  }
}

/// Every plan of a tiny n = 1 instance (each robot idle or on a target, with any action) whose
/// covered targets number min(M, N).
double brute_force_robust_optimum(const Instance& instance, int attacks) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  std::vector<int> choice(static_cast<std::size_t>(N), 0);  // 0: idle, else 1 + target·|A| + action
  const auto options = [&](int r) { return 1 + M * static_cast<int>(robot_actions(instance, r).size()); };
  double best = -1.0;
  while (true) {
    std::vector<std::vector<std::pair<int, int>>> members(static_cast<std::size_t>(M));
    for (int r = 0; r < N; ++r)
      if (choice[static_cast<std::size_t>(r)] > 0) {
        const int c = choice[static_cast<std::size_t>(r)] - 1, A = static_cast<int>(robot_actions(instance, r).size());
        members[static_cast<std::size_t>(c / A)].push_back({r, c % A});
      }
    const int covered = static_cast<int>(std::count_if(members.begin(), members.end(), [](const auto& m) { return !m.empty(); }));
    if (covered == std::min(M, N)) {
      ResilientPlan plan;
      for (int j = 0; j < M; ++j) {
        if (members[static_cast<std::size_t>(j)].empty()) continue;
        const auto [r, a] = members[static_cast<std::size_t>(j)].front();
        plan.assignment.teams.push_back({j, {r}, {a}, 0.0});
        for (std::size_t k = 1; k < members[static_cast<std::size_t>(j)].size(); ++k)
          plan.backups.push_back({j, members[static_cast<std::size_t>(j)][k].first, members[static_cast<std::size_t>(j)][k].second});
      }
      best = std::max(best, robust_value(instance, plan, attacks).value);
    }
    int r = 0;
    while (r < N && ++choice[static_cast<std::size_t>(r)] == options(r)) choice[static_cast<std::size_t>(r++)] = 0;
    if (r == N) return best;
  }
}

TEST(ResilientAlgorithms, RobustOptimalMatchesABruteForceOverEveryPlan) {
  std::mt19937_64 rng(2106);
  for (int trial = 0; trial < 6; ++trial) {
    Instance instance = test::random_test_instance(rng, 4, 1 + trial % 2, 1);
    instance.actions = action_grid(std::vector{0.0, 1.5}, std::vector{0.0, 0.7});
    for (RobotSpec& robot : instance.robots) robot.actions.clear();
    for (int attacks = 0; attacks <= 2; ++attacks)
      EXPECT_NEAR(robust_value(instance, robust_optimal(instance, attacks), attacks).value,
                  brute_force_robust_optimum(instance, attacks), 1e-9) << trial << " " << attacks;
  }
}

TEST(ResilientAlgorithms, WithoutAttacksTheGreedyVariantsKeepGreedysTeamsAndAddBackups) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const int n = 1 + static_cast<int>(seed % 2), M = 2 + static_cast<int>(seed % 3);
    const Instance instance = random_instance({.robots = n * M + 2, .targets = M, .team_size = n, .seed = seed});
    const QualityTable table = build_quality_table(instance);
    const Assignment baseline = greedy(table);
    for (const ResilientPlan& plan : {resilient_greedy(instance, table, 0), backup_greedy(instance, table, 0)}) {
      ASSERT_EQ(plan.assignment.teams.size(), baseline.teams.size());
      for (std::size_t k = 0; k < plan.assignment.teams.size(); ++k) {
        EXPECT_EQ(plan.assignment.teams[k].target, baseline.teams[k].target);
        EXPECT_EQ(plan.assignment.teams[k].robots, baseline.teams[k].robots);
        EXPECT_EQ(plan.assignment.teams[k].actions, baseline.teams[k].actions);
      }
      EXPECT_EQ(plan.backups.size(), 2u);
      EXPECT_TRUE(plan.assignment.idle_robots.empty());
      EXPECT_GT(plan.assignment.value, baseline.value);  // backups only add information
    }
  }
}

TEST(ResilientAlgorithms, TheBaitsAreTheRobotsOfBestSingleQuality) {
  const Instance instance = random_instance({.robots = 8, .targets = 3, .team_size = 2, .seed = 4});
  const ResilientPlan plan = resilient_greedy(instance, build_quality_table(instance), 2);
  std::vector<std::pair<double, int>> alone;
  for (int r = 0; r < 8; ++r) {
    double best = 0.0;
    for (int j = 0; j < 3; ++j)
      for (int a = 0; a < 9; ++a) best = std::max(best, team_quality(instance, j, std::vector{r}, std::vector{a}));
    alone.push_back({-best, r});
  }
  std::sort(alone.begin(), alone.end());
  for (const TeamAssignment& team : plan.assignment.teams)
    for (int r : team.robots) EXPECT_TRUE(r != alone[0].second && r != alone[1].second) << "bait " << r << " in a primary team";
}

// Issue 30: the exact attack's default limit was the exhaustive search's 10⁹ sets, and C(40, 10)
// = 8.5·10⁸ of them took 110 s. By default it is exact up to 10⁶ sets and says when it is not.
TEST(RobustValue, TheDefaultAttackIsExactUpToAMillionSetsAndSaysWhenItIsNot) {
  const Instance instance = random_instance({.robots = 50, .targets = 50, .team_size = 1, .seed = 4});
  const Robustness bound = *solve(instance, {.attacks = 5}).robustness;  // C(50, 5) = 2.1·10⁶ sets
  EXPECT_FALSE(bound.attack_exact);
  const Robustness exact = *solve(instance, {.attacks = 5, .max_removal_sets = 1e7}).robustness;
  EXPECT_TRUE(exact.attack_exact);
  EXPECT_GE(bound.robust_value, exact.robust_value);  // the greedy attack bounds it from above
  EXPECT_TRUE(solve(instance, {.attacks = 3}).robustness->attack_exact);  // C(50, 3) = 19 600
}

/// backup_greedy's count by its definition: each of the `spares` backups added tries every
/// (spare left, covered target, action) on a plan one member larger, built (its members and
/// the covered targets) and attacked greedily (α · members trials).
double backup_greedy_count(int members, int spares, int covered, int actions, int attacks) {
  double count = 0.0;
  for (int left = spares; left >= 1; --left) {
    const double size = members + (spares - left) + 1;
    count += left * covered * actions * (size + covered + std::min<double>(attacks, size) * size);
  }
  return count;
}

// Issue 30: with 10⁵ robots, 50 targets and α = 1 every resilient algorithm ran past 120 s
// (100 robots took 44 s); they count their evaluations first and refuse above the limit.
TEST(ResilientAlgorithms, TheGreedyVariantsRefuseAboveTheirEvaluations) {
  const Instance large = random_instance({.robots = 100, .targets = 50, .team_size = 1, .seed = 4});
  for (const Algorithm algorithm : {Algorithm::backup_greedy, Algorithm::resilient_greedy, Algorithm::robust_local_search}) {
    try {
      solve(large, {.algorithm = algorithm, .attacks = 1});
      ADD_FAILURE() << to_string(algorithm) << " ran";
    } catch (const LimitExceeded& e) {
      EXPECT_EQ(e.kind(), Limit::evaluations);
      EXPECT_EQ(e.limit(), 1e7);
      EXPECT_GT(e.needed(), 1e8) << to_string(algorithm);
      if (algorithm == Algorithm::backup_greedy) {
        EXPECT_DOUBLE_EQ(e.needed(), backup_greedy_count(50, 50, 50, 9, 1));
      }
    }
  }
  const Instance small = random_instance({.robots = 10, .targets = 3, .team_size = 2, .seed = 4});
  const QualityTable table = build_quality_table(small);
  const double count = backup_greedy_count(6, 4, 3, 9, 2);
  try {
    backup_greedy(small, table, 2, {.max_evaluations = count * (1 - 1e-9)});
    ADD_FAILURE() << "backup-greedy ran above its count";
  } catch (const LimitExceeded& e) {
    EXPECT_DOUBLE_EQ(e.needed(), count);
    EXPECT_EQ(std::string(e.what()).rfind("backup-greedy: about ", 0), 0u) << e.what();
  }
  const auto robots = [](const ResilientPlan& plan) {
    std::vector<int> backups;
    for (const Backup& b : plan.backups) backups.push_back(b.robot);
    return backups;
  };
  EXPECT_EQ(robots(backup_greedy(small, table, 2, {.max_evaluations = count})), robots(backup_greedy(small, table, 2)));
}

TEST(ResilientAlgorithms, RobustOptimalRefusesLargeInstances) {
  const Instance instance = random_instance({.robots = 12, .targets = 5, .team_size = 2, .seed = 1});
  // n = 1, one target, 3 robots of 9 actions: Σ_s C(3, s) (2·9)^s over member sets of 1 to 3.
  EXPECT_EQ(count_robust_evaluations(random_instance({.robots = 3, .targets = 1, .team_size = 1})), 3 * 18 + 3 * 324 + 5832);
  EXPECT_NEAR(count_robust_evaluations(instance), 2.66e8, 0.01e8);
  try {
    robust_optimal(instance, 1, {.max_evaluations = 1e8});
    FAIL() << "expected a refusal";
  } catch (const LimitExceeded& e) {
    EXPECT_EQ(e.kind(), Limit::evaluations);
    EXPECT_EQ(std::string(e.what()), "robust-optimal: 2.66e+08 evaluations, above the limit of 1e+08");
  }
  EXPECT_THROW(robust_optimal(instance, -1), InvalidInput);
}

}  // namespace
}  // namespace mrtt
