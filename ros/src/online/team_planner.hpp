#pragma once
/// The planner node's state, without ROS: which robots are up (their odometry), the library's
/// target bank and planner, and the measurements received since the last plan. A scenario that
/// tracks detections (`association: gnn | jpda`) runs the library's Tracker on the robots' scans
/// instead of the bank, and plans over its tracks with plan_tracks, as the simulator does.

#include <optional>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/planner.hpp"
#include "mrtt/tracking/target_bank.hpp"
#include "mrtt/tracking/tracker.hpp"
#include "robot_roster.hpp"
#include "scan_queue.hpp"

namespace mrtt::online {

/// The tracks after one step of scans, at the step's stamp.
struct FusedStep {
  double stamp = 0.0;
  std::vector<Track> tracks{};
};

struct TeamPlan {
  double time = 0.0;
  Assignment assignment{};            ///< robot indices are the scenario's
  std::vector<Action> commands{};     ///< per robot: its team action, the idle policy's, or zero when down
  std::vector<int> failed_robots{};   ///< down: no pose within the timeout
  std::vector<Estimate> predicted{};  ///< the estimates planned with, at time + dt (or the tracker's time, if later)
  /// With detections: the assignment's target k is tracks[k], the tracks planned over (at the
  /// tracker's time, after the steps of scans this plan fused).
  std::vector<Track> tracks{};
  std::vector<FusedStep> fused{};  ///< the steps of scans this plan fused, in order
};

/// The tracker's counts since the start (the planner node's diagnostics).
struct ScanCounts {
  int steps = 0;      ///< steps of scans fused
  int scans = 0;      ///< scans fused
  int late = 0;       ///< dropped: their step had been fused already
};

class TeamPlanner {
 public:
  /// `scenario` gives the robots' sensors and actions, the noise, dt and the tracker settings
  /// (validated: InvalidInput); the targets' priors come from set_priors. Optimal stops at
  /// `time_limit_seconds`.
  TeamPlanner(Scenario scenario, double pose_timeout, std::optional<double> time_limit_seconds);

  /// The targets' estimates the first plan starts the bank from (validate_priors: InvalidInput);
  /// ignored once the bank started.
  void set_priors(std::vector<Estimate> priors);
  bool has_priors() const { return !priors_.empty() || targets_.has_value() || tracker_.has_value(); }

  const Scenario& scenario() const { return scenario_; }
  RobotRoster& roster() { return roster_; }
  const RobotRoster& roster() const { return roster_; }
  /// None before the first plan, which starts the targets' clock.
  const std::optional<TargetBank>& targets() const { return targets_; }

  /// Keeps a measurement for the next plan, which fuses all of them in one stacked update per
  /// target and stamp. `fused` means kept; malformed and out-of-order ones are dropped.
  FuseResult receive(const TargetObservation& measurement);

  /// With detections: keeps robot scan.robot's scan taken at `stamp` for its step (ScanQueue's
  /// rule); `late` and `duplicate` ones are dropped. InvalidInput naming the scan's field when
  /// it is malformed (validate_scans) or its robot unknown; the planner is unchanged then.
  ScanResult receive(double stamp, Scan scan);
  /// None before the first plan (which starts it), or without detections.
  const std::optional<Tracker>& tracker() const { return tracker_; }
  /// The scans of the last step fused, by robot.
  const std::vector<Scan>& last_scans() const { return last_scans_; }
  ScanCounts scan_counts() const { return {steps_fused_, scans_fused_, scans_.late()}; }

  /// Plans the step [now, now + dt] for the robots up at `now`, with the estimates predicted to
  /// now + dt, when the measurements will be taken. InvalidInput before the priors. With
  /// detections it first fuses the steps of scans ready (ScanQueue::take_ready, with the robots
  /// up), then plans over the tracks predicted to now + dt.
  TeamPlan plan(double now);

 private:
  Scenario scenario_;
  RobotRoster roster_;
  mrtt::Planner planner_;
  std::vector<Estimate> priors_{};          ///< for the bank the first plan starts
  std::optional<TargetBank> targets_{};
  std::vector<TargetObservation> pending_{};
  std::optional<Tracker> tracker_{};
  ScanQueue scans_;
  std::vector<Scan> last_scans_{};
  int steps_fused_ = 0, scans_fused_ = 0;
  int step_ = 0;

  // The plan's core over the tracker's tracks, after fusing the steps ready.
  mrtt::Plan plan_tracks(double now, std::span<const std::optional<Pose>> poses, TeamPlan& plan);
};

}  // namespace mrtt::online
