#include "mrtt/tracking/cluster.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace mrtt {

namespace {

/// Union-find over the detections and tracks of the pairs, by dense index.
struct Partition {
  std::vector<int> parent;
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

}  // namespace

std::vector<GatedCluster> gated_clusters(std::span<const GatedPair> pairs) {
  // Dense indices: detections first, then tracks, each in ascending order.
  std::vector<int> detections, tracks;
  for (const GatedPair& p : pairs) {
    if (std::isinf(p.ratio) && p.ratio < 0.0) continue;
    detections.push_back(p.detection);
    tracks.push_back(p.track);
  }
  const auto unique_sorted = [](std::vector<int>& v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  };
  unique_sorted(detections);
  unique_sorted(tracks);
  const auto index_of = [](const std::vector<int>& v, int x) {
    return static_cast<int>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
  };
  const int d = static_cast<int>(detections.size());
  Partition partition{std::vector<int>(detections.size() + tracks.size())};
  std::iota(partition.parent.begin(), partition.parent.end(), 0);
  for (const GatedPair& p : pairs)
    if (!(std::isinf(p.ratio) && p.ratio < 0.0))
      partition.join(index_of(detections, p.detection), d + index_of(tracks, p.track));

  std::map<int, std::size_t> cluster_of_root;  // in order of first detection: detections come first
  std::vector<GatedCluster> clusters;
  for (int k = 0; k < d; ++k) {
    const auto [it, inserted] = cluster_of_root.try_emplace(partition.find(k), clusters.size());
    if (inserted) clusters.emplace_back();
    clusters[it->second].detections.push_back(detections[static_cast<std::size_t>(k)]);
  }
  for (std::size_t t = 0; t < tracks.size(); ++t)
    clusters[cluster_of_root.at(partition.find(d + static_cast<int>(t)))].tracks.push_back(tracks[t]);
  for (const GatedPair& p : pairs)
    if (!(std::isinf(p.ratio) && p.ratio < 0.0))
      clusters[cluster_of_root.at(partition.find(index_of(detections, p.detection)))].pairs.push_back(p);
  return clusters;
}

}  // namespace mrtt
