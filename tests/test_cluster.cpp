// Clusters of the gating graph against connectivity found by a flood fill.

#include "mrtt/tracking/cluster.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <set>

#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(GatedClusters, AreTheConnectedPartsOfTheGatingGraph) {
  std::mt19937_64 rng(31);
  for (int trial = 0; trial < 300; ++trial) {
    const int tracks = 1 + static_cast<int>(rng() % 6), detections = 1 + static_cast<int>(rng() % 7);
    std::vector<GatedPair> pairs = test::random_gated_pairs(rng, tracks, detections, 0.3, -2.0, 4.0);
    if (!pairs.empty() && rng() % 2) pairs.front().ratio = -std::numeric_limits<double>::infinity();
    const std::vector<GatedCluster> clusters = gated_clusters(pairs);

    // Flood fill from each detection over the finite pairs.
    const auto linked = [&](int j, int k) {
      for (const GatedPair& p : pairs)
        if (p.track == j && p.detection == k && p.ratio > -std::numeric_limits<double>::infinity()) return true;
      return false;
    };
    std::set<int> seen_detections;
    std::size_t pairs_seen = 0;
    for (const GatedCluster& c : clusters) {
      std::set<int> ds{c.detections.front()}, ts;
      for (bool grew = true; grew;) {
        grew = false;
        for (int j = 0; j < tracks; ++j)
          for (int k = 0; k < detections; ++k)
            if (linked(j, k) && (ds.count(k) || ts.count(j)) && (!ds.count(k) || !ts.count(j)))
              ds.insert(k), ts.insert(j), grew = true;
      }
      EXPECT_EQ(std::vector<int>(ds.begin(), ds.end()), c.detections);
      EXPECT_EQ(std::vector<int>(ts.begin(), ts.end()), c.tracks);
      for (const GatedPair& p : c.pairs) EXPECT_TRUE(ts.count(p.track) && ds.count(p.detection));
      pairs_seen += c.pairs.size();
      for (const int k : c.detections) EXPECT_TRUE(seen_detections.insert(k).second);
    }
    std::size_t finite = 0;
    for (const GatedPair& p : pairs) finite += p.ratio > -std::numeric_limits<double>::infinity();
    EXPECT_EQ(pairs_seen, finite);
  }
}

}  // namespace
}  // namespace mrtt
