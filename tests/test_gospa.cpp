// GOSPA against a brute force over every partial assignment of small sets.

#include "mrtt/tracking/gospa.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Gospa, IsTheMinimumOverEveryPartialAssignment) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> coordinate(0.0, 6.0);
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = static_cast<int>(rng() % 6), m = static_cast<int>(rng() % 6);
    const double c = 0.5 + 3.0 * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
    std::vector<Eigen::Vector2d> truths, estimates;
    for (int k = 0; k < n; ++k) truths.emplace_back(coordinate(rng), coordinate(rng));
    for (int k = 0; k < m; ++k) estimates.emplace_back(coordinate(rng), coordinate(rng));
    const auto d2 = [&](int j, int k) { return (truths[static_cast<std::size_t>(k)] - estimates[static_cast<std::size_t>(j)]).squaredNorm(); };

    double best = std::numeric_limits<double>::infinity();
    test::for_each_partial_matching(
        n, m, [&](int j, int k) { return d2(j, k) < c * c; },
        [&](const std::vector<int>& estimate_of) {
          double sum = 0.0;
          int assigned = 0;
          for (int k = 0; k < n; ++k)
            if (const int j = estimate_of[static_cast<std::size_t>(k)]; j >= 0) sum += d2(j, k), ++assigned;
          best = std::min(best, sum + 0.5 * c * c * (n + m - 2 * assigned));
        });

    const Gospa g = gospa(truths, estimates, c);
    EXPECT_NEAR(g.distance * g.distance, best, 1e-9) << "trial " << trial;
    EXPECT_NEAR(g.localisation + g.missed + g.false_tracks, g.distance * g.distance, 1e-9);
    int assigned = 0;
    double localisation = 0.0;
    for (int k = 0; k < n; ++k)
      if (const int j = g.track_of_truth[static_cast<std::size_t>(k)]; j >= 0) {
        EXPECT_LT(d2(j, k), c * c);
        localisation += d2(j, k), ++assigned;
      }
    EXPECT_NEAR(g.localisation, localisation, 1e-12);
    EXPECT_DOUBLE_EQ(g.missed, 0.5 * c * c * (n - assigned));
    EXPECT_DOUBLE_EQ(g.false_tracks, 0.5 * c * c * (m - assigned));
  }
}

TEST(Gospa, NamesBadInput) {
  const std::vector<Eigen::Vector2d> one{{0.0, 0.0}}, bad{{std::nan(""), 0.0}};
  EXPECT_THROW(gospa(one, one, 0.0), InvalidInput);
  EXPECT_THROW(gospa(one, one, std::nan("")), InvalidInput);
  try {
    gospa(one, bad, 2.0);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where(), "estimates[0]");
  }
}

TEST(TrackSwitches, CountChangesOfPartnerAcrossGaps) {
  // Target 0: 4, 4, none, 7, 7 (one switch across the gap); target 1: none, 2, 3, 2 (two).
  const std::vector<std::vector<int>> partners{{4, -1}, {4, 2}, {-1, 3}, {7, 2}, {7, -1}};
  EXPECT_EQ(count_track_switches(partners), 3);
  EXPECT_EQ(count_track_switches({}), 0);
}

}  // namespace
}  // namespace mrtt
