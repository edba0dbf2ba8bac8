#include "mrtt/assign/bounds.hpp"

#include <gtest/gtest.h>

#include "mrtt/assign/lsap.hpp"
#include "mrtt/assign/optimal.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/assign/sparse_lsap.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

using QualityOf = double (*)(const Instance&, int, std::span<const int>, std::span<const int>);

/// The relaxed-Hungarian bound as the paper states it: every (team, joint action) is a row, of
/// qualities `quality`.
double relaxed_hungarian_by_full_matrix(const Instance& instance, QualityOf quality = team_quality) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const int n = instance.team_size;
  const std::vector<int> members = enumerate_teams(N, n);
  std::vector<double> weight;
  int rows = 0;
  for (std::size_t t = 0; t < members.size() / static_cast<std::size_t>(n); ++t) {
    const std::span<const int> team(members.data() + t * static_cast<std::size_t>(n), static_cast<std::size_t>(n));
    std::vector<int> actions(static_cast<std::size_t>(n), 0);
    while (true) {
      for (int j = 0; j < M; ++j) weight.push_back(quality(instance, j, team, actions));
      ++rows;
      std::size_t k = actions.size();
      while (k > 0 && ++actions[k - 1] == static_cast<int>(robot_actions(instance, team[k - 1]).size())) actions[--k] = 0;
      if (k == 0) break;
    }
  }
  return solve_linear_assignment(weight, rows, M, Sense::maximize).total;
}

TEST(Bounds, RelaxedHungarianEqualsTheFullRowMatrix) {
  std::mt19937_64 rng(61);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % 3);
    const Instance instance = test::random_test_instance(rng, n * M + static_cast<int>(rng() % 2), M, n,
                                                         static_cast<Metric>(trial % 3));
    const double expected = relaxed_hungarian_by_full_matrix(instance);
    for (int threads : {1, 2}) {
      const Assignment bound = relaxed_hungarian(instance, threads);
      EXPECT_EQ(bound.status, AssignmentStatus::upper_bound);
      EXPECT_NEAR(bound.value, expected, 1e-9 * std::max(1.0, expected)) << "trial " << trial;
      EXPECT_EQ(static_cast<int>(bound.teams.size()), M);
    }
  }
}

TEST(Bounds, ExpectedInformationBoundsEqualTheDirectFormulaInEveryInstructionSet) {
  test::for_each_supported_isa([&](VectorIsa isa) {
    std::mt19937_64 rng(64);
    for (int trial = 0; trial < 36; ++trial) {
      const int n = 1 + trial % 3, M = 1 + trial / 3 % 3;
      Instance instance = test::random_test_instance(rng, n * M + trial % 2, M, n, static_cast<Metric>(trial / 9 % 3));
      if (trial % 4 != 0) test::add_random_sensing_limits(rng, instance);
      test::add_random_detection(rng, instance);
      const double expected = relaxed_hungarian_by_full_matrix(instance, test::direct_expected_quality);
      const double tolerance = 1e-9 * std::max(1.0, expected);
      const std::string label = std::string(to_string(isa)) + ", trial " + std::to_string(trial);
      EXPECT_NEAR(relaxed_hungarian(instance).value, expected, tolerance) << label;
      EXPECT_NEAR(relaxed_hungarian(instance, reach_lists(instance)).value, expected, tolerance) << label;
    }
  });
}

TEST(Bounds, BothBoundsAreAtLeastTheOptimum) {
  std::mt19937_64 rng(62);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % 3);
    const int N = std::max(n, n * M + static_cast<int>(rng() % 3) - 1);
    const Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>(trial / 3 % 3));
    const QualityTable table = build_quality_table(instance);
    const double best = optimal(table).value;
    const double tolerance = 1e-9 * std::max(1.0, best);
    EXPECT_GE(relaxed_hungarian(instance).value, best - tolerance) << "trial " << trial;
    const Assignment lp = lp_bound(table);
    EXPECT_EQ(lp.status, AssignmentStatus::upper_bound);
    EXPECT_GE(lp.value, best - tolerance) << "trial " << trial;
    if (n == 1) {  // the assignment polytope is integral
      EXPECT_NEAR(lp.value, best, 1e-7 * std::max(1.0, best));
    }
  }
}

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(SparseBounds, LpBoundEqualsTheDenseLpBound) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 330; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = test::limited_instance(rng, n + trial % 8, 1 + trial % 5, n, test::reach_ranges[trial % 6]);
    const double expected = lp_bound(build_quality_table(instance)).value;
    const Assignment sparse = lp_bound(build_sparse_quality_table(instance));
    EXPECT_EQ(sparse.status, AssignmentStatus::upper_bound);
    EXPECT_NEAR(sparse.value, expected, 1e-7 * (1 + expected)) << "trial " << trial << " n " << n;
  }
}

/// Whether some target has a class (T, a_T) with |T| < n of at least one but fewer than M rows,
/// whose rows the sparse relaxed bound lists one by one: the rows T ∪ X, X out of reach.
bool has_small_class_out_of_reach(const Instance& instance, const ReachLists& reach) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size()), n = instance.team_size;
  for (int j = 0; j < M; ++j) {
    const std::span<const int> in(reach.robots.data() + reach.first[j], static_cast<std::size_t>(reach.first[j + 1] - reach.first[j]));
    std::vector<double> subsets(static_cast<std::size_t>(n) + 1, 0.0);  // Σ over d-subsets X out of reach of Π |A_i|
    subsets[0] = 1.0;
    for (int r = 0; r < N; ++r)
      if (!std::ranges::binary_search(in, r))
        for (int d = n; d >= 1; --d) subsets[static_cast<std::size_t>(d)] += subsets[static_cast<std::size_t>(d - 1)] * static_cast<double>(robot_actions(instance, r).size());
    for (int k = 1; k < n && k <= static_cast<int>(in.size()); ++k)
      if (const double rows = subsets[static_cast<std::size_t>(n - k)]; rows >= 1 && rows < M) return true;
  }
  return false;
}

/// The bound's teams: n distinct robots each, qualities team_quality's doubles, summed in target order.
/// Σ_j of target j's best entry: at least any relaxed bound's value.
double best_rows_sum(const SparseQualityTable& table) {
  double sum = 0.0;
  for (int j = 0; j < table.num_targets; ++j) {
    double best = 0.0;
    for (int e = table.entry_begin[j]; e < table.entry_begin[j + 1]; ++e) best = std::max(best, table.quality[static_cast<std::size_t>(e)]);
    sum += best;
  }
  return sum;
}

void expect_relaxed_teams(const Assignment& bound, const Instance& instance) {
  EXPECT_EQ(bound.status, AssignmentStatus::upper_bound);
  EXPECT_EQ(bound.table_kind, TableKind::sparse);
  double value = 0.0;
  for (const TeamAssignment& t : bound.teams) {
    ASSERT_EQ(static_cast<int>(t.robots.size()), instance.team_size);
    EXPECT_TRUE(std::ranges::is_sorted(t.robots) && std::ranges::adjacent_find(t.robots) == t.robots.end());
    EXPECT_EQ(t.quality, team_quality(instance, t.target, t.robots, t.actions)) << "target " << t.target;
    EXPECT_GT(t.quality, 0.0);
    value += t.quality;
  }
  EXPECT_EQ(bound.value, value);
  EXPECT_EQ(bound.teams.size() + bound.uncovered_targets.size(), instance.targets.size());
}

TEST(SparseBounds, RelaxedHungarianEqualsTheDenseRelaxedHungarian) {
  std::mt19937_64 rng(31);
  int small_classes = 0, teams_out_of_reach = 0;
  for (int trial = 0; trial < 360; ++trial) {
    const int n = 1 + trial % 3;
    // Every fourth: n to n + 2 robots of one or two actions, some in reach: classes out of reach get small.
    const bool tiny = trial % 4 == 3;
    const int targets = tiny ? 4 + static_cast<int>(rng() % 2) : 1 + trial % 5;
    const double range = test::reach_ranges[tiny ? 2 + rng() % 3 : trial % 6];
    Instance instance = test::limited_instance(rng, n + (tiny ? trial / 4 % 3 : trial % 8), targets, n, range);
    if (tiny)
      for (RobotSpec& robot : instance.robots) robot.actions.assign(instance.actions.begin(), instance.actions.begin() + 1 + static_cast<int>(rng() % 2));
    const ReachLists reach = reach_lists(instance);
    small_classes += has_small_class_out_of_reach(instance, reach);
    const double expected = relaxed_hungarian(instance).value;
    const Assignment sparse = relaxed_hungarian(instance, reach, 1 + trial % 2);
    EXPECT_NEAR(sparse.value, expected, 1e-9 * (1 + expected)) << "trial " << trial << " n " << n;
    expect_relaxed_teams(sparse, instance);
    for (const TeamAssignment& t : sparse.teams)
      teams_out_of_reach += std::ranges::any_of(t.robots, [&](int r) { return !in_reach(instance, r, t.target); });
  }
  EXPECT_GE(small_classes, 20);
  EXPECT_GE(teams_out_of_reach, 100);  // free options and small classes' rows
}

TEST(SparseBounds, RelaxedHungarianEqualsTheDenseOneWhereFewRowsPerTargetAreKept) {
  // Many targets, each sharing rows with a few: a target keeps far fewer than M explicit rows.
  for (const int n : {1, 2}) {
    const Instance instance = random_instance({.robots = n == 1 ? 100 : 120, .targets = n == 1 ? 100 : 60, .team_size = n,
                                               .seed = 9, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
    const double expected = relaxed_hungarian(instance).value;
    const Assignment sparse = relaxed_hungarian(instance, reach_lists(instance));
    EXPECT_NEAR(sparse.value, expected, 1e-9 * (1 + expected)) << "n " << n;
    expect_relaxed_teams(sparse, instance);
    ReachLists wrong = reach_lists(instance);
    wrong.first.pop_back();
    EXPECT_THROW(relaxed_hungarian(instance, wrong), InvalidInput);
    wrong = reach_lists(instance);
    wrong.robots.at(0) = static_cast<int>(instance.robots.size());
    EXPECT_THROW(relaxed_hungarian(instance, wrong), InvalidInput);
  }
}

TEST(SparseBounds, RelaxedHungarianAtScale) {
  // n = 1: the matching of targets to every (robot, action) in reach, built directly.
  const Instance singles = random_instance({.robots = 3000, .targets = 3000, .seed = 5,
                                            .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const ReachLists reach = reach_lists(singles);
  SparseBipartite graph{3000, 0, {0}, {}, {}};
  for (int j = 0; j < 3000; ++j) {
    for (int k = reach.first[j]; k < reach.first[j + 1]; ++k)
      for (int a = 0; a < 9; ++a) {
        const int robot = reach.robots[static_cast<std::size_t>(k)];
        const double w = team_quality(singles, j, std::vector{robot}, std::vector{a});
        if (w > 0.0) graph.column.push_back(robot * 9 + a), graph.weight.push_back(w);
      }
    graph.row_begin.push_back(static_cast<int>(graph.column.size()));
  }
  graph.columns = 3000 * 9;
  double expected = 0.0;
  const std::vector<int> matching = max_weight_matching(graph);
  for (int j = 0; j < 3000; ++j)
    for (int e = graph.row_begin[j]; e < graph.row_begin[j + 1]; ++e)
      if (graph.column[static_cast<std::size_t>(e)] == matching[static_cast<std::size_t>(j)]) expected += graph.weight[static_cast<std::size_t>(e)];
  const Assignment bound = relaxed_hungarian(singles, reach);
  EXPECT_NEAR(bound.value, expected, 1e-9 * expected);
  expect_relaxed_teams(bound, singles);
  const SparseQualityTable table = build_sparse_quality_table(singles, reach);
  EXPECT_GE(bound.value, optimal(table).value);
  EXPECT_EQ(test::teams_of(relaxed_hungarian(singles, reach, 3)), test::teams_of(bound));

  // n = 2: at least the proven optimum and greedy, at most every target's best row.
  const Instance pairs = random_instance({.robots = 1000, .targets = 500, .team_size = 2, .seed = 5,
                                          .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const ReachLists pair_reach = reach_lists(pairs);
  const SparseQualityTable pair_table = build_sparse_quality_table(pairs, pair_reach);
  const Assignment pair_bound = relaxed_hungarian(pairs, pair_reach);
  expect_relaxed_teams(pair_bound, pairs);
  const Assignment optimum = optimal(pair_table);
  ASSERT_EQ(optimum.status, AssignmentStatus::proven_optimal);
  EXPECT_GE(pair_bound.value, optimum.value - 1e-9 * optimum.value);
  EXPECT_GE(optimum.value, greedy(pair_table).value);
  const double best_rows = best_rows_sum(pair_table);
  EXPECT_LE(pair_bound.value, best_rows + 1e-9 * best_rows);
  EXPECT_GT(pair_bound.value, optimum.value);  // robots shared by several targets
  EXPECT_EQ(test::teams_of(relaxed_hungarian(pairs, pair_reach, 2)), test::teams_of(pair_bound));
}

TEST(SparseBounds, RelaxedHungarianRefusesReachListsWhoseBoundsLeaveTheRobots) {
  // Bounds that start at 0 and end at the list's size but step backwards or past its end.
  const Instance instance = random_instance({.robots = 4, .targets = 2, .seed = 3, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  for (const ReachLists& wrong : {ReachLists{{0, 5, 1}, {0}}, ReachLists{{0, -1, 0}, {}}}) {
    try {
      relaxed_hungarian(instance, wrong);
      ADD_FAILURE() << "accepted bounds " << wrong.first[1];
    } catch (const InvalidInput& error) {
      EXPECT_TRUE(error.where().starts_with("reach")) << error.what();
    }
  }
}

TEST(SparseBounds, RelaxedHungarianWithFewerRobotsOutOfReachThanTargets) {
  // n = 2, N = M: every class |T| = 1 has fewer robots out of reach than targets, its size counted
  // from all robots' actions; between greedy and every target's best row.
  const Instance pairs = random_instance({.robots = 3000, .targets = 3000, .team_size = 2, .seed = 7,
                                          .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const ReachLists reach = reach_lists(pairs);
  const SparseQualityTable table = build_sparse_quality_table(pairs, reach);
  const Assignment bound = relaxed_hungarian(pairs, reach, 2);
  expect_relaxed_teams(bound, pairs);
  EXPECT_GE(bound.value, greedy(table).value);
  const double best_rows = best_rows_sum(table);
  EXPECT_LE(bound.value, best_rows + 1e-9 * best_rows);
}

TEST(SparseBounds, RelaxedHungarianRefusesKeptRowsAboveTheMemoryLimit) {
  // 100 robots for 10^4 targets: every class |T| = 1 is small, so each target keeps up to M rows.
  const Instance crowded = random_instance({.robots = 100, .targets = 10000, .team_size = 2, .seed = 3,
                                            .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const std::size_t limit = std::size_t{1} << 30;
  try {
    relaxed_hungarian(crowded, reach_lists(crowded), 1, limit);
    ADD_FAILURE() << "no refusal";
  } catch (const LimitExceeded& refusal) {
    EXPECT_EQ(refusal.kind(), Limit::memory_bytes);
    EXPECT_EQ(refusal.limit(), static_cast<double>(limit));
    EXPECT_GT(refusal.needed(), refusal.limit());
  }
  // A small instance under a tiny limit, and the same bound under a limit it fits.
  std::mt19937_64 rng(5);
  const Instance instance = test::limited_instance(rng, 6, 4, 2, inf);  // every pair in reach: its rows are explicit
  const ReachLists reach = reach_lists(instance);
  EXPECT_THROW(relaxed_hungarian(instance, reach, 1, 1), LimitExceeded);
  EXPECT_EQ(relaxed_hungarian(instance, reach, 1, std::size_t{1} << 20).value, relaxed_hungarian(instance, reach).value);
  EXPECT_THROW(solve(instance, {.algorithm = Algorithm::relaxed_hungarian, .execution = {.max_memory_bytes = 1}, .quality_table = TableKind::sparse}),
               LimitExceeded);
}

}  // namespace
}  // namespace mrtt
