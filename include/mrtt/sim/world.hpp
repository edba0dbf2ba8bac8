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
#include "mrtt/tracking/scan.hpp"
#include "mrtt/tracking/target_bank.hpp"
#include "mrtt/tracking/tracker.hpp"

namespace mrtt {

/// The tracker's estimates at t = 0, as World draws them from the tracker's priors: each
/// target's truth plus its prior's error (given, or drawn from N(0, covariance)), with the
/// prior's covariance.
/// Validates the scenario (InvalidInput).
std::vector<Estimate> initial_estimates(const Scenario& scenario);

/// The targets present at t = 0 as a tracker of detections knows them: confirmed tracks with
/// their priors' estimates `initial` (one per scenario target; track j is the j-th known one).
/// The simulator and the ROS planner start their trackers from them.
std::vector<KnownTarget> known_tracks(const Scenario& scenario, const std::vector<Estimate>& initial);

/// Decentralized: who measures each target, the robots whose own command claims it (robots
/// increasing), so that two groups that claimed one target unaware of each other both measure
/// it. The targets of `formed` (those of the teams every member committed to: the network's
/// assignment) come first, in that order, then the other claimed targets increasing. The
/// simulator and the ROS world node both measure in this order, so their noise draws agree.
std::vector<TeamAssignment> claiming_teams(std::span<const RobotCommand> commands, std::span<const int> formed);

/// One step's unlabelled detections as the world makes them: a scan per robot up, in robot order,
/// and what the world alone knows, each detection's source.
struct WorldDetections {
  std::vector<Scan> scans{};
  std::vector<std::vector<int>> sources{};  ///< per scan and detection: the true target, -1: clutter
  int clutter = 0;                          ///< false detections in all scans
};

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
  /// Every target so far, the scenario's and those born since, alive or not.
  const std::vector<Eigen::Vector2d>& targets() const { return targets_; }
  /// Target `target`'s description (a born one's birth and death are its own).
  const ScenarioTarget& target(int target) const { return truth_[static_cast<std::size_t>(target)]; }
  /// Whether target `target` exists at the current step.
  bool alive(int target) const { return mrtt::alive(this->target(target), time()); }
  /// Whether robot `robot` is up at the current step.
  bool up(int robot) const { return !is_down(scenario_, robot, step_); }

  /// The tracker's estimates at t = 0 (initial_estimates(scenario)); drawn first from the world's stream.
  const std::vector<Estimate>& initial_estimates() const { return initial_estimates_; }

  /// Adds `failure` to the schedule, e.g. the robots an adversarial failure removes.
  void add_failure(const RobotFailure& failure) { scenario_.world.failures.push_back(failure); }

  /// One step of dt: every robot up at the new step executes `actions[i]` (robots beyond the
  /// span stay), the targets alive before and after move (one born in between appears where its
  /// description puts it), and the births process, if any, adds its Poisson count of targets.
  void advance(std::span<const Action> actions);

  /// The labelled measurements of the step, stamped time(). `measure: team`: each team's robots
  /// that are up measure the team's target (a team of target -1 measures nothing), in team
  /// order; `region`: every robot up, in order, each target in turn. Only a target alive and
  /// inside the robot's sensing region is measured, and then with probability p_D (drawn only
  /// where p_D < 1).
  std::vector<TargetObservation> observe(std::span<const TeamAssignment> teams);

  /// observe()'s measurements without their labels, each in its robot's scan, and each robot's
  /// Poisson clutter (DESIGN.md §9), drawn robot after robot once the measurements are.
  WorldDetections detect(std::span<const TeamAssignment> teams);

  /// The target alive whose position is the nearest (Mahalanobis) to `estimate`'s mean within
  /// its `gate_probability` ellipse, or -1: what a robot aiming its sensor at a track finds.
  int target_near(const Estimate& estimate, double gate_probability) const;

 private:
  Scenario scenario_;
  int step_ = 0;
  std::vector<Pose> robots_{};
  std::vector<Eigen::Vector2d> targets_{};
  std::vector<ScenarioTarget> truth_{};  ///< the scenario's targets, then those born
  std::vector<Estimate> initial_estimates_{};
  struct Noise;  // the random stream and the Cholesky factors of the targets' Q
  std::unique_ptr<Noise> noise_;
};

}  // namespace mrtt
