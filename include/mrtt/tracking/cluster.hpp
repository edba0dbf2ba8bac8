#pragma once
/// Clusters of tracks that share gated detections: the parts of a scan's association that do
/// not interact (DESIGN.md §9).

#include <span>
#include <vector>

#include "mrtt/tracking/gating.hpp"

namespace mrtt {

/// One connected part of the bipartite gating graph: its tracks and detections (each ascending)
/// and its pairs (in the given order).
struct GatedCluster {
  std::vector<int> tracks;
  std::vector<int> detections;
  std::vector<GatedPair> pairs;
};

/// The connected parts of `pairs`, ordered by their smallest detection. Pairs with ℓ = −∞ (a track
/// that cannot be detected) join nothing.
std::vector<GatedCluster> gated_clusters(std::span<const GatedPair> pairs);

}  // namespace mrtt
