#pragma once
/// Brute-force oracles and random instances for the tracking core's tests (kept apart from
/// test_support.hpp while issue 29 restructures the rest; to be merged into it afterwards).

#include <functional>
#include <random>
#include <vector>

#include "mrtt/tracking/gating.hpp"

namespace mrtt::test {

/// Calls visit(track_of_detection) for every partial matching of `detections` detections to
/// `tracks` tracks (each at most once, -1: none) whose pairs all satisfy `allowed(track, detection)`.
inline void for_each_partial_matching(int detections, int tracks, const std::function<bool(int, int)>& allowed,
                                      const std::function<void(const std::vector<int>&)>& visit) {
  std::vector<int> track_of(static_cast<std::size_t>(detections), -1);
  std::vector<bool> used(static_cast<std::size_t>(tracks), false);
  std::function<void(int)> walk = [&](int k) {
    if (k == detections) return visit(track_of);
    walk(k + 1);
    for (int j = 0; j < tracks; ++j) {
      if (used[static_cast<std::size_t>(j)] || !allowed(j, k)) continue;
      used[static_cast<std::size_t>(j)] = true;
      track_of[static_cast<std::size_t>(k)] = j;
      walk(k + 1);
      track_of[static_cast<std::size_t>(k)] = -1;
      used[static_cast<std::size_t>(j)] = false;
    }
  };
  walk(0);
}

/// Random gated pairs of a small scan: each (track, detection) gated with probability
/// `density`, ratios uniform in [low, high]; ordered by track, then detection.
inline std::vector<GatedPair> random_gated_pairs(std::mt19937_64& rng, int tracks, int detections, double density,
                                                 double low, double high) {
  std::vector<GatedPair> pairs;
  std::uniform_real_distribution<double> unit(0.0, 1.0), ratio(low, high);
  for (int j = 0; j < tracks; ++j)
    for (int k = 0; k < detections; ++k)
      if (unit(rng) < density) pairs.push_back({j, k, ratio(rng)});
  return pairs;
}

}  // namespace mrtt::test
