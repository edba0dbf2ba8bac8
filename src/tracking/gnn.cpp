#include "mrtt/tracking/gnn.hpp"

#include <algorithm>

#include "mrtt/assign/lsap.hpp"

namespace mrtt {

void associate_gnn(const GatedCluster& cluster, std::vector<int>& track_of_detection) {
  const auto rows = static_cast<int>(cluster.tracks.size()), cols = static_cast<int>(cluster.detections.size());
  const auto index_of = [](const std::vector<int>& v, int x) {
    return static_cast<int>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
  };
  // Only positive ratios count, and 0 elsewhere: a full matching of maximal sum then holds an
  // optimal partial one, whose pairs are those of positive entries.
  std::vector<double> gain(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols), 0.0);
  for (const GatedPair& p : cluster.pairs) {
    double& entry = gain[static_cast<std::size_t>(index_of(cluster.tracks, p.track)) * static_cast<std::size_t>(cols) +
                         static_cast<std::size_t>(index_of(cluster.detections, p.detection))];
    entry = std::max(entry, p.ratio);
  }
  const LinearAssignment best = solve_linear_assignment(gain, rows, cols, Sense::maximize);
  for (int r = 0; r < rows; ++r) {
    const int c = best.column_of_row[static_cast<std::size_t>(r)];
    if (c < 0 || !(gain[static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) + static_cast<std::size_t>(c)] > 0.0))
      continue;
    track_of_detection[static_cast<std::size_t>(cluster.detections[static_cast<std::size_t>(c)])] =
        cluster.tracks[static_cast<std::size_t>(r)];
  }
}

std::vector<int> associate_gnn(std::span<const GatedPair> pairs, int detections) {
  std::vector<int> track_of_detection(static_cast<std::size_t>(detections), -1);
  for (const GatedCluster& cluster : gated_clusters(pairs)) associate_gnn(cluster, track_of_detection);
  return track_of_detection;
}

}  // namespace mrtt
