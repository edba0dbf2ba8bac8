#pragma once
/// Global nearest neighbour association of one scan (DESIGN.md §9).

#include <span>
#include <vector>

#include "mrtt/tracking/cluster.hpp"

namespace mrtt {

/// The assignment of detections to tracks, each at most once, that maximises the summed ℓ over the
/// assigned pairs, never assigning a pair with ℓ ≤ 0: a rectangular linear sum assignment per
/// cluster (solve_linear_assignment). Returns the track of each of the `detections` (-1: none).
std::vector<int> associate_gnn(std::span<const GatedPair> pairs, int detections);

/// The same for one cluster, writing into `track_of_detection` (indexed by detection).
void associate_gnn(const GatedCluster& cluster, std::vector<int>& track_of_detection);

}  // namespace mrtt
