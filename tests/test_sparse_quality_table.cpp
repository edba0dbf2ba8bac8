#include "mrtt/quality/sparse_quality_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <thread>

#include "mrtt/assign/greedy.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/result_json.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

TEST(SparseQualityTable, ReachListsAreTheRobotsInReach) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 60; ++trial) {
    const Instance instance = test::limited_instance(rng, 2 + trial % 7, 1 + trial % 5, 1, test::reach_ranges[trial % 6]);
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
    const Instance instance = test::limited_instance(rng, n + 1 + trial % 5, 1 + trial % 4, n, test::reach_ranges[trial % 6]);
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

TEST(SparseQualityTable, ExpectedInformationEntriesEqualTheDirectFormula) {
  // With p_D < 1 every entry is w(T, j) of the expected information, and the dense table's cells
  // are still their sensing members' entries (the same doubles).
  std::mt19937_64 rng(6);
  int entries = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3;
    Instance instance = test::limited_instance(rng, n + 1 + trial % 5, 1 + trial % 4, n, test::reach_ranges[trial % 6]);
    test::add_random_detection(rng, instance);
    const SparseQualityTable sparse = build_sparse_quality_table(instance);
    const QualityTable dense = build_quality_table(instance);
    entries += sparse.num_entries();
    for (int e = 0; e < sparse.num_entries(); ++e) {
      const int j = sparse.entry_target[static_cast<std::size_t>(e)];
      const auto members = sparse.sensing(e);
      const std::vector<int> team(members.begin(), members.end());
      const double best = test::direct_best_quality(instance, j, team);
      EXPECT_NEAR(sparse.quality[static_cast<std::size_t>(e)], best, 1e-9 * std::max(1.0, best)) << "trial " << trial;
      for (int t = 0; t < dense.num_teams(); ++t)
        if (std::ranges::equal(dense.team(t), team)) {
          EXPECT_EQ(dense.weight(t, j), sparse.quality[static_cast<std::size_t>(e)]) << "trial " << trial;
        }
    }
  }
  EXPECT_GT(entries, 200);
}

TEST(SparseQualityTable, UnlimitedRangeListsEveryTeamUpToTheTeamSize) {
  std::mt19937_64 rng(7);
  const Instance instance = test::limited_instance(rng, 6, 3, 2, inf);
  const SparseQualityTable sparse = build_sparse_quality_table(instance);
  EXPECT_EQ(sparse.num_entries(), 3 * (6 + 15));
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
  EXPECT_EQ(test::teams_of(greedy(sparse)), test::teams_of(greedy(dense)));

  // Pairs: the same greedy as dense over several blocks of targets.
  const Instance pairs = random_instance({.robots = 110, .targets = 700, .team_size = 2, .seed = 43,
                                          .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const SparseQualityTable pair_table = build_sparse_quality_table(pairs);
  EXPECT_EQ(test::teams_of(greedy(pair_table)), test::teams_of(greedy(build_quality_table(pairs))));
  EXPECT_EQ(build_sparse_quality_table(pairs, {.threads = 2}).quality, pair_table.quality);
}

TEST(SparseQualityTable, ReachListsOfTheCallerAreChecked) {
  std::mt19937_64 rng(47);
  const Instance instance = test::limited_instance(rng, 3, 2, 1, 8.0);  // 3 robots, 2 targets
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
    EXPECT_THROW(solve(large, {.execution = {.max_memory_bytes = 64}, .quality_table = TableKind::sparse}), LimitExceeded);
    build_sparse_quality_table(small, table);
    expect_same_table(table, on_a_fresh_thread([&] { return build_sparse_quality_table(small); }), "after a refusal");
    const std::string expected = on_a_fresh_thread([&] { return result_json(solve(small, {.quality_table = TableKind::sparse})); });
    EXPECT_EQ(result_json(solve(small, {.quality_table = TableKind::sparse})), expected) << "n " << n << " after a refusal";
  }
}

}  // namespace
}  // namespace mrtt
