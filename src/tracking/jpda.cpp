#include "mrtt/tracking/jpda.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrtt {

namespace {

/// Depth-first over the joint events: detection by detection, clutter or a free gated track.
class EventWalk {
 public:
  EventWalk(const GatedCluster& cluster, long long max_events) : cluster_(cluster), max_events_(max_events) {
    options_.resize(cluster.detections.size());
    for (std::size_t p = 0; p < cluster.pairs.size(); ++p) {
      const GatedPair& pair = cluster.pairs[p];
      options_[static_cast<std::size_t>(index_of(cluster.detections, pair.detection))].push_back(
          {index_of(cluster.tracks, pair.track), p});
    }
    used_.assign(cluster.tracks.size(), false);
  }

  /// Counts the events and finds the largest log-weight; false above max_events.
  bool survey() {
    count_ = 0;
    largest_ = -std::numeric_limits<double>::infinity();
    return walk(0, 0.0, [&](double log_weight) { largest_ = std::max(largest_, log_weight); });
  }

  /// Adds every event's weight exp(log-weight − largest) to its pairs, tracks and total.
  JointMarginals marginals() {
    JointMarginals m;
    m.pair.assign(cluster_.pairs.size(), 0.0);
    std::vector<double> assigned_track(cluster_.tracks.size(), 0.0), assigned_detection(cluster_.detections.size(), 0.0);
    double total = 0.0;
    count_ = 0;
    chosen_.clear();
    walk(0, 0.0, [&](double log_weight) {
      const double w = std::exp(log_weight - largest_);
      total += w;
      for (const std::size_t p : chosen_) {
        m.pair[p] += w;
        assigned_track[static_cast<std::size_t>(index_of(cluster_.tracks, cluster_.pairs[p].track))] += w;
        assigned_detection[static_cast<std::size_t>(index_of(cluster_.detections, cluster_.pairs[p].detection))] += w;
      }
    });
    for (double& b : m.pair) b /= total;
    for (const double a : assigned_track) m.missed.push_back((total - a) / total);
    for (const double a : assigned_detection) m.clutter.push_back((total - a) / total);
    m.events = count_;
    return m;
  }

 private:
  struct Option {
    int track;
    std::size_t pair;
  };

  static int index_of(const std::vector<int>& v, int x) {
    return static_cast<int>(std::lower_bound(v.begin(), v.end(), x) - v.begin());
  }

  template <class Visit>
  bool walk(std::size_t k, double log_weight, const Visit& visit) {
    if (k == options_.size()) {
      if (++count_ > max_events_) return false;
      visit(log_weight);
      return true;
    }
    if (!walk(k + 1, log_weight, visit)) return false;  // detection k is clutter
    for (const Option& o : options_[k]) {
      const auto t = static_cast<std::size_t>(o.track);
      if (used_[t]) continue;
      used_[t] = true;
      chosen_.push_back(o.pair);
      const bool within = walk(k + 1, log_weight + cluster_.pairs[o.pair].ratio, visit);
      chosen_.pop_back();
      used_[t] = false;
      if (!within) return false;
    }
    return true;
  }

  const GatedCluster& cluster_;
  long long max_events_;
  std::vector<std::vector<Option>> options_;
  std::vector<bool> used_;
  std::vector<std::size_t> chosen_;
  long long count_ = 0;
  double largest_ = 0.0;
};

}  // namespace

std::optional<JointMarginals> joint_marginals(const GatedCluster& cluster, long long max_events) {
  EventWalk walk(cluster, max_events);
  if (!walk.survey()) return std::nullopt;
  return walk.marginals();
}

Estimate pda_update(const Estimate& predicted, const PredictedMeasurement& m, std::span<const Measurement> innovations,
                    std::span<const double> probabilities, double missed_probability) {
  const Eigen::Matrix2d& P = predicted.covariance;
  const Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, 2> K = P * m.H.transpose() * m.S_inverse;
  Measurement combined = Measurement::Zero(m.value.size());
  InnovationCovariance spread = InnovationCovariance::Zero(m.value.size(), m.value.size());
  for (std::size_t k = 0; k < innovations.size(); ++k) {
    combined += probabilities[k] * innovations[k];
    spread += probabilities[k] * innovations[k] * innovations[k].transpose();
  }
  spread -= combined * combined.transpose();
  const Eigen::Matrix2d I_KH = Eigen::Matrix2d::Identity() - K * m.H;
  const Eigen::Matrix2d updated =
      I_KH * P * I_KH.transpose() + K * m.noise_variances.asDiagonal() * K.transpose();  // one detection's P_c
  const Eigen::Matrix2d covariance =
      missed_probability * P + (1.0 - missed_probability) * updated + K * spread * K.transpose();
  return {predicted.mean + K * combined, 0.5 * (covariance + covariance.transpose())};
}

}  // namespace mrtt
