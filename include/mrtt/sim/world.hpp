#pragma once
/// The simulated world of a scenario: where the robots and targets really are. Robots execute
/// the actions they are given (unless down, by the scenario's failure schedule), targets move by
/// their own models and process noise, and robots measure what their sensing regions hold with
/// the sensors' distance-dependent noise. One seeded stream (PortableRandom) draws everything, so a seed gives the same world
/// with every compiler and standard library. The simulator and the ROS world node both run it.

#include <Eigen/Core>
#include <memory>
#include <span>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/estimation/ekf.hpp"
#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

/// The tracker's estimates at t = 0, as World draws them from the tracker's priors: each
/// target's truth plus its prior's error (given, or drawn from N(0, covariance)), with the
/// prior's covariance.
/// Validates the scenario (InvalidInput).
std::vector<Estimate> initial_estimates(const Scenario& scenario);

/// Decentralized: who measures each target, the robots whose own command claims it (robots
/// increasing), so that two groups that claimed one target unaware of each other both measure
/// it. The targets of `formed` (those of the teams every member committed to: the network's
/// assignment) come first, in that order, then the other claimed targets increasing. The
/// simulator and the ROS world node both measure in this order, so their noise draws agree.
std::vector<TeamAssignment> claiming_teams(std::span<const RobotCommand> commands, std::span<const int> formed);

class World {
 public:
  /// The scenario's step 0; validates it (InvalidInput).
  explicit World(Scenario scenario);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  const Scenario& scenario() const { return scenario_; }
  int step() const { return step_; }
  double time() const { return step_ * scenario_.dt; }
  const std::vector<Pose>& robots() const { return robots_; }
  const std::vector<Eigen::Vector2d>& targets() const { return targets_; }
  /// Whether robot `robot` is up at the current step.
  bool up(int robot) const { return !is_down(scenario_, robot, step_); }

  /// The tracker's estimates at t = 0 (initial_estimates(scenario)); drawn first from the world's stream.
  const std::vector<Estimate>& initial_estimates() const { return initial_estimates_; }

  /// Adds `failure` to the schedule, e.g. the robots an adversarial failure removes.
  void add_failure(const RobotFailure& failure) { scenario_.world.failures.push_back(failure); }

  /// One step of dt: every robot up at the new step executes `actions[i]` (robots beyond the
  /// span stay), and the targets move.
  void advance(std::span<const Action> actions);

  /// Each team's robots that are up measure the team's target from where they are now, in team
  /// order, when its true position is inside the robot's sensing region; stamped time().
  std::vector<TargetObservation> observe(std::span<const TeamAssignment> teams);

 private:
  Scenario scenario_;
  int step_ = 0;
  std::vector<Pose> robots_{};
  std::vector<Eigen::Vector2d> targets_{};
  std::vector<Estimate> initial_estimates_{};
  struct Noise;  // the random stream and the Cholesky factors of the targets' Q
  std::unique_ptr<Noise> noise_;
};

}  // namespace mrtt
