// GNN against a brute force over every association of small scans.

#include "mrtt/tracking/gnn.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <random>

#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Gnn, MaximisesTheSummedRatioOverEveryAssociation) {
  std::mt19937_64 rng(2031);
  for (int trial = 0; trial < 2000; ++trial) {
    const int tracks = 1 + static_cast<int>(rng() % 5), detections = 1 + static_cast<int>(rng() % 6);
    const double density = trial % 3 == 0 ? 1.0 : 0.5;
    const std::vector<GatedPair> pairs = test::random_gated_pairs(rng, tracks, detections, density, -3.0, 5.0);
    std::map<std::pair<int, int>, double> ratio;
    for (const GatedPair& p : pairs) ratio[{p.track, p.detection}] = p.ratio;

    double best = 0.0;
    test::for_each_partial_matching(
        detections, tracks, [&](int j, int k) { return ratio.count({j, k}) && ratio.at({j, k}) > 0.0; },
        [&](const std::vector<int>& track_of) {
          double sum = 0.0;
          for (int k = 0; k < detections; ++k)
            if (track_of[static_cast<std::size_t>(k)] >= 0) sum += ratio.at({track_of[static_cast<std::size_t>(k)], k});
          best = std::max(best, sum);
        });

    const std::vector<int> found = associate_gnn(pairs, detections);
    ASSERT_EQ(found.size(), static_cast<std::size_t>(detections));
    double sum = 0.0;
    std::vector<bool> used(static_cast<std::size_t>(tracks), false);
    for (int k = 0; k < detections; ++k) {
      const int j = found[static_cast<std::size_t>(k)];
      if (j < 0) continue;
      ASSERT_TRUE(ratio.count({j, k})) << "an ungated pair";
      EXPECT_GT(ratio.at({j, k}), 0.0) << "a pair with ratio <= 0";
      EXPECT_FALSE(used[static_cast<std::size_t>(j)]) << "a track taken twice";
      used[static_cast<std::size_t>(j)] = true;
      sum += ratio.at({j, k});
    }
    EXPECT_NEAR(sum, best, 1e-9) << "trial " << trial;
  }
}

TEST(Gnn, LeavesEverythingOutWhenNoRatioIsPositive) {
  const std::vector<GatedPair> pairs{{0, 0, -1.0}, {1, 0, 0.0}, {0, 1, -std::numeric_limits<double>::infinity()}};
  EXPECT_EQ(associate_gnn(pairs, 3), (std::vector<int>{-1, -1, -1}));
}

}  // namespace
}  // namespace mrtt
