// The search map: its initial and births' mass, the (1 − p_D) update against Bayes' rule and a
// direct formula, the cells a confirmed track empties, and its refusals.
#include "mrtt/tracking/search_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// p_D = 0.9 at the sensor, 0.5 at its range's edge.
constexpr DetectionModel kFalling{0.9, 0.5};

/// The expected number of targets left undetected in a cell holding Poisson(λ) targets, each
/// detected with probability p, given that none was: Bayes' rule summed over the count n.
double undetected_given_nothing_seen(double lambda, double p) {
  double evidence = 0.0, expected = 0.0, prior = std::exp(-lambda);  // P(n) for n = 0
  for (int n = 0; n < 200; ++n) {
    const double unseen = std::pow(1.0 - p, n);  // P(no detection | n targets)
    evidence += prior * unseen;
    expected += n * prior * unseen;
    prior *= lambda / (n + 1);
  }
  return expected / evidence;
}

/// p_D of the point (x, y) for a range-limited sensor at `pose`: the model's formula, written out.
double falling_probability(const Pose& pose, double range, double x, double y) {
  const double r = std::hypot(x - pose.x, y - pose.y);
  return r <= range ? kFalling.probability + (kFalling.edge_probability - kFalling.probability) * r / range : 0.0;
}

TEST(SearchMap, InitialMassIsSpreadByAreaOverCellsCutAtTheEdge) {
  const SearchMap map(2.5, 1.0, {.cell = 1.0, .expected_targets = 5.0}, {});
  ASSERT_EQ(map.columns(), 3);
  ASSERT_EQ(map.rows(), 1);
  EXPECT_DOUBLE_EQ(map.masses()[0], 2.0);
  EXPECT_DOUBLE_EQ(map.masses()[1], 2.0);
  EXPECT_DOUBLE_EQ(map.masses()[2], 1.0);  // half a cell
  EXPECT_DOUBLE_EQ(map.total(), 5.0);
  EXPECT_EQ(map.centre(2), Eigen::Vector2d(2.25, 0.5));
}

TEST(SearchMap, OneLookIsBayesRuleForNothingSeen) {
  SearchMap map(4.0, 3.0, {.cell = 1.0, .expected_targets = 12.0 * 0.7}, kFalling);  // 0.7 per cell
  const Pose pose{1.2, 1.4, 0.3};
  const SensingRegion region{2.0, 2.0 * std::numbers::pi};
  map.observe(pose, region);
  for (int c = 0; c < 12; ++c) {
    const double x = c % 4 + 0.5, y = c / 4 + 0.5;
    EXPECT_NEAR(map.masses()[static_cast<std::size_t>(c)], undetected_given_nothing_seen(0.7, falling_probability(pose, 2.0, x, y)),
                1e-12)
        << "cell " << c;
  }
}

TEST(SearchMap, ACellSeenByKRobotsIsMultipliedByEachOnesMissProbability) {
  SearchMap map(5.0, 5.0, {.cell = 0.5, .expected_targets = 10.0}, kFalling);
  const std::vector<Pose> robots = {{1.0, 1.0, 0.0}, {2.0, 1.5, 1.0}, {1.5, 2.5, -2.0}};
  const SensingRegion region{1.8, 2.0 * std::numbers::pi};
  for (const Pose& pose : robots) map.observe(pose, region);
  int seen_by_three = 0;
  for (int c = 0; c < map.columns() * map.rows(); ++c) {
    const double x = (c % map.columns() + 0.5) * 0.5, y = (c / map.columns() + 0.5) * 0.5;
    double expected = 0.1, looks = 0;
    for (const Pose& pose : robots) {
      const double p = falling_probability(pose, 1.8, x, y);
      expected *= 1.0 - p;
      looks += p > 0.0;
    }
    seen_by_three += looks == 3;
    EXPECT_NEAR(map.masses()[static_cast<std::size_t>(c)], expected, 1e-15) << "cell " << c;
  }
  EXPECT_GT(seen_by_three, 0);  // the test covers overlapping looks
}

TEST(SearchMap, AFieldOfViewLeavesTheCellsBehindAlone) {
  SearchMap map(4.0, 4.0, {.cell = 1.0, .expected_targets = 16.0}, {});  // p_D = 1 inside
  map.observe({2.0, 2.0, 0.0}, {10.0, std::numbers::pi / 2});  // facing +x, 90°
  EXPECT_EQ(map.masses()[1 * 4 + 3], 0.0);                    // (3.5, 1.5): ahead
  EXPECT_EQ(map.masses()[1 * 4 + 0], 1.0);                    // (0.5, 1.5): behind
}

TEST(SearchMap, MassNeverGoesNegative) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const DetectionModel detection{test::uniform(rng, 0.5, 1.0), test::uniform(rng, 0.3, 1.0)};
    SearchMap map(10.0, 7.0, {.cell = test::uniform(rng, 0.3, 2.0), .expected_targets = test::uniform(rng, 0.0, 20.0)}, detection);
    double total = map.total();
    for (int step = 0; step < 30; ++step) {
      const Pose pose{test::uniform(rng, -2, 12), test::uniform(rng, -2, 9), test::uniform(rng, -3, 3)};
      map.observe(pose, {test::uniform(rng, 0.5, 5.0), test::uniform(rng, 0.3, 2.0 * std::numbers::pi)});
      EXPECT_LE(map.total(), total);  // a look only removes mass
      const Eigen::Vector2d low(test::uniform(rng, -1, 8), test::uniform(rng, -1, 5));
      map.add(low, low + Eigen::Vector2d(test::uniform(rng, 0, 4), test::uniform(rng, 0, 4)), test::uniform(rng, 0, 0.5));
      map.remove_found({{test::uniform(rng, 0, 10), test::uniform(rng, 0, 7)}, test::uniform(rng, 0.01, 3.0) * Eigen::Matrix2d::Identity()});
      total = map.total();
      for (const double mass : map.masses()) ASSERT_TRUE(mass >= 0.0 && std::isfinite(mass));
    }
  }
}

TEST(SearchMap, BirthsAddTheirShareOfTheRegionToEachCell) {
  SearchMap map(2.0, 2.0, {.cell = 1.0}, {});
  map.add({0.5, 0.5}, {1.5, 1.5}, 1.0);
  for (int c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(map.masses()[static_cast<std::size_t>(c)], 0.25);
  map.add({1.5, 0.2}, {1.5, 0.2}, 2.0);  // a point: all to the cell holding it
  EXPECT_DOUBLE_EQ(map.masses()[1], 2.25);
  map.add({-4.0, 0.0}, {0.0, 2.0}, 3.0);  // entirely outside: lost
  EXPECT_DOUBLE_EQ(map.total(), 3.0);
}

TEST(SearchMap, AConfirmedTrackEmptiesTheCellsOfItsEllipse) {
  SearchMap map(3.0, 3.0, {.cell = 1.0, .expected_targets = 9.0}, {});
  map.remove_found({{1.5, 1.5}, 0.25 * Eigen::Matrix2d::Identity()});  // 95 % radius sqrt(5.991 / 4) = 1.22 m
  const double expected[9] = {1, 0, 1, 0, 0, 0, 1, 0, 1};          // the centre and its four neighbours
  for (int c = 0; c < 9; ++c) EXPECT_EQ(map.masses()[static_cast<std::size_t>(c)], expected[c]) << "cell " << c;
  map.remove_found({{0.2, 2.9}, 1e-6 * Eigen::Matrix2d::Identity()});  // smaller than a cell: the cell of its mean
  EXPECT_EQ(map.masses()[6], 0.0);
}

TEST(SearchMap, SearchValueIsTheMassTimesDetectionProbabilitySummed) {
  SearchMap map(6.0, 4.0, {.cell = 0.5, .expected_targets = 3.0}, kFalling);
  map.add({1.0, 1.0}, {3.0, 2.0}, 2.0);
  const Pose pose{2.2, 1.1, 0.0};
  double expected = 0.0;
  for (int c = 0; c < map.columns() * map.rows(); ++c) {
    const Eigen::Vector2d centre = map.centre(c);
    expected += map.masses()[static_cast<std::size_t>(c)] * falling_probability(pose, 1.5, centre.x(), centre.y());
  }
  EXPECT_NEAR(map.search_value(pose, {1.5, 2.0 * std::numbers::pi}), expected, 1e-13);
  EXPECT_GT(expected, 0.0);
}

TEST(SearchMap, APathsValueIsEachCellsMassTimesTheChanceThatSomeLookDetectsIt) {
  SearchMap map(8.0, 5.0, {.cell = 0.5, .expected_targets = 3.0}, kFalling);
  map.add({1.0, 1.0}, {4.0, 2.0}, 2.0);
  const SensingRegion region{1.5, 2.0 * std::numbers::pi};
  const std::vector<Pose> path = {{2.2, 1.1, 0.0}, {3.0, 1.4, 0.0}, {3.9, 1.6, 0.0}, {7.5, 4.5, 0.0}};
  double expected = 0.0;
  for (int c = 0; c < map.columns() * map.rows(); ++c) {
    const Eigen::Vector2d centre = map.centre(c);
    double unseen = 1.0;  // P(no look detects a target there)
    for (const Pose& pose : path) unseen *= 1.0 - falling_probability(pose, 1.5, centre.x(), centre.y());
    expected += map.masses()[static_cast<std::size_t>(c)] * (1.0 - unseen);
  }
  EXPECT_NEAR(map.path_search_value(path, region), expected, 1e-13);
  EXPECT_LT(expected, map.search_value(path[0], region) + map.search_value(path[1], region) +
                          map.search_value(path[2], region) + map.search_value(path[3], region));  // overlaps count once
  EXPECT_EQ(map.path_search_value(std::span(path).first(1), region), map.search_value(path[0], region));  // bitwise
  EXPECT_EQ(map.path_search_value({}, region), 0.0);
}

TEST(SearchMap, BadSettingsAreRefusedByName) {
  const auto where = [](SearchSettings s) { return test::where_refused([&] { SearchMap(10.0, 10.0, s, {}); }); };
  EXPECT_EQ(where({.cell = 0.0}), "search.cell");
  EXPECT_EQ(where({.cell = -1.0}), "search.cell");
  EXPECT_EQ(where({.cell = std::nan("")}), "search.cell");
  EXPECT_EQ(where({.cell = INFINITY}), "search.cell");
  EXPECT_EQ(where({.expected_targets = -1.0}), "search.expected_targets");
  EXPECT_EQ(where({.expected_targets = std::nan("")}), "search.expected_targets");
  EXPECT_EQ(where({.birth_rate = -0.1}), "search.birth_rate");
  EXPECT_EQ(where({.birth_rate = INFINITY}), "search.birth_rate");
  EXPECT_EQ(where({.find_value = -1.0}), "search.find_value");
  EXPECT_EQ(where({.find_value = std::nan("")}), "search.find_value");
  EXPECT_EQ(where({.horizon = 0}), "search.horizon");
  EXPECT_EQ(where({.horizon = 1001}), "search.horizon");
  EXPECT_EQ(where({.max_cells = 0}), "search.max_cells");
  EXPECT_EQ(test::where_refused([] { SearchMap(INFINITY, 10.0, {}, {}); }), "world");
}

TEST(SearchMap, AGridAboveTheCellLimitIsRefusedUpFront) {
  const auto refusal = test::thrown<LimitExceeded>([] { SearchMap(2000.0, 2000.0, {.cell = 1.0}, {}); });
  ASSERT_TRUE(refusal);
  EXPECT_EQ(refusal->kind(), Limit::search_cells);
  EXPECT_EQ(refusal->needed(), 4e6);
  EXPECT_EQ(refusal->limit(), 1e6);
  EXPECT_NE(std::string(refusal->what()).find("search.max_cells"), std::string::npos);
  EXPECT_EQ(search_cell_count(2000.0, 2000.0, {.cell = 2.0}), 1000000);  // at the limit: accepted
}

}  // namespace
}  // namespace mrtt
