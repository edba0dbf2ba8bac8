#include "mrtt/report/tracks_csv.hpp"

#include "mrtt/error.hpp"
#include "shortest_number.hpp"

namespace mrtt {

std::string tracks_csv_header() { return "step,stamp,track,status,x,y,cov_xx,cov_xy,cov_yy,target\n"; }

void append_tracks_csv(std::string& csv, int step, double stamp, std::span<const Track> tracks,
                       std::span<const int> targets) {
  if (!targets.empty() && targets.size() != tracks.size())
    throw InvalidInput("targets", "one per track, or none");
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    const Track& track = tracks[k];
    const Eigen::Vector2d& mean = track.estimate.mean;
    const Eigen::Matrix2d& p = track.estimate.covariance;
    using detail::shortest_number;
    csv += std::to_string(step) + ',' + shortest_number(stamp) + ',' + std::to_string(track.id) + ',' +
           std::string(to_string(track.status)) + ',' + shortest_number(mean.x()) + ',' + shortest_number(mean.y()) + ',' +
           shortest_number(p(0, 0)) + ',' + shortest_number(p(0, 1)) + ',' + shortest_number(p(1, 1)) + ',' +
           (targets.empty() || targets[k] < 0 ? std::string() : std::to_string(targets[k])) + '\n';
  }
}

}  // namespace mrtt
