#include "mrtt/assign/greedy.hpp"

#include <gtest/gtest.h>
#include "mrtt/quality/sparse_quality_table.hpp"

#include "test_support.hpp"

namespace mrtt {
namespace {

/// The paper's Algorithm 1/2 as written: every round scans all cells of free teams and targets.
std::vector<int> round_by_round_greedy(const QualityTable& table) {
  std::vector<int> team_of_target(static_cast<std::size_t>(table.num_targets), -1);
  std::vector<bool> used(static_cast<std::size_t>(table.num_robots), false);
  while (true) {
    int best_team = -1, best_target = -1;
    for (int t = 0; t < table.num_teams(); ++t) {
      const auto team = table.team(t);
      if (std::any_of(team.begin(), team.end(), [&](int r) { return used[static_cast<std::size_t>(r)]; })) continue;
      for (int j = 0; j < table.num_targets; ++j)
        if (team_of_target[static_cast<std::size_t>(j)] < 0 &&
            (best_team < 0 || table.weight(t, j) > table.weight(best_team, best_target))) {
          best_team = t;
          best_target = j;
        }
    }
    if (best_team < 0) return team_of_target;
    team_of_target[static_cast<std::size_t>(best_target)] = best_team;
    for (int r : table.team(best_team)) used[static_cast<std::size_t>(r)] = true;
  }
}

void expect_feasible(const Assignment& a, const QualityTable& table) {
  std::vector<int> robot_count(static_cast<std::size_t>(table.num_robots), 0);
  double sum = 0;
  for (const TeamAssignment& t : a.teams) {
    EXPECT_EQ(static_cast<int>(t.robots.size()), table.team_size);
    for (int r : t.robots) ++robot_count[static_cast<std::size_t>(r)];
    sum += t.quality;
  }
  for (int c : robot_count) EXPECT_LE(c, 1);
  EXPECT_EQ(static_cast<int>(a.teams.size()), covered_target_count(table.num_robots, table.num_targets, table.team_size));
  EXPECT_EQ(a.teams.size() + a.uncovered_targets.size(), static_cast<std::size_t>(table.num_targets));
  EXPECT_EQ(a.idle_robots.size() + a.teams.size() * static_cast<std::size_t>(table.team_size),
            static_cast<std::size_t>(table.num_robots));
  EXPECT_NEAR(a.value, sum, 1e-12);
}

TEST(Greedy, WithinItsApproximationBoundOfTheOptimum) {
  std::mt19937_64 rng(21);
  int trials = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % (n == 3 ? 2 : 3));
    const int N = std::max(n, n * M - 1 + static_cast<int>(rng() % 3));  // fewer, as many, or more robots than n·M
    const Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>(trial % 3));
    const QualityTable table = build_quality_table(instance);
    const Assignment a = greedy(table);
    expect_feasible(a, table);
    const double optimum = test::brute_force_optimum(table);
    EXPECT_LE(a.value, optimum + 1e-12);
    EXPECT_GE(a.value, optimum / (n + 1) - 1e-12) << "trial " << trial;
    for (const TeamAssignment& t : a.teams)  // each team's quality is the direct formula's
      EXPECT_NEAR(t.quality, team_quality(instance, t.target, t.robots, t.actions), 1e-9 * std::max(1.0, t.quality));
    ++trials;
  }
  EXPECT_EQ(trials, 300);
}

TEST(Greedy, SameChoicesAsThePapersRoundByRoundAlgorithm) {
  std::mt19937_64 rng(22);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = test::random_test_instance(rng, n * 3 + trial % 4, 3, n);
    const QualityTable table = build_quality_table(instance);
    const Assignment a = greedy(table);
    const std::vector<int> expected = round_by_round_greedy(table);
    std::vector<int> got(static_cast<std::size_t>(table.num_targets), -1);
    for (const TeamAssignment& t : a.teams)
      for (int k = 0; k < table.num_teams(); ++k)
        if (std::equal(t.robots.begin(), t.robots.end(), table.team(k).begin())) got[static_cast<std::size_t>(t.target)] = k;
    EXPECT_EQ(got, expected) << "trial " << trial;
  }
}

/// A table of single robots (team t = robot t) with w(t, j) = quality[t · M + j].
QualityTable single_robot_table(int robots, int targets, std::vector<double> quality) {
  QualityTable table;
  table.team_size = 1;
  table.num_robots = robots;
  table.num_targets = targets;
  for (int r = 0; r < robots; ++r) table.members.push_back(r);
  table.quality = std::move(quality);
  table.best_actions.assign(table.quality.size(), 0);
  return table;
}

/// The robot each target got, -1 when uncovered.
std::vector<int> robot_of_target(const Assignment& a, int targets) {
  std::vector<int> robot(static_cast<std::size_t>(targets), -1);
  for (const TeamAssignment& t : a.teams) robot[static_cast<std::size_t>(t.target)] = t.robots.front();
  return robot;
}

TEST(Greedy, TiesGoToTheLowerTeamThenTarget) {
  // Within a target: (2, 0) is largest; of the equal cells left for target 1, robot 0's is first.
  const Assignment within = greedy(single_robot_table(3, 2, {1.0, 1.0, 1.0, 1.0, 2.0, 0.5}));
  EXPECT_EQ(robot_of_target(within, 2), (std::vector{2, 0}));
  EXPECT_EQ(within.idle_robots, std::vector{1});
  EXPECT_DOUBLE_EQ(within.value, 3.0);

  // Between targets, same team: robot 0 is worth 2 to both; the lower target takes it.
  EXPECT_EQ(robot_of_target(greedy(single_robot_table(2, 2, {2.0, 2.0, 1.0, 1.0})), 2), (std::vector{0, 1}));

  // Between targets, different teams: (0, 1) and (1, 0) tie at 3; the lower team comes first,
  // so target 1 takes robot 0, and target 0 then robot 1 (its tie with robot 2 again by team).
  // Target first would give target 0 robot 1 and target 1 robot 2.
  EXPECT_EQ(robot_of_target(greedy(single_robot_table(3, 2, {1.0, 3.0, 3.0, 1.0, 3.0, 3.0})), 2),
            (std::vector{1, 0}));
}

TEST(Greedy, FewerRobotsThanTeamsLeavesTargetsUncovered) {
  std::mt19937_64 rng(23);
  const Instance instance = test::random_test_instance(rng, 5, 4, 2);
  const QualityTable table = build_quality_table(instance);
  const Assignment a = greedy(table);
  EXPECT_EQ(a.teams.size(), 2u);
  EXPECT_EQ(a.uncovered_targets.size(), 2u);
  EXPECT_EQ(a.idle_robots.size(), 1u);
}

TEST(SparseGreedy, EqualsTheDenseGreedy) {
  std::mt19937_64 rng(11);
  int differing_teams = 0;
  for (int trial = 0; trial < 360; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = test::limited_instance(rng, n + trial % 8, 1 + trial % 5, n, test::reach_ranges[trial % 6]);
    const QualityTable dense = build_quality_table(instance);
    const Assignment expected = greedy(dense), sparse = greedy(build_sparse_quality_table(instance));
    EXPECT_EQ(sparse.value, expected.value) << "trial " << trial;
    EXPECT_EQ(sparse.table_kind, TableKind::sparse);
    test::expect_feasible_on_dense(sparse, instance, dense);
    differing_teams += test::teams_of(sparse) != test::teams_of(expected);
  }
  EXPECT_EQ(differing_teams, 0);
}

}  // namespace
}  // namespace mrtt
