#pragma once
/// The tracker of unlabelled detections: gating, association (GNN or JPDA), initiation and the
/// track life cycle (DESIGN.md §9).

#include <vector>

#include "mrtt/tracking/scan.hpp"
#include "mrtt/tracking/target_bank.hpp"
#include "mrtt/tracking/track.hpp"
#include "mrtt/tracking/association_settings.hpp"

namespace mrtt {

/// A target known before the first scan (a scenario's prior): a confirmed track at the start.
struct KnownTarget {
  Estimate estimate{};
  TargetModel model{};
};

/// What one step did besides moving the tracks.
struct TrackerStepReport {
  std::vector<int> born;     ///< ids of the tracks started
  std::vector<Track> deleted;  ///< the tracks deleted, as they were at the end of the step
  int detections = 0;        ///< in all scans
  int gnn_clusters = 0;      ///< JPDA clusters with more than max_joint_events events, associated by GNN
};

class Tracker {
 public:
  /// Validates `settings` (InvalidInput naming the field); `known` become confirmed tracks at
  /// `start_time`, with ids 0, 1, ...
  Tracker(AssociationSettings settings, const std::vector<KnownTarget>& known = {}, double start_time = 0.0);

  /// One step at `stamp` (not before the previous one): predicts every track to it, associates
  /// the scans (GNN: every scan against the same predicted tracks, then one stacked update per
  /// track; JPDA: scan after scan in robot order), starts tracks from the detections none took
  /// and applies the life cycle. Throws InvalidInput naming `stamp` or `scans[i]...`, and
  /// LimitExceeded (Limit::tracks) above settings.max_tracks; a refused step changes nothing.
  TrackerStepReport step(double stamp, const std::vector<Scan>& scans);

  /// The live tracks' estimates predicted to `time` (not before time()), as step() predicts them
  /// first: what a planner plans on before the step's scans arrive.
  std::vector<Estimate> predicted(double time) const;

  /// The live tracks (tentative and confirmed), in order of id.
  const std::vector<Track>& tracks() const { return tracks_; }
  double time() const { return time_; }
  const AssociationSettings& settings() const { return settings_; }

 private:
  struct StepOutcome;  // one step's outcome per track and per detection
  StepOutcome associate_gnn_step(const std::vector<Scan>& scans, std::vector<Estimate>& estimates) const;
  StepOutcome associate_jpda_step(const std::vector<Scan>& scans, std::vector<Estimate>& estimates,
                                  int& gnn_clusters) const;
  void start_track(const Estimate& estimate, const TargetModel& model, TrackStatus status, double stamp);

  AssociationSettings settings_;
  std::vector<Track> tracks_;
  std::vector<TargetModel> models_;  ///< one per track
  double time_;
  int next_id_ = 0;
};

}  // namespace mrtt
