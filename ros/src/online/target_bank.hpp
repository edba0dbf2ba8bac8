#pragma once
/// One EKF per target, each at the time of its last update: measurements are fused in stamp
/// order, predicting across the time between them.

#include <span>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/sim/scenario.hpp"
#include "target_measurement.hpp"

namespace mrtt::online {

enum class FuseResult {
  fused,
  out_of_order,  ///< older than the target's estimate (or before the clock started)
  malformed,     ///< unknown target, non-finite values, non-positive variances
};

class TargetBank {
 public:
  /// The scenario's tracker: its motion models and process noise (Q per dt seconds), and the
  /// initial estimates `initial` (one per scenario target).
  TargetBank(const Scenario& scenario, std::vector<Estimate> initial);

  /// Sets every estimate's time: the scenario's t = 0 on the caller's clock.
  void start(double time);
  bool started() const { return started_; }

  FuseResult fuse(const TargetMeasurement& measurement);

  int size() const { return static_cast<int>(estimates_.size()); }
  const Estimate& estimate(int target) const { return estimates_[target]; }
  /// Every estimate predicted to `time` (estimates already past it are returned as they are).
  std::vector<Estimate> predicted(double time) const;

 private:
  Estimate predicted(int target, double time) const;

  struct Model {
    TargetMotion motion = RandomWalk{};
    Eigen::Matrix2d process_noise = Eigen::Matrix2d::Zero();  ///< per dt
  };
  double dt_ = 0.5;
  std::vector<Model> models_{};
  std::vector<Estimate> estimates_{};
  std::vector<double> times_{};
  bool started_ = false;
};

}  // namespace mrtt::online
