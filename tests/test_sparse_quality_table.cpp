#include "mrtt/quality/sparse_quality_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "mrtt/assign/bounds.hpp"
#include "mrtt/error.hpp"
#include "mrtt/assign/decomposition.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/assign/optimal.hpp"
#include "mrtt/assign/sparse_lsap.hpp"
#include "mrtt/assign/lsap.hpp"
#include "mrtt/format/result_json.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// A random test instance (10 m × 10 m) whose robots see as far as `range` (inf: unlimited), some
/// with their own range or field of view, on one of the three metrics.
Instance limited_instance(std::mt19937_64& rng, int robots, int targets, int team_size, double range) {
  const Metric metrics[] = {Metric::trace, Metric::logdet, Metric::max_eigenvalue};
  Instance instance = test::random_test_instance(rng, robots, targets, team_size, metrics[rng() % 3]);
  if (std::isfinite(range)) {
    test::add_random_sensing_limits(rng, instance);
    instance.sensing.max_range = range;
    for (RobotSpec& robot : instance.robots)
      if (robot.max_range) robot.max_range = std::min(*robot.max_range, range);
  }
  return instance;
}

/// The ranges the property tests sweep: from nothing in reach to everything.
constexpr double ranges[] = {0.3, 1.0, 2.0, 4.0, 8.0, inf};

TEST(SparseQualityTable, ReachListsAreTheRobotsInReach) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const Instance instance = limited_instance(rng, 2 + trial % 7, 1 + trial % 5, 1, ranges[trial % 6]);
    const ReachLists reach = reach_lists(instance);
    for (int j = 0; j < static_cast<int>(instance.targets.size()); ++j) {
      std::vector<int> expected;
      for (int i = 0; i < static_cast<int>(instance.robots.size()); ++i)
        if (in_reach(instance, i, j)) expected.push_back(i);
      EXPECT_EQ(std::vector<int>(reach.robots.begin() + reach.first[j], reach.robots.begin() + reach.first[j + 1]), expected)
          << "trial " << trial << " target " << j;
    }
  }
}

TEST(SparseQualityTable, EveryDenseCellIsItsSensingMembersEntry) {
  // w(S, j) of the dense table equals the entry of S ∩ R_j bitwise, with the same actions for the
  // sensing members and action 0 for the others; every positive entry is such a cell.
  std::mt19937_64 rng(5);
  int entries = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = limited_instance(rng, n + 1 + trial % 5, 1 + trial % 4, n, ranges[trial % 6]);
    const QualityTable dense = build_quality_table(instance);
    const SparseQualityTable sparse = build_sparse_quality_table(instance, {.threads = 1 + trial % 2});
    ASSERT_EQ(sparse.num_targets, dense.num_targets);
    entries += sparse.num_entries();
    for (int j = 0; j < dense.num_targets; ++j) {
      const auto reach = sparse.in_reach(j);
      for (int t = 0; t < dense.num_teams(); ++t) {
        std::vector<int> sensing;
        for (int r : dense.team(t))
          if (std::binary_search(reach.begin(), reach.end(), r)) sensing.push_back(r);
        int found = -1;
        for (int e = sparse.entry_begin[j]; e < sparse.entry_begin[j + 1]; ++e)
          if (std::ranges::equal(sparse.sensing(e), sensing)) found = e;
        if (found < 0) {
          EXPECT_EQ(dense.weight(t, j), 0.0) << "trial " << trial << " team " << t << " target " << j;
          continue;
        }
        EXPECT_EQ(sparse.quality[static_cast<std::size_t>(found)], dense.weight(t, j)) << "trial " << trial;
        for (std::size_t k = 0; k < dense.team(t).size(); ++k) {
          const auto at = std::ranges::find(sensing, dense.team(t)[k]);
          const int expected = at == sensing.end() ? 0 : sparse.actions(found)[static_cast<std::size_t>(at - sensing.begin())];
          EXPECT_EQ(dense.actions(t, j)[k], expected) << "trial " << trial;
        }
      }
    }
  }
  EXPECT_GT(entries, 500);
}

TEST(SparseQualityTable, UnlimitedRangeListsEveryTeamUpToTheTeamSize) {
  std::mt19937_64 rng(7);
  const Instance instance = limited_instance(rng, 6, 3, 2, inf);
  const SparseQualityTable sparse = build_sparse_quality_table(instance);
  EXPECT_EQ(sparse.num_entries(), 3 * (6 + 15));
  EXPECT_FALSE(prefers_sparse_table(instance, reach_lists(instance)));
}

/// Teams, actions and qualities of an assignment, for comparing two of them whole.
std::vector<std::tuple<int, std::vector<int>, std::vector<int>, double>> teams_of(const Assignment& a) {
  std::vector<std::tuple<int, std::vector<int>, std::vector<int>, double>> teams;
  for (const TeamAssignment& t : a.teams) teams.emplace_back(t.target, t.robots, t.actions, t.quality);
  return teams;
}

/// Whether the assignment is feasible: teams of n distinct robots, each robot and target at most
/// once, idle robots the rest, qualities those of the dense table.
void expect_feasible(const Assignment& a, const Instance& instance, const QualityTable& dense) {
  std::vector<int> uses(instance.robots.size(), 0);
  double value = 0.0;
  for (const TeamAssignment& t : a.teams) {
    ASSERT_EQ(static_cast<int>(t.robots.size()), instance.team_size);
    EXPECT_TRUE(std::ranges::is_sorted(t.robots) && std::ranges::adjacent_find(t.robots) == t.robots.end());
    for (int r : t.robots) ++uses[static_cast<std::size_t>(r)];
    const std::vector<int> all = enumerate_teams(dense.num_robots, dense.team_size);
    int index = 0;
    while (!std::equal(t.robots.begin(), t.robots.end(), all.begin() + index * instance.team_size)) ++index;
    EXPECT_EQ(t.quality, dense.weight(index, t.target));
    EXPECT_NEAR(team_quality(instance, t.target, t.robots, t.actions), t.quality, 1e-9 * (1 + t.quality));
    value += t.quality;
  }
  for (int r : a.idle_robots) ++uses[static_cast<std::size_t>(r)];
  EXPECT_TRUE(std::ranges::all_of(uses, [](int u) { return u == 1; }));
  EXPECT_DOUBLE_EQ(a.value, value);
}

TEST(SparseGreedy, EqualsTheDenseGreedy) {
  std::mt19937_64 rng(11);
  int differing_teams = 0;
  for (int trial = 0; trial < 360; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = limited_instance(rng, n + trial % 8, 1 + trial % 5, n, ranges[trial % 6]);
    const QualityTable dense = build_quality_table(instance);
    const Assignment expected = greedy(dense), sparse = greedy(build_sparse_quality_table(instance));
    EXPECT_EQ(sparse.value, expected.value) << "trial " << trial;
    EXPECT_EQ(sparse.table_kind, TableKind::sparse);
    expect_feasible(sparse, instance, dense);
    differing_teams += teams_of(sparse) != teams_of(expected);
  }
  EXPECT_EQ(differing_teams, 0);
}

TEST(SparseOptimal, EqualsTheDenseOptimum) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 330; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = limited_instance(rng, n + trial % 8, 1 + trial % 5, n, ranges[trial % 6]);
    const QualityTable dense = build_quality_table(instance);
    const Assignment expected = optimal(dense), sparse = optimal(build_sparse_quality_table(instance));
    EXPECT_NEAR(sparse.value, expected.value, 1e-9 * (1 + expected.value)) << "trial " << trial;
    EXPECT_EQ(sparse.status, AssignmentStatus::proven_optimal);
    expect_feasible(sparse, instance, dense);
  }
}

TEST(SparseBounds, LpBoundEqualsTheDenseLpBound) {
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 330; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = limited_instance(rng, n + trial % 8, 1 + trial % 5, n, ranges[trial % 6]);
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
    const double range = ranges[tiny ? 2 + rng() % 3 : trial % 6];
    Instance instance = limited_instance(rng, n + (tiny ? trial / 4 % 3 : trial % 8), targets, n, range);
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
  EXPECT_EQ(teams_of(relaxed_hungarian(singles, reach, 3)), teams_of(bound));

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
  EXPECT_EQ(teams_of(relaxed_hungarian(pairs, pair_reach, 2)), teams_of(pair_bound));
}

TEST(SparseOptimal, MatchingEqualsTheDenseLinearAssignment) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 9, columns = 1 + (trial / 9) % 9;
    std::vector<double> dense(static_cast<std::size_t>(rows * columns), 0.0);
    SparseBipartite graph{rows, columns, {0}, {}, {}};
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < columns; ++c)
        if (rng() % 3 == 0) {  // a third of the pairs, some weights equal
          const double w = static_cast<double>(1 + rng() % 5) + (rng() % 2 ? 0.0 : test::uniform(rng, 0, 1));
          dense[static_cast<std::size_t>(r * columns + c)] = w;
          graph.column.push_back(c), graph.weight.push_back(w);
        }
      graph.row_begin.push_back(static_cast<int>(graph.column.size()));
    }
    const std::vector<int> matching = max_weight_matching(graph);
    std::vector<int> used(static_cast<std::size_t>(columns), 0);
    double total = 0.0;
    for (int r = 0; r < rows; ++r) {
      const int c = matching[static_cast<std::size_t>(r)];
      if (c < 0) continue;
      ASSERT_GT(dense[static_cast<std::size_t>(r * columns + c)], 0.0) << "trial " << trial << ": not an edge";
      EXPECT_EQ(++used[static_cast<std::size_t>(c)], 1);
      total += dense[static_cast<std::size_t>(r * columns + c)];
    }
    EXPECT_NEAR(total, solve_linear_assignment(dense, rows, columns, Sense::maximize).total, 1e-9) << "trial " << trial;
  }
}

/// Robots and targets in `clusters` groups 100 m apart (range 3 m): one component per group.
Instance clustered_instance(std::mt19937_64& rng, int clusters, int team_size) {
  Instance instance = test::random_test_instance(rng, clusters * (team_size + 2), clusters * 2, team_size);
  instance.sensing.max_range = 3.0;
  for (std::size_t i = 0; i < instance.robots.size(); ++i) instance.robots[i].pose.x += 100.0 * static_cast<double>(i % clusters);
  for (std::size_t j = 0; j < instance.targets.size(); ++j) instance.targets[j].mean.x() += 100.0 * static_cast<double>(j % clusters);
  return instance;
}

TEST(SparseQualityTable, FarApartCollinearTargetsKeepTheGridSmall) {
  // Two targets 10¹² m apart on one line: a grid of reach-sized cells would need 10¹¹ columns.
  std::mt19937_64 rng(29);
  Instance instance = test::random_test_instance(rng, 4, 2, 1);
  instance.sensing.max_range = 15.0;
  instance.targets[1].mean.x() = instance.targets[0].mean.x() + 1e12;
  instance.targets[1].mean.y() = instance.targets[0].mean.y();
  const SparseQualityTable table = build_sparse_quality_table(instance);
  EXPECT_TRUE(table.in_reach(1).empty());
  EXPECT_EQ(greedy(table).value, greedy(build_quality_table(instance)).value);
}

TEST(SparseQualityTable, AtScaleEveryDenseCellIsItsEntryWhateverTheThreads) {
  // Many grid cells and blocks of targets (M > 512, built in place order): robots with their own
  // shorter ranges or fields of view, two that see everywhere, every sensor kind.
  Instance instance = random_instance({.robots = 1100, .targets = 1300, .sensors = {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing},
                                       .seed = 41, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  for (std::size_t i = 0; i < instance.robots.size(); i += 7) instance.robots[i].max_range = 4.0 + static_cast<double>(i % 5);
  for (std::size_t i = 3; i < instance.robots.size(); i += 11) instance.robots[i].fov = 1.0;
  instance.robots[5].max_range = inf, instance.robots[900].max_range = inf;
  const QualityTable dense = build_quality_table(instance);
  const SparseQualityTable sparse = build_sparse_quality_table(instance), parallel = build_sparse_quality_table(instance, {.threads = 3});
  int entries = 0;
  for (int j = 0; j < dense.num_targets; ++j) {
    int e = sparse.entry_begin[static_cast<std::size_t>(j)];
    for (int i = 0; i < dense.num_teams(); ++i) {
      if (dense.weight(i, j) == 0.0) continue;
      ASSERT_TRUE(std::ranges::binary_search(sparse.in_reach(j), i)) << "robot " << i << " target " << j;
      ASSERT_LT(e, sparse.entry_begin[static_cast<std::size_t>(j) + 1]);
      ASSERT_EQ(sparse.sensing(e)[0], i) << "target " << j;  // entries of robots in increasing order
      EXPECT_EQ(sparse.quality[static_cast<std::size_t>(e)], dense.weight(i, j));
      EXPECT_EQ(sparse.actions(e)[0], dense.actions(i, j)[0]);
      EXPECT_EQ(sparse.entry_target[static_cast<std::size_t>(e)], j);
      ++e, ++entries;
    }
    EXPECT_EQ(e, sparse.entry_begin[static_cast<std::size_t>(j) + 1]) << "an entry of quality 0 at target " << j;
  }
  EXPECT_GT(entries, 4000);
  EXPECT_EQ(parallel.reach, sparse.reach);
  EXPECT_EQ(parallel.reach_begin, sparse.reach_begin);
  EXPECT_EQ(parallel.entry_begin, sparse.entry_begin);
  EXPECT_EQ(parallel.members, sparse.members);
  EXPECT_EQ(parallel.best_actions, sparse.best_actions);
  EXPECT_EQ(parallel.quality, sparse.quality);
  EXPECT_EQ(teams_of(greedy(sparse)), teams_of(greedy(dense)));

  // Pairs: the same greedy as dense over several blocks of targets.
  const Instance pairs = random_instance({.robots = 110, .targets = 700, .team_size = 2, .seed = 43,
                                          .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const SparseQualityTable pair_table = build_sparse_quality_table(pairs);
  EXPECT_EQ(teams_of(greedy(pair_table)), teams_of(greedy(build_quality_table(pairs))));
  EXPECT_EQ(build_sparse_quality_table(pairs, {.threads = 2}).quality, pair_table.quality);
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

TEST(Decomposition, ComponentsSolvedApartEqualTheWholeOptimum) {
  std::mt19937_64 rng(19);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 1 + trial % 2;
    const Instance instance = clustered_instance(rng, 6, n);
    const SparseQualityTable table = build_sparse_quality_table(instance);
    const auto components = conflict_components(table);
    EXPECT_GE(components.size(), 4u) << "trial " << trial;
    for (const auto& c : components)  // no robot is a sensing member for two components
      for (int j : c)
        for (int r : table.in_reach(j)) EXPECT_EQ(r % 6, j % 6);
    const Assignment whole = optimal(build_quality_table(instance));
    const Assignment one = optimal(table), parallel = optimal(table, {.threads = 3});
    EXPECT_NEAR(one.value, whole.value, 1e-9 * (1 + whole.value)) << "trial " << trial;
    EXPECT_EQ(teams_of(parallel), teams_of(one));
  }
}

TEST(SparseSolve, ChoosesTheSparseTableOnlyWhenEveryRobotHasARangeAndItIsSmaller) {
  RandomInstanceOptions options{.robots = 60, .targets = 30, .team_size = 2, .seed = 3, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0};
  Instance instance = random_instance(options);
  for (const Algorithm algorithm : {Algorithm::greedy, Algorithm::optimal, Algorithm::lp_bound, Algorithm::relaxed_hungarian}) {
    const Assignment automatic = solve(instance, {.algorithm = algorithm}).assignment;
    const Assignment dense = solve(instance, {.algorithm = algorithm, .quality_table = TableKind::dense}).assignment;
    EXPECT_EQ(automatic.table_kind, TableKind::sparse);
    EXPECT_EQ(dense.table_kind, TableKind::dense);
    EXPECT_NEAR(automatic.value, dense.value, 1e-9 * (1 + dense.value)) << to_string(algorithm);
    EXPECT_EQ(automatic.uncovered_reasons, dense.uncovered_reasons);
  }
  // A short range leaves about half the targets out of every robot's reach.
  const Instance short_range = random_instance({.robots = 100, .targets = 60, .seed = 5, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 6.0});
  const Assignment sparse = solve(short_range).assignment,
                   dense = solve(short_range, {.quality_table = TableKind::dense}).assignment;
  EXPECT_EQ(sparse.table_kind, TableKind::sparse);
  EXPECT_GT(sparse.uncovered_reasons.size(), 10u);
  EXPECT_EQ(sparse.uncovered_reasons, dense.uncovered_reasons);
  EXPECT_EQ(teams_of(sparse), teams_of(dense));
  EXPECT_EQ(solve(instance, {.algorithm = Algorithm::resilient_greedy}).assignment.table_kind, TableKind::dense);
  EXPECT_THROW(solve(instance, {.algorithm = Algorithm::random, .quality_table = TableKind::sparse}), InvalidInput);
  instance.robots[7].max_range = std::numeric_limits<double>::infinity();  // one robot sees everything
  EXPECT_EQ(solve(instance).assignment.table_kind, TableKind::dense);
  EXPECT_EQ(solve(instance, {.quality_table = TableKind::sparse}).assignment.value, solve(instance).assignment.value);
}

TEST(SparseQualityTable, ReachListsOfTheCallerAreChecked) {
  std::mt19937_64 rng(47);
  const Instance instance = limited_instance(rng, 3, 2, 1, 8.0);  // 3 robots, 2 targets
  const auto rejected = [&](std::vector<int> first, std::vector<int> robots, const std::string& where) {
    const ReachLists reach{std::move(first), std::move(robots)};
    SparseQualityTable table;
    try {
      build_sparse_quality_table(instance, reach, table);
      ADD_FAILURE() << "accepted, expected " << where;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(error.where(), where);
    }
    EXPECT_THROW(build_sparse_quality_table(instance, reach), InvalidInput);
    EXPECT_THROW(prefers_sparse_table(instance, reach), InvalidInput);
  };
  rejected({0, 5, 1}, {0}, "reach.first[2]");  // first[1] past the one robot: not non-decreasing
  rejected({0, 1}, {0}, "reach.first");         // one target's bounds for two
  rejected({1, 1, 2}, {0, 1}, "reach.first[0]");
  rejected({0, 1, 1}, {0, 1}, "reach.first[2]");  // a robot beyond the last bound
  rejected({0, 1, 2}, {-1, 0}, "reach.robots[0]");
  rejected({0, 1, 2}, {0, 3}, "reach.robots[1]");
  rejected({0, 2, 2}, {1, 1}, "reach.robots[1]");  // not increasing within target 0
  EXPECT_NO_THROW(validate(ReachLists{{0, 2, 3}, {0, 2, 1}}, instance));  // increasing per target only
  const ReachLists reach = reach_lists(instance);
  EXPECT_NO_THROW(validate(reach, instance));
  EXPECT_EQ(build_sparse_quality_table(instance, reach).quality, build_sparse_quality_table(instance).quality);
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

/// `make()` on a thread of its own: none of this thread's kept tables or scratch space.
template <class Make>
auto on_a_fresh_thread(Make make) {
  decltype(make()) made;
  std::thread([&] { made = make(); }).join();
  return made;
}

void expect_same_table(const SparseQualityTable& table, const SparseQualityTable& expected, const std::string& what) {
  EXPECT_EQ(table.team_size, expected.team_size) << what;
  EXPECT_EQ(table.num_robots, expected.num_robots) << what;
  EXPECT_EQ(table.num_targets, expected.num_targets) << what;
  EXPECT_EQ(table.reach_begin, expected.reach_begin) << what;
  EXPECT_EQ(table.reach, expected.reach) << what;
  EXPECT_EQ(table.entry_begin, expected.entry_begin) << what;
  EXPECT_EQ(table.entry_target, expected.entry_target) << what;
  EXPECT_EQ(table.members, expected.members) << what;
  EXPECT_EQ(table.best_actions, expected.best_actions) << what;
  EXPECT_EQ(table.quality, expected.quality) << what;
}

/// The whole result as the CLI writes it, but its wall time.
std::string result_json(SolveResult result) {
  result.assignment.seconds = 0.0;
  return result_to_json(result);
}

TEST(SparseQualityTable, ABuildInPlaceOverwritesWhateverTheTableAndScratchLastHeld) {
  // One table, and this thread's scratch and solve()'s kept table, through team sizes 3, 1, 2:
  // each a larger instance, then a smaller one, then builds that throw LimitExceeded.
  SparseQualityTable table;
  for (const int n : {3, 1, 2}) {
    const auto instance = [&](int robots, int targets) {
      return random_instance({.robots = robots, .targets = targets, .team_size = n, .seed = static_cast<std::uint64_t>(robots + n),
                              .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
    };
    const Instance large = instance(90, 70), small = instance(20, 9);
    for (const Instance* built : {&large, &small}) {
      const std::string what = "n " + std::to_string(n) + ", " + std::to_string(built->robots.size()) + " robots";
      const SparseQualityTable fresh = on_a_fresh_thread([&] { return build_sparse_quality_table(*built); });
      build_sparse_quality_table(*built, table);
      expect_same_table(table, fresh, what);
      table.quality.assign(3, -1.0), table.reach.assign(1, 7);  // what no build leaves: overwritten all the same
      build_sparse_quality_table(*built, reach_lists(*built), table, {.threads = 2});
      expect_same_table(table, fresh, what + " from reach lists");
      for (const Algorithm algorithm : {Algorithm::greedy, Algorithm::relaxed_hungarian, Algorithm::optimal}) {
        const SolveOptions options{.algorithm = algorithm, .quality_table = TableKind::sparse};
        const std::string expected = on_a_fresh_thread([&] { return result_json(solve(*built, options)); });
        EXPECT_EQ(result_json(solve(*built, options)), expected) << what << " " << to_string(algorithm);
      }
    }
    // Refused after the reach lists and scratch are filled: the table is left as it was, and the
    // next calls, on solve()'s kept table of the refused build, are those of a fresh thread.
    const SparseQualityTable before = table;
    EXPECT_THROW(build_sparse_quality_table(large, table, {.max_bytes = 64}), LimitExceeded);
    expect_same_table(table, before, "refused");
    EXPECT_THROW(build_sparse_quality_table(large, reach_lists(large), table, {.max_bytes = 64}), LimitExceeded);
    expect_same_table(table, before, "refused from reach lists");
    EXPECT_THROW(solve(large, {.max_memory_bytes = 64, .quality_table = TableKind::sparse}), LimitExceeded);
    build_sparse_quality_table(small, table);
    expect_same_table(table, on_a_fresh_thread([&] { return build_sparse_quality_table(small); }), "after a refusal");
    const std::string expected = on_a_fresh_thread([&] { return result_json(solve(small, {.quality_table = TableKind::sparse})); });
    EXPECT_EQ(result_json(solve(small, {.quality_table = TableKind::sparse})), expected) << "n " << n << " after a refusal";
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
  const Instance instance = limited_instance(rng, 6, 4, 2, inf);  // every pair in reach: its rows are explicit
  const ReachLists reach = reach_lists(instance);
  EXPECT_THROW(relaxed_hungarian(instance, reach, 1, 1), LimitExceeded);
  EXPECT_EQ(relaxed_hungarian(instance, reach, 1, std::size_t{1} << 20).value, relaxed_hungarian(instance, reach).value);
  EXPECT_THROW(solve(instance, {.algorithm = Algorithm::relaxed_hungarian, .max_memory_bytes = 1, .quality_table = TableKind::sparse}),
               LimitExceeded);
}

TEST(SparseSolve, SolveAllSkipsOnlyTheAlgorithmsOfARefusedSparseTable) {
  const Instance instance = random_instance({.robots = 60, .targets = 30, .team_size = 2, .seed = 3,
                                             .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const ReachLists reach = reach_lists(instance);
  const auto needed = [](const auto& request) {
    try {
      request();
    } catch (const LimitExceeded& refusal) {
      return refusal.needed();
    }
    return 0.0;
  };
  const double table_bytes = needed([&] { build_sparse_quality_table(instance, reach, {.max_bytes = 1}); });
  const double bound_bytes = needed([&] { relaxed_hungarian(instance, reach, 1, 1); });
  ASSERT_GT(bound_bytes, 0.0);
  ASSERT_LT(bound_bytes, table_bytes);
  const Algorithm algorithms[] = {Algorithm::greedy, Algorithm::relaxed_hungarian, Algorithm::optimal};
  const std::vector<AlgorithmRun> runs =
      solve_all(instance, {.max_memory_bytes = static_cast<std::size_t>(std::ceil(bound_bytes)), .quality_table = TableKind::sparse}, algorithms);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_FALSE(runs[0].result);
  EXPECT_NE(runs[0].skipped.find("sparse quality table"), std::string::npos) << runs[0].skipped;
  ASSERT_TRUE(runs[1].result);
  EXPECT_EQ(runs[1].result->assignment.value, relaxed_hungarian(instance, reach).value);
  EXPECT_FALSE(runs[2].result);
  EXPECT_EQ(runs[2].skipped, runs[0].skipped);
}

}  // namespace
}  // namespace mrtt
