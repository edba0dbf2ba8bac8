#include "mrtt/tracking/tracker.hpp"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/tracking/gating.hpp"
#include "mrtt/tracking/gnn.hpp"
#include "mrtt/tracking/initiation.hpp"
#include "mrtt/tracking/jpda.hpp"
#include "shortest_number.hpp"

namespace mrtt {

namespace {

/// The tracks' means on a grid of square cells, to find the tracks a sensor can see without
/// looking at all of them: only a track whose mean is inside a scan's region has p_D > 0.
class TrackGrid {
 public:
  TrackGrid(const std::vector<Estimate>& estimates, double cell) : cell_(cell) {
    for (std::size_t j = 0; j < estimates.size(); ++j) entries_.push_back({key(estimates[j].mean), static_cast<int>(j)});
    std::sort(entries_.begin(), entries_.end());
  }

  /// Every track whose mean is within `radius` of `centre` (and some near it), ascending.
  void near(const Eigen::Vector2d& centre, double radius, std::vector<int>& found) const {
    found.clear();
    const Key low = key(centre - Eigen::Vector2d::Constant(radius)), high = key(centre + Eigen::Vector2d::Constant(radius));
    // A radius of many cells (a tiny max_range sets the cell, a large move widens the radius):
    // one pass over the entries, not one search per column of cells.
    if (static_cast<double>(high.first) - static_cast<double>(low.first) >= static_cast<double>(entries_.size())) {
      for (const auto& [cell, j] : entries_)
        if (cell.first >= low.first && cell.first <= high.first && cell.second >= low.second && cell.second <= high.second)
          found.push_back(j);
      std::sort(found.begin(), found.end());
      return;
    }
    for (long long x = low.first; x <= high.first; ++x) {
      const auto begin = std::lower_bound(entries_.begin(), entries_.end(), Entry{{x, low.second}, -1});
      const auto end = std::lower_bound(begin, entries_.end(), Entry{{x, high.second + 1}, -1});
      for (auto it = begin; it != end; ++it) found.push_back(it->second);
    }
    std::sort(found.begin(), found.end());
  }

 private:
  using Key = std::pair<long long, long long>;
  using Entry = std::pair<Key, int>;
  Key key(const Eigen::Vector2d& point) const {
    const auto cell_of = [&](double v) { return static_cast<long long>(std::floor(std::clamp(v / cell_, -1e15, 1e15))); };
    return {cell_of(point.x()), cell_of(point.y())};
  }
  double cell_;
  std::vector<Entry> entries_;
};

/// The tracks a scan may see: the one it is aimed at, if any; else through the grid for a finite
/// range (widened by how far this step's updates have moved any mean from where the grid has it),
/// else all.
void candidates(const Scan& scan, const TrackGrid& grid, double moved, const std::vector<Track>& tracks,
                std::vector<int>& found) {
  if (scan.aimed_track) {
    found.clear();
    const auto it = std::ranges::lower_bound(tracks, *scan.aimed_track, {}, &Track::id);  // ids increase
    if (it != tracks.end() && it->id == *scan.aimed_track) found.push_back(static_cast<int>(it - tracks.begin()));
  } else if (std::isfinite(scan.region.max_range)) {
    grid.near({scan.pose.x, scan.pose.y}, scan.region.max_range + moved, found);
  } else {
    found.resize(tracks.size());
    std::iota(found.begin(), found.end(), 0);
  }
}

double largest_finite_range(const std::vector<Scan>& scans) {
  double cell = 0.0;
  for (const Scan& s : scans)
    if (std::isfinite(s.region.max_range)) cell = std::max(cell, s.region.max_range);
  return cell > 0.0 ? cell : 1.0;
}

/// One scan gated against the tracks' current estimates: the pairs, the tracks' predicted
/// measurements, each pair's innovation, and what each track's p_D adds to its expectation.
struct GatedScan {
  std::vector<GatedPair> pairs;
  std::vector<Measurement> innovations;                     ///< one per pair
  std::vector<std::pair<int, PredictedMeasurement>> seen;  ///< per track with p_D > 0, ascending

  /// The innovation of one of the pairs, which are ordered by track, then detection.
  const Measurement& innovation(const GatedPair& pair) const {
    const auto it = std::lower_bound(pairs.begin(), pairs.end(), pair, [](const GatedPair& a, const GatedPair& b) {
      return std::pair(a.track, a.detection) < std::pair(b.track, b.detection);
    });
    return innovations[static_cast<std::size_t>(it - pairs.begin())];
  }
  const PredictedMeasurement& measurement(int track) const {
    return std::lower_bound(seen.begin(), seen.end(), track, [](const auto& s, int j) { return s.first < j; })->second;
  }
};

GatedScan gate_scan(const Scan& scan, const std::vector<int>& nearby, const std::vector<Estimate>& estimates,
                    const AssociationSettings& settings, std::vector<double>& expected) {
  GatedScan gated;
  const double kappa = clutter_intensity(settings, scan.sensor, scan.region);
  const double gate = chi_square_quantile(settings.gate_probability, measurement_size(scan.sensor));
  for (const int j : nearby) {
    const Estimate& estimate = estimates[static_cast<std::size_t>(j)];
    const double p_d = settings.detection.at(scan.pose, scan.region, estimate.mean);
    if (p_d <= 0.0) continue;
    expected[static_cast<std::size_t>(j)] += p_d;
    std::optional<PredictedMeasurement> m = predict_measurement(estimate, scan.sensor, scan.pose, settings.noise);
    if (!m) continue;
    for (std::size_t k = 0; k < scan.detections.size(); ++k) {
      const Measurement nu = m->innovation(scan.detections[k]);
      if (!(m->squared_distance(nu) <= gate)) continue;
      gated.pairs.push_back({j, static_cast<int>(k), log_likelihood_ratio(p_d, m->log_density(nu), kappa)});
      gated.innovations.push_back(nu);
    }
    gated.seen.emplace_back(j, std::move(*m));
  }
  return gated;
}

std::vector<std::size_t> robot_order(const std::vector<Scan>& scans) {
  std::vector<std::size_t> order(scans.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scans[a].robot < scans[b].robot; });
  return order;
}

/// The detections of a scan inside no track's gate: only these start tracks, so that a second,
/// noisier detection of a tracked target (another target's in the same gate, or clutter beside
/// it) does not start a duplicate the next scans keep alive.
std::vector<int> outside_every_gate(const GatedScan& gated, std::size_t detections) {
  std::vector<char> gated_detection(detections, 0);
  for (const GatedPair& pair : gated.pairs) gated_detection[static_cast<std::size_t>(pair.detection)] = 1;
  std::vector<int> left;
  for (std::size_t k = 0; k < detections; ++k)
    if (!gated_detection[k]) left.push_back(static_cast<int>(k));
  return left;
}

/// Estimates a new or tentative track may duplicate: one whose mean lies in the 2-D gate of
/// another's, d² = Δᵀ(P₁ + P₂)⁻¹Δ ≤ γ, is taken for the same target seen twice (two robots'
/// detections of one newcomer, or a tracked target's detection outside its track's gate).
class DuplicateFinder {
 public:
  DuplicateFinder(double gate, std::vector<Estimate> entries) : gate_(gate), entries_(std::move(entries)) {
    std::ranges::sort(entries_, {}, [](const Estimate& e) { return e.mean.x(); });
    for (const Estimate& e : entries_) widest_ = std::max(widest_, e.covariance.trace());
  }

  void add(const Estimate& estimate) {
    const auto at = std::ranges::upper_bound(entries_, estimate.mean.x(), {}, [](const Estimate& e) { return e.mean.x(); });
    entries_.insert(at, estimate);
    widest_ = std::max(widest_, estimate.covariance.trace());
  }

  bool duplicates(const Estimate& estimate) const {
    // |Δx|² ≤ d²·λ_max(P₁ + P₂) ≤ γ·tr(P₁ + P₂): only that window of means can be in the gate.
    const double reach = std::sqrt(gate_ * (estimate.covariance.trace() + widest_));
    const auto mean_x = [](const Estimate& e) { return e.mean.x(); };
    const auto begin = std::ranges::lower_bound(entries_, estimate.mean.x() - reach, {}, mean_x);
    for (auto it = begin; it != entries_.end() && it->mean.x() <= estimate.mean.x() + reach; ++it) {
      const Eigen::Vector2d gap = estimate.mean - it->mean;
      if (gap.dot((estimate.covariance + it->covariance).inverse() * gap) <= gate_) return true;
    }
    return false;
  }

 private:
  double gate_;
  double widest_ = 0.0;  ///< the largest covariance trace added
  std::vector<Estimate> entries_;  ///< ascending in the mean's x
};

}  // namespace

struct Tracker::StepOutcome {
  std::vector<int> detected;             ///< per track: the scans that detected it
  std::vector<double> expected;          ///< per track: Σ p_D over the scans
  std::vector<std::vector<int>> leftover;  ///< per scan (in the given order): detections outside every gate
};

Tracker::Tracker(AssociationSettings settings, const std::vector<KnownTarget>& known, double start_time)
    : settings_(std::move(settings)), time_(start_time) {
  validate(settings_);
  if (!std::isfinite(start_time)) throw InvalidInput("start_time", "is not finite");
  for (std::size_t j = 0; j < known.size(); ++j) {
    const std::string where = "known[" + std::to_string(j) + "]";
    if (!known[j].estimate.mean.allFinite()) throw InvalidInput(where + ".mean", "is not finite");
    validate_covariance(known[j].estimate.covariance, where + ".covariance");
    start_track(known[j].estimate, known[j].model, TrackStatus::confirmed, start_time);
  }
}

void Tracker::start_track(const Estimate& estimate, const TargetModel& model, TrackStatus status, double stamp) {
  Track track;
  track.id = next_id_++;
  track.status = status;
  track.estimate = estimate;
  track.hits = 1;
  track.age = 1;
  track.birth_time = stamp;
  if (track.status == TrackStatus::tentative && settings_.confirm_hits <= 1) track.status = TrackStatus::confirmed;
  tracks_.push_back(track);
  models_.push_back(model);
}

Tracker::StepOutcome Tracker::associate_gnn_step(const std::vector<Scan>& scans, std::vector<Estimate>& estimates) const {
  const std::size_t n = estimates.size();
  StepOutcome a{std::vector<int>(n, 0), std::vector<double>(n, 0.0), std::vector<std::vector<int>>(scans.size())};
  const TrackGrid grid(estimates, largest_finite_range(scans));
  std::vector<std::vector<Observation>> assigned(n);  // per track, in robot order
  std::vector<int> nearby;
  for (const std::size_t i : robot_order(scans)) {
    const Scan& scan = scans[i];
    candidates(scan, grid, 0.0, tracks_, nearby);
    const GatedScan gated = gate_scan(scan, nearby, estimates, settings_, a.expected);
    const std::vector<int> track_of_detection =
        associate_gnn(gated.pairs, static_cast<int>(scan.detections.size()));
    for (std::size_t k = 0; k < track_of_detection.size(); ++k)
      if (const int j = track_of_detection[k]; j >= 0)
        assigned[static_cast<std::size_t>(j)].push_back(scan.observation(static_cast<int>(k)));
    a.leftover[i] = outside_every_gate(gated, scan.detections.size());
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (assigned[j].empty()) continue;
    estimates[j] = update(estimates[j], assigned[j], settings_.noise);  // one stacked update, as TargetBank::fuse
    a.detected[j] = static_cast<int>(assigned[j].size());
  }
  return a;
}

Tracker::StepOutcome Tracker::associate_jpda_step(const std::vector<Scan>& scans, std::vector<Estimate>& estimates,
                                                  int& gnn_clusters) const {
  const std::size_t n = estimates.size();
  StepOutcome a{std::vector<int>(n, 0), std::vector<double>(n, 0.0), std::vector<std::vector<int>>(scans.size())};
  const std::vector<Estimate> predicted = estimates;
  const TrackGrid grid(predicted, largest_finite_range(scans));
  double moved = 0.0;  // the farthest any mean has moved from the grid's in this step
  std::vector<int> nearby;
  for (const std::size_t i : robot_order(scans)) {
    const Scan& scan = scans[i];
    candidates(scan, grid, moved, tracks_, nearby);
    const GatedScan gated = gate_scan(scan, nearby, estimates, settings_, a.expected);
    std::vector<int> track_of_detection(scan.detections.size(), -1);  // of the clusters associated by GNN
    for (const GatedCluster& cluster : gated_clusters(gated.pairs)) {
      const std::optional<JointMarginals> beta = joint_marginals(cluster, settings_.max_joint_events);
      if (!beta) {
        ++gnn_clusters;
        associate_gnn(cluster, track_of_detection);
        for (const int k : cluster.detections) {
          const int j = track_of_detection[static_cast<std::size_t>(k)];
          if (j < 0) continue;
          const Observation z = scan.observation(k);
          estimates[static_cast<std::size_t>(j)] = update(estimates[static_cast<std::size_t>(j)], {&z, 1}, settings_.noise);
          ++a.detected[static_cast<std::size_t>(j)];
        }
      } else {
        for (std::size_t t = 0; t < cluster.tracks.size(); ++t) {
          const int j = cluster.tracks[t];
          std::vector<Measurement> innovations;
          std::vector<double> probabilities;
          for (std::size_t p = 0; p < cluster.pairs.size(); ++p) {
            if (cluster.pairs[p].track != j) continue;
            innovations.push_back(gated.innovation(cluster.pairs[p]));
            probabilities.push_back(beta->pair[p]);
          }
          Estimate& estimate = estimates[static_cast<std::size_t>(j)];
          estimate = pda_update(estimate, gated.measurement(j), innovations, probabilities, beta->missed[t]);
          if (beta->missed[t] <= 0.5) ++a.detected[static_cast<std::size_t>(j)];
        }
      }
      for (const int j : cluster.tracks)
        moved = std::max(moved, (estimates[static_cast<std::size_t>(j)].mean - predicted[static_cast<std::size_t>(j)].mean).norm());
    }
    a.leftover[i] = outside_every_gate(gated, scan.detections.size());
  }
  return a;
}

std::vector<Estimate> Tracker::predicted(double time) const {
  std::vector<Estimate> estimates;
  for (const Track& t : tracks_) estimates.push_back(t.estimate);
  return TargetBank(models_, std::move(estimates), settings_.noise, settings_.dt, time_).predicted(time);
}

TrackerStepReport Tracker::step(double stamp, const std::vector<Scan>& scans) {
  if (!(stamp >= time_) || !std::isfinite(stamp))
    throw InvalidInput("stamp", "must be finite and not before the tracker's time " + std::to_string(time_) + ", got " +
                                    std::to_string(stamp));
  validate_scans(scans);
  TrackerStepReport report;
  for (const Scan& s : scans) report.detections += static_cast<int>(s.detections.size());

  std::vector<Estimate> estimates = predicted(stamp);
  const StepOutcome a = settings_.association == mrtt::Association::gnn
                            ? associate_gnn_step(scans, estimates)
                            : associate_jpda_step(scans, estimates, report.gnn_clusters);

  std::vector<Scan> ordered;
  std::vector<std::vector<int>> leftover;
  for (const std::size_t i : robot_order(scans)) {
    ordered.push_back(scans[i]);
    leftover.push_back(a.leftover[i]);
  }

  // The tracks' new state is built beside the old one, so that a refused step changes nothing.
  // The confirmed tracks, updated, are what a tentative track or a start must not duplicate.
  const double joint_gate = chi_square_quantile(settings_.gate_probability, 2);
  std::vector<Estimate> confirmed_estimates;
  for (std::size_t j = 0; j < tracks_.size(); ++j)
    if (tracks_[j].status == TrackStatus::confirmed) confirmed_estimates.push_back(estimates[j]);
  const DuplicateFinder confirmed(joint_gate, std::move(confirmed_estimates));
  std::vector<Track> kept;
  std::vector<TargetModel> kept_models;
  for (std::size_t j = 0; j < tracks_.size(); ++j) {
    Track t = tracks_[j];
    t.estimate = estimates[j];
    ++t.age;
    // A step hits a track that at least half of the detections expected of it found: with one
    // robot in reach, any detection; with several, clutter near a false track rarely does.
    if (a.detected[j] > 0 && a.detected[j] >= 0.5 * a.expected[j]) {
      ++t.hits;
      t.misses = 0;
    } else if (a.expected[j] >= 0.5) {
      ++t.misses;
    }
    if (t.status == TrackStatus::tentative && t.hits >= settings_.confirm_hits) t.status = TrackStatus::confirmed;
    const bool unconfirmable = t.status == TrackStatus::tentative && t.age >= settings_.confirm_steps;
    if (unconfirmable || t.misses >= settings_.miss_limit || !(t.estimate.covariance.trace() <= settings_.max_trace) ||
        (t.status == TrackStatus::tentative && confirmed.duplicates(t.estimate))) {
      t.status = TrackStatus::deleted;
      report.deleted.push_back(t);
    } else {
      kept.push_back(t);
      kept_models.push_back(models_[j]);
    }
  }
  const double tracks = static_cast<double>(kept.size()) + initiation_candidates(ordered, leftover);
  if (tracks > static_cast<double>(settings_.max_tracks))
    throw LimitExceeded(Limit::tracks, tracks, static_cast<double>(settings_.max_tracks),
                        "the step at " + detail::shortest_number(stamp) + " s would keep " + std::to_string(kept.size()) +
                            " tracks and could start " +
                            detail::shortest_number(tracks - static_cast<double>(kept.size())) +
                            " from the detections no track took, above the limit of " +
                            std::to_string(settings_.max_tracks) + " tracks");
  tracks_ = std::move(kept);
  models_ = std::move(kept_models);

  DuplicateFinder started(joint_gate, {});
  for (const Estimate& start :
       initiate_tracks(ordered, leftover, settings_.noise, settings_.birth_covariance, settings_.min_crossing_angle)) {
    if (confirmed.duplicates(start) || started.duplicates(start)) continue;
    started.add(start);
    report.born.push_back(next_id_);
    start_track(start, settings_.birth_model, TrackStatus::tentative, stamp);
  }
  time_ = stamp;
  return report;
}

}  // namespace mrtt
