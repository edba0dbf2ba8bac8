#pragma once
/// One EKF per target, each at the time of its own last update: what a tracker knows of the
/// targets, whether it runs in the simulator or on robots (the ROS planner).

#include <Eigen/Core>
#include <span>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/model/target_motion.hpp"

namespace mrtt {

/// How the tracker predicts one target: its motion model and process noise Q, per step of dt.
struct TargetModel {
  TargetMotion motion = RandomWalk{};
  Eigen::Matrix2d process_noise = Eigen::Matrix2d::Zero();
};

/// One robot's measurement of one target at a time stamp (seconds on the bank's clock).
struct TargetObservation {
  double stamp = 0.0;
  int target = 0;
  int robot = 0;  ///< orders the measurements of one stacked update
  Observation observation{};
};

enum class FuseResult {
  fused,
  out_of_order,  ///< older than the target's estimate
  malformed,     ///< unknown target, non-finite numbers, or a value of the wrong size for its sensor
};

class TargetBank {
 public:
  /// `initial[j]` is target j's estimate at `start_time`; `dt` is the step Q is given for; the
  /// measurement noise model is the planner's.
  TargetBank(std::vector<TargetModel> models, std::vector<Estimate> initial, SensorNoise noise, double dt,
             double start_time = 0.0);

  int size() const { return static_cast<int>(estimates_.size()); }
  const Estimate& estimate(int target) const { return estimates_[static_cast<std::size_t>(target)]; }
  const std::vector<Estimate>& estimates() const { return estimates_; }
  double time(int target) const { return times_[static_cast<std::size_t>(target)]; }

  /// Target `target`'s estimate predicted to `time`, in whole steps of dt and then the rest of a
  /// step (with Q scaled to it), so that the same times give the same numbers however often the
  /// bank is asked. An estimate already at or past `time` is returned as it is.
  Estimate predicted(int target, double time) const;
  /// Every target's, in order.
  std::vector<Estimate> predicted(double time) const;

  /// Moves every estimate older than `time` forward to it (as predicted(): the same numbers).
  void predict_to(double time);

  /// What fuse() would make of this measurement now: malformed, out of order, or fused.
  FuseResult admissible(const TargetObservation& observation) const;

  /// Fuses the measurements: per target and stamp, in stamp order, one stacked EKF update
  /// (DESIGN.md §2) of the estimate predicted to that stamp, its rows ordered by robot. Returns
  /// one result per measurement, in the given order; a rejected one changes nothing.
  std::vector<FuseResult> fuse(std::span<const TargetObservation> observations);

 private:
  std::vector<TargetModel> models_;
  std::vector<Estimate> estimates_;
  SensorNoise noise_;
  double dt_;
  std::vector<double> times_;
};

}  // namespace mrtt
