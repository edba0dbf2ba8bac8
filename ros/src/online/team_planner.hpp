#pragma once
/// The planner node's state, without ROS: which robots are up (their odometry), the library's
/// target bank and planner, and the measurements received since the last plan.

#include <optional>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/planner.hpp"
#include "mrtt/tracking/target_bank.hpp"
#include "robot_roster.hpp"

namespace mrtt::online {

struct TeamPlan {
  double time = 0.0;
  Assignment assignment{};            ///< robot indices are the scenario's
  std::vector<Action> commands{};     ///< per robot: its team action, the idle policy's, or zero when down
  std::vector<int> failed_robots{};   ///< down: no pose within the timeout
  std::vector<Estimate> predicted{};  ///< the estimates planned with, at time + dt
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
  bool has_priors() const { return !priors_.empty() || targets_.has_value(); }

  const Scenario& scenario() const { return scenario_; }
  RobotRoster& roster() { return roster_; }
  const RobotRoster& roster() const { return roster_; }
  /// None before the first plan, which starts the targets' clock.
  const std::optional<TargetBank>& targets() const { return targets_; }

  /// Keeps a measurement for the next plan, which fuses all of them in one stacked update per
  /// target and stamp. `fused` means kept; malformed and out-of-order ones are dropped.
  FuseResult receive(const TargetObservation& measurement);

  /// Plans the step [now, now + dt] for the robots up at `now`, with the estimates predicted to
  /// now + dt, when the measurements will be taken. InvalidInput before the priors.
  TeamPlan plan(double now);

 private:
  Scenario scenario_;
  RobotRoster roster_;
  mrtt::Planner planner_;
  std::vector<Estimate> priors_{};          ///< for the bank the first plan starts
  std::optional<TargetBank> targets_{};
  std::vector<TargetObservation> pending_{};
  int step_ = 0;
};

}  // namespace mrtt::online
