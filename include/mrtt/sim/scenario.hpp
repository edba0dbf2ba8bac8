#pragma once
/// A closed-loop tracking scenario, one part per job: the world (true targets, failures), the
/// fleet, and what the tracker and planner are given (with the priors). format/scenario_yaml.hpp
/// reads and writes it, with the file's figure settings; docs/simulation.md documents it.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/assign/algorithm.hpp"
#include "mrtt/decentralized/communication.hpp"
#include "mrtt/model/target_motion.hpp"
#include "mrtt/tracking/association_settings.hpp"
#include "mrtt/tracking/planner.hpp"
#include "mrtt/tracking/search_map.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

/// A target as it really moves.
struct ScenarioTarget {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< true position at t = 0
  TargetMotion motion = RandomWalk{};                  ///< true motion, before process noise
  Eigen::Matrix2d process_noise = 1e-3 * Eigen::Matrix2d::Identity();  ///< Q per step (m²)
  /// It exists from `birth` (s; `position` is where it appears) until before `death` (s); none:
  /// from the start, to the end. Only a tracker of detections can follow targets that come and go.
  /// A target given a birth, even one at or before t = 0, is not known at the start: the tracker
  /// must find it (known_at_start).
  std::optional<double> birth{}, death{};
};

/// Targets born as a Poisson process (DESIGN.md §9): `rate` per second, each uniform in the
/// rectangle [low, high], moving by `motion` (a random walk, or a constant velocity) with
/// `process_noise`, for `lifetime` seconds (none: to the end).
struct BirthProcess {
  double rate = 0.0;
  Eigen::Vector2d low = Eigen::Vector2d::Zero(), high = Eigen::Vector2d::Zero();
  TargetMotion motion = RandomWalk{};
  Eigen::Matrix2d process_noise = 1e-3 * Eigen::Matrix2d::Identity();
  std::optional<double> lifetime{};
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
  /// p_D(r) of a target inside a robot's sensing region; the default detects every one.
  DetectionModel detection{};
  double clutter_rate = 0.0;     ///< λ: false detections per robot up and step (trackers of detections only)
  double clutter_range = 100.0;  ///< m: the clutter's range extent for a robot of unlimited range
  std::optional<BirthProcess> births{};
};

/// What a robot points its sensor at (DESIGN.md §9).
enum class Measure {
  team,    ///< its team's target only (the paper's model)
  region,  ///< every target in its sensing region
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
  Measure measure = Measure::team;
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
  /// None (`association: known`): each measurement reaches its target's filter. Given: the
  /// robots report unlabelled detections with clutter, and a Tracker (DESIGN.md §9) follows them;
  /// the targets of world.targets present at t = 0 are its confirmed tracks then, with their priors.
  std::optional<Association> association{};
  /// The tracker's track management (it is told the world's p_D, clutter rate and sensor noise).
  double gate_probability = 0.99;
  int confirm_hits = 2, confirm_steps = 3;  ///< `confirm: [M, N]`
  int miss_limit = 5;
  double max_trace = std::numeric_limits<double>::infinity();  ///< m²
  long long max_joint_events = 100000;
  Eigen::Matrix2d birth_covariance = Eigen::Matrix2d::Identity();  ///< m², added to a new track's
  /// How tracks started from detections move: a random walk of this Q per step.
  Eigen::Matrix2d birth_process_noise = 0.1 * Eigen::Matrix2d::Identity();
  double gospa_cutoff = 2.0;  ///< m: c of the GOSPA metric
  /// Whether the planner scores teams by the expected information of the world's p_D (DESIGN.md
  /// §10); false: as if every target in a region were detected (§2).
  bool expected_information = false;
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
  /// The search map the idle robots search (DESIGN.md §10); none: no map, the planner's idle policy.
  std::optional<SearchSettings> search{};
};

/// Throws InvalidInput naming the first offending field: non-finite numbers, non-positive dt or
/// world size, negative steps, no robots, no targets (and no births), priors given but not one per
/// target, fewer robots than the team size, a bound algorithm, covariances that are not symmetric
/// positive definite, failures of unknown robots, detection and track settings out of range
/// (validate(AssociationSettings), named as the scenario's fields: world.detection_probability,
/// tracker.confirm, ...), a target's death not after its birth, targets that come and go (or are
/// given a birth) without a tracker of detections, a tracker of detections in the decentralized
/// loop (issue 34), and a search map out of range (validate(SearchSettings); LimitExceeded above
/// its max_cells) or in the decentralized loop.
void validate(const Scenario& scenario);

/// One failure entry of a fleet of `robots` (InvalidInput naming `where`.robot, .step, .recover
/// or .adversarial); validate(scenario) checks every entry with these, the YAML reader each
/// entry of its `failures` list under its own index there.
void validate(const RobotFailure& failure, std::size_t robots, const std::string& where);
void validate(const AdversarialFailure& failure, const std::string& where);

/// A scenario's `tracker.association`: "known" (none), "gnn" or "jpda"; outer none: no such name.
std::optional<std::optional<Association>> parse_scenario_association(std::string_view name);
/// "known", "gnn" or "jpda".
std::string_view association_name(const std::optional<Association>& association);
/// "team" or "region", and back.
std::string_view to_string(Measure measure);
std::optional<Measure> parse_measure(std::string_view name);

/// Whether the scenario tracks from detections (`tracker.association` gnn or jpda).
inline bool tracks_detections(const Scenario& scenario) { return scenario.tracker.association.has_value(); }

/// The tracker of detections the scenario describes: its association and track management, the
/// world's p_D and clutter, the fleet's sensor noise and dt. Known association: gnn's settings.
AssociationSettings association_settings(const Scenario& scenario);

/// Whether target `target` of world.targets exists at time `time`.
bool alive(const ScenarioTarget& target, double time);
/// Whether the tracker is given the target at t = 0 (a confirmed track with its prior, with a
/// tracker of detections): it exists then and has no birth of its own.
bool known_at_start(const ScenarioTarget& target);

/// The planning instance of the scenario's robots, without targets: team size, dt, metric,
/// actions, sensor noise, sensing limits and unicycle order; with tracker.expected_information
/// also the world's p_D, as the world applies it to each robot.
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
