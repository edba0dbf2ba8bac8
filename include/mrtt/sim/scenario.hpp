#pragma once
/// A closed-loop tracking scenario, one part per job: the world (true targets, failures), the
/// fleet, and what the tracker and planner are given (with the priors). format/scenario_yaml.hpp
/// reads and writes it, with the file's figure settings; docs/simulation.md documents it.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "mrtt/decentralized/communication.hpp"
#include "mrtt/model/target_motion.hpp"
#include "mrtt/tracking/planner.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

/// A target as it really moves.
struct ScenarioTarget {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< true position at t = 0
  TargetMotion motion = RandomWalk{};                  ///< true motion, before process noise
  Eigen::Matrix2d process_noise = 1e-3 * Eigen::Matrix2d::Identity();  ///< Q per step (m²)
};

/// Robot `robot` is down from step `step` on (it stops, measures nothing, is not planned for)
/// until step `recover_step`, if given, when it rejoins the planning.
struct RobotFailure {
  int robot = 0;
  int step = 0;
  std::optional<int> recover_step{};
};

/// At step `step`, once that step's plan is made, the `attacks` robots whose loss costs the plan
/// most fail for good (an adversary who knows the plan, DESIGN.md §8): they neither act nor
/// measure from that step on, and the next steps replan without them. The worst case is exact
/// up to 10⁶ removal sets, the greedy attack's beyond.
struct AdversarialFailure {
  int attacks = 1;
  int step = 1;
};

/// What only the simulated world knows: its extent, the true targets and what happens to the
/// robots.
struct ScenarioWorld {
  double width = 20.0, height = 20.0;  ///< the world is [0, width] × [0, height] (m)
  std::vector<ScenarioTarget> targets{};
  std::vector<RobotFailure> failures{};
  /// `failures` entries {adversarial: α, step: k}; the world adds the robots they remove to
  /// its own failure schedule as the run goes.
  std::vector<AdversarialFailure> adversarial_failures{};
};

/// The team: its robots with their sensors, what they can do and how they talk.
struct ScenarioFleet {
  std::vector<RobotSpec> robots{};
  std::vector<Action> actions = paper_actions();  ///< shared action set
  SensorNoise sensor_noise{};
  SensingRegion sensing{};  ///< the robots' shared sensing limits; a robot's own max_range / fov override them
  UnicycleOrder unicycle = UnicycleOrder::move_then_turn;  ///< how robots execute an action
  /// None: one tracker for the team (centralized beliefs); given: the decentralized closed loop,
  /// with tracker.algorithm gather, distributed-greedy or auction.
  std::optional<ScenarioCommunication> communication{};
};

/// What the tracker predicts a target with.
enum class TrackerMotion {
  target,       ///< the target's own model (and process noise)
  random_walk,  ///< a mismatched random walk, to show what a wrong model costs
};

/// The tracker's belief about a target at t = 0, as a deployment would supply it.
struct TargetPrior {
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();  ///< P at t = 0
  /// Estimate minus truth at t = 0; none: drawn from N(0, covariance) with the seed.
  std::optional<Eigen::Vector2d> error{};
};

/// What the tracker and the planner are given.
struct TrackerSettings {
  Metric metric = Metric::trace;
  int team_size = 1;
  Algorithm algorithm = Algorithm::greedy;  ///< one that yields an assignment
  TrackerMotion motion = TrackerMotion::target;
  std::optional<Eigen::Matrix2d> process_noise{};  ///< the tracker's Q; none: each target's
  /// One per target of world.targets, in order; empty: every target the default prior.
  std::vector<TargetPrior> priors{};
};

/// A closed-loop run: its clock and seed, and one part per job.
struct Scenario {
  std::string name = "scenario";
  double dt = 0.5;  ///< seconds per step
  int steps = 200;
  std::uint64_t seed = 1;  ///< process and measurement noise, initial errors, random robot placement
  ScenarioWorld world{};
  ScenarioFleet fleet{};
  TrackerSettings tracker{};
};

/// Throws InvalidInput naming the first offending field: non-finite numbers, non-positive dt or
/// world size, negative steps, no robots or targets, priors given but not one per target, fewer robots
/// than the team size, a bound algorithm, covariances that are not symmetric positive definite,
/// failures of unknown robots.
void validate(const Scenario& scenario);

/// One failure entry of a fleet of `robots` (InvalidInput naming `where`.robot, .step, .recover
/// or .adversarial); validate(scenario) checks every entry with these, the YAML reader each
/// entry of its `failures` list under its own index there.
void validate(const RobotFailure& failure, std::size_t robots, const std::string& where);
void validate(const AdversarialFailure& failure, const std::string& where);

/// The planning instance of the scenario's robots, without targets: team size, dt, metric,
/// actions, sensor noise, sensing limits and unicycle order.
Instance planning_instance(const Scenario& scenario);

/// The tracker's prior of target `target` (the default one when the scenario gives none).
const TargetPrior& prior(const Scenario& scenario, std::size_t target);

/// The tracker's algorithm, with the scenario's seed; a resilient one plans for the largest α of
/// the adversarial failures.
PlannerSettings planner_settings(const Scenario& scenario);

/// How the tracker predicts each target: its own model and process noise, or the tracker's
/// random walk and Q where the scenario says so.
std::vector<TargetModel> tracker_models(const Scenario& scenario);

/// Robot `robot`'s sensing region: its own limits, else the scenario's shared ones.
SensingRegion sensing_region(const Scenario& scenario, int robot);
/// Whether any robot's sensing region is limited (the figures draw regions only then).
bool any_sensing_limit(const Scenario& scenario);

/// The failure schedule: whether robot `robot` is down at step `step`.
bool is_down(const Scenario& scenario, int robot, int step);

}  // namespace mrtt
