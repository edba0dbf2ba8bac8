#pragma once
/// The planner's bookkeeping, without ROS: robot poses and liveness, one EKF per target, and
/// each planning step's assignment of the robots that are up.

#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/sim/scenario.hpp"
#include "robot_roster.hpp"
#include "target_bank.hpp"

namespace mrtt::online {

struct Plan {
  double time = 0.0;
  /// Robot indices are the scenario's (not the instance's of the robots up).
  Assignment assignment{};
  std::vector<Action> commands{};     ///< per robot: its team action; zero when idle or down
  std::vector<int> failed_robots{};   ///< down: no pose within the timeout
  std::vector<Estimate> predicted{};  ///< the estimates planned with, at time + dt
};

class Planner {
 public:
  /// `scenario` gives the robots' sensors and actions, the noise, dt, the tracker settings and
  /// the targets' priors (validated: InvalidInput).
  Planner(Scenario scenario, double pose_timeout);

  const Scenario& scenario() const { return scenario_; }
  RobotRoster& roster() { return roster_; }
  const RobotRoster& roster() const { return roster_; }
  const TargetBank& targets() const { return targets_; }

  FuseResult fuse(const TargetMeasurement& measurement) { return targets_.fuse(measurement); }

  /// Plans the step [now, now + dt] for the robots up at `now`, with the estimates predicted to
  /// now + dt, when the measurements will be taken. The first call starts the targets' clock.
  Plan plan(double now);

 private:
  Scenario scenario_;
  RobotRoster roster_;
  TargetBank targets_;
};

}  // namespace mrtt::online
