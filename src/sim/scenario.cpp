#include "mrtt/sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

std::string indexed(const std::string& array, std::size_t i) { return array + "[" + std::to_string(i) + "]"; }

void require_finite(double value, const std::string& where) {
  if (!std::isfinite(value)) throw InvalidInput(where, "not a finite number");
}

void require_positive(double value, const std::string& where) {
  require_finite(value, where);
  if (value <= 0.0) throw InvalidInput(where, "must be > 0, got " + std::to_string(value));
}

void require_finite(const Eigen::Vector2d& v, const std::string& where) {
  require_finite(v.x(), where + "[0]");
  require_finite(v.y(), where + "[1]");
}

struct ValidateMotion {
  const std::string& where;
  void operator()(const RandomWalk&) const {}
  void operator()(const ConstantVelocity& m) const { require_finite(m.velocity, where + ".velocity"); }
  void operator()(const CircularMotion& m) const {
    require_finite(m.center, where + ".center");
    require_finite(m.turn_rate, where + ".turn_rate");
  }
  void operator()(const WaypointMotion& m) const {
    const std::size_t needed = m.loop ? 3 : 2;
    if (m.points.size() < needed)
      throw InvalidInput(where + ".points", std::string(m.loop ? "a looping" : "an open") + " route needs at least " +
                                                std::to_string(needed) + " points, got " +
                                                std::to_string(m.points.size()));
    for (std::size_t k = 0; k < m.points.size(); ++k) require_finite(m.points[k], indexed(where + ".points", k));
    require_finite(m.speed, where + ".speed");
    if (m.speed < 0.0) throw InvalidInput(where + ".speed", "must be >= 0, got " + std::to_string(m.speed));
  }
};

/// Gives the instance the world's p_D. The world's p_edge applies to robots of finite range only:
/// shared when the shared range is finite, else to each robot of its own finite range.
void plan_with_detection(Instance& instance, const DetectionModel& world) {
  instance.sensing.detection = world;
  if (std::isnan(world.edge_probability) || std::isfinite(instance.sensing.max_range)) return;
  instance.sensing.detection.edge_probability = std::numeric_limits<double>::quiet_NaN();
  for (RobotSpec& robot : instance.robots)
    if (robot.max_range && std::isfinite(*robot.max_range)) robot.edge_probability = world.edge_probability;
}

}  // namespace

Instance planning_instance(const Scenario& scenario) {
  Instance instance;
  instance.team_size = scenario.tracker.team_size;
  instance.dt = scenario.dt;
  instance.metric = scenario.tracker.metric;
  instance.actions = scenario.fleet.actions;
  instance.sensor_noise = scenario.fleet.sensor_noise;
  instance.robots = scenario.fleet.robots;
  instance.sensing = scenario.fleet.sensing;
  instance.unicycle = scenario.fleet.unicycle;
  if (scenario.tracker.expected_information) plan_with_detection(instance, scenario.world.detection);
  return instance;
}

std::optional<std::optional<Association>> parse_scenario_association(std::string_view name) {
  if (name == "known") return std::optional<Association>{};
  if (const std::optional<Association> association = parse_association(name)) return association;
  return std::nullopt;
}

std::string_view association_name(const std::optional<Association>& association) {
  return association ? to_string(*association) : "known";
}

std::string_view to_string(Measure measure) { return measure == Measure::team ? "team" : "region"; }

std::optional<Measure> parse_measure(std::string_view name) {
  if (name == "team") return Measure::team;
  if (name == "region") return Measure::region;
  return std::nullopt;
}

AssociationSettings association_settings(const Scenario& scenario) {
  const TrackerSettings& t = scenario.tracker;
  AssociationSettings s;
  s.association = t.association.value_or(Association::gnn);
  s.detection = scenario.world.detection;
  s.clutter_rate = scenario.world.clutter_rate;
  s.clutter_range = scenario.world.clutter_range;
  s.gate_probability = t.gate_probability;
  s.noise = scenario.fleet.sensor_noise;
  s.dt = scenario.dt;
  s.birth_model = {RandomWalk{}, t.birth_process_noise};
  s.birth_covariance = t.birth_covariance;
  s.confirm_hits = t.confirm_hits;
  s.confirm_steps = t.confirm_steps;
  s.miss_limit = t.miss_limit;
  s.max_trace = t.max_trace;
  s.max_joint_events = t.max_joint_events;
  return s;
}

bool alive(const ScenarioTarget& target, double time) {
  return target.birth.value_or(-std::numeric_limits<double>::infinity()) <= time &&
         time < target.death.value_or(std::numeric_limits<double>::infinity());
}

bool known_at_start(const ScenarioTarget& target) { return !target.birth && alive(target, 0.0); }

const TargetPrior& prior(const Scenario& scenario, std::size_t target) {
  static const TargetPrior default_prior{};
  return scenario.tracker.priors.empty() ? default_prior : scenario.tracker.priors[target];
}

PlannerSettings planner_settings(const Scenario& scenario) {
  PlannerSettings settings{.algorithm = scenario.tracker.algorithm, .seed = scenario.seed};
  for (const AdversarialFailure& f : scenario.world.adversarial_failures) settings.attacks = std::max(settings.attacks.value_or(0), f.attacks);
  return settings;
}

std::vector<TargetModel> tracker_models(const Scenario& scenario) {
  std::vector<TargetModel> models;
  for (const ScenarioTarget& target : scenario.world.targets) {
    const bool own_model = scenario.tracker.motion == TrackerMotion::target;
    models.push_back({own_model ? target.motion : TargetMotion{RandomWalk{}},
                      scenario.tracker.process_noise.value_or(target.process_noise)});
  }
  return models;
}

SensingRegion sensing_region(const Scenario& scenario, int robot) {
  return sensing_region(scenario.fleet.robots[static_cast<std::size_t>(robot)], scenario.fleet.sensing);
}

bool any_sensing_limit(const Scenario& scenario) {
  for (int i = 0; i < static_cast<int>(scenario.fleet.robots.size()); ++i)
    if (!sensing_region(scenario, i).unlimited()) return true;
  return false;
}

bool is_down(const Scenario& scenario, int robot, int step) {
  return std::any_of(scenario.world.failures.begin(), scenario.world.failures.end(), [&](const RobotFailure& f) {
    return f.robot == robot && f.step <= step && (!f.recover_step || step < *f.recover_step);
  });
}

namespace {

/// The decentralized closed loop's settings: the radio's, an algorithm whose robots plan for
/// themselves, and partitions of distinct robots over steps that exist.
void validate(const ScenarioCommunication& communication, const Scenario& scenario) {
  const int robots = static_cast<int>(scenario.fleet.robots.size());
  validate(communication.radio, robots);
  if (!is_decentralized(scenario.tracker.algorithm))
    throw InvalidInput("tracker.algorithm", std::string(to_string(scenario.tracker.algorithm)) +
                                                " plans for the whole team; with a communication section each robot "
                                                "plans for itself: gather, distributed-greedy or auction");
  if (!scenario.world.adversarial_failures.empty())
    throw InvalidInput("failures", "adversarial failures need a centralized tracker (no communication section)");
  for (std::size_t k = 0; k < communication.partitions.size(); ++k) {
    const CommunicationPartition& partition = communication.partitions[k];
    const std::string where = indexed("communication.partitions", k);
    if (partition.from_step < 1)
      throw InvalidInput(where + ".from_step", "must be >= 1, got " + std::to_string(partition.from_step));
    if (partition.to_step <= partition.from_step)
      throw InvalidInput(where + ".to_step", "must be after from_step " + std::to_string(partition.from_step) +
                                                 ", got " + std::to_string(partition.to_step));
    std::vector<bool> seen(static_cast<std::size_t>(robots), false);
    for (std::size_t g = 0; g < partition.groups.size(); ++g)
      for (std::size_t m = 0; m < partition.groups[g].size(); ++m) {
        const int robot = partition.groups[g][m];
        const std::string at = where + ".groups[" + std::to_string(g) + "][" + std::to_string(m) + "]";
        if (robot < 0 || robot >= robots)
          throw InvalidInput(at, "no robot " + std::to_string(robot) + " (there are " + std::to_string(robots) + ")");
        if (seen[static_cast<std::size_t>(robot)])
          throw InvalidInput(at, "robot " + std::to_string(robot) + " is in two groups");
        seen[static_cast<std::size_t>(robot)] = true;
      }
  }
}

/// validate(AssociationSettings) of the scenario's settings, its errors named by the scenario
/// fields they come from: p_D and clutter in `world`, the rest in `tracker`.
void validate_detection_settings(const Scenario& scenario) {
  try {
    validate(association_settings(scenario));
  } catch (const InvalidInput& e) {
    const std::string& field = e.where();
    const bool truth = field == "detection_probability" || field == "p_edge" || field.starts_with("clutter_");
    throw InvalidInput(field == "birth_model.process_noise" ? "tracker.birth_process_noise"
                                                            : (truth ? "world." : "tracker.") + field,
                       e.problem());
  }
  if (!(scenario.tracker.gospa_cutoff > 0.0 && std::isfinite(scenario.tracker.gospa_cutoff)))
    throw InvalidInput("tracker.gospa_cutoff", "must be finite and > 0, got " + std::to_string(scenario.tracker.gospa_cutoff));
}

void validate(const BirthProcess& births) {
  require_finite(births.rate, "world.births.rate");
  if (births.rate < 0.0) throw InvalidInput("world.births.rate", "must be >= 0, got " + std::to_string(births.rate));
  require_finite(births.low, "world.births.region[0]");
  require_finite(births.high, "world.births.region[1]");
  if (!(births.low.array() <= births.high.array()).all())
    throw InvalidInput("world.births.region", "must be [[x_min, y_min], [x_max, y_max]] with min <= max");
  if (!std::holds_alternative<RandomWalk>(births.motion) && !std::holds_alternative<ConstantVelocity>(births.motion))
    throw InvalidInput("world.births.motion", "must be random_walk or constant_velocity");
  std::visit(ValidateMotion{"world.births"}, births.motion);
  validate_covariance(births.process_noise, "world.births.process_noise");
  if (births.lifetime) require_positive(*births.lifetime, "world.births.lifetime");
}

/// Targets that come and go: a death after the birth, and a tracker that can find them.
void validate_presence(const Scenario& scenario) {
  bool comes_and_goes = scenario.world.births.has_value();
  for (std::size_t j = 0; j < scenario.world.targets.size(); ++j) {
    const ScenarioTarget& target = scenario.world.targets[j];
    const std::string where = indexed("targets", j);
    if (target.birth) require_finite(*target.birth, where + ".birth");
    if (target.death) require_finite(*target.death, where + ".death");
    if (target.birth && target.death && !(*target.death > *target.birth))
      throw InvalidInput(where + ".death", "must be after the birth at " + std::to_string(*target.birth) + " s, got " +
                                               std::to_string(*target.death));
    comes_and_goes |= target.birth.has_value() || target.death.has_value();
  }
  if (comes_and_goes && !tracks_detections(scenario))
    throw InvalidInput("tracker.association", "targets that are born or die need a tracker of detections "
                                              "(association: gnn or jpda), which finds them; known follows a fixed set");
}

}  // namespace

void validate(const RobotFailure& failure, std::size_t robots, const std::string& where) {
  if (failure.robot < 0 || static_cast<std::size_t>(failure.robot) >= robots)
    throw InvalidInput(where + ".robot", "no robot " + std::to_string(failure.robot) + " (there are " +
                                             std::to_string(robots) + ")");
  if (failure.step < 1) throw InvalidInput(where + ".step", "must be >= 1, got " + std::to_string(failure.step));
  if (failure.recover_step && *failure.recover_step <= failure.step)
    throw InvalidInput(where + ".recover", "must be after the failure step " + std::to_string(failure.step) +
                                               ", got " + std::to_string(*failure.recover_step));
}

void validate(const AdversarialFailure& failure, const std::string& where) {
  if (failure.attacks < 1) throw InvalidInput(where + ".adversarial", "must be >= 1 robots, got " + std::to_string(failure.attacks));
  if (failure.step < 1) throw InvalidInput(where + ".step", "must be >= 1, got " + std::to_string(failure.step));
}

void validate(const Scenario& scenario) {
  require_positive(scenario.world.width, "world.width");
  require_positive(scenario.world.height, "world.height");
  if (scenario.steps < 0) throw InvalidInput("steps", "must be >= 0, got " + std::to_string(scenario.steps));
  if (scenario.tracker.team_size < 1)
    throw InvalidInput("tracker.team_size", "must be >= 1, got " + std::to_string(scenario.tracker.team_size));
  if (is_bound(scenario.tracker.algorithm))
    throw InvalidInput("tracker.algorithm", std::string(to_string(scenario.tracker.algorithm)) +
                                                " is an upper bound, not an assignment robots can execute");
  if (scenario.fleet.robots.empty()) throw InvalidInput("robots", "no robots");
  try {
    validate(planning_instance(scenario));  // dt, actions, sensor noise, robot poses, team size
  } catch (const InvalidInput& e) {
    // Named where a scenario sets them: the team size in the tracker, p_D in the world.
    const std::string& where = e.where();
    if (where == "team_size") throw InvalidInput("tracker.team_size", e.problem());
    for (const char* field : {"detection_probability", "p_edge"})
      if (where.ends_with(std::string(".") + field)) throw InvalidInput(std::string("world.") + field, e.problem());
    throw;
  }

  if (scenario.world.targets.empty() && !scenario.world.births)
    throw InvalidInput("targets", "no targets (and no births)");
  for (std::size_t j = 0; j < scenario.world.targets.size(); ++j) {
    const ScenarioTarget& target = scenario.world.targets[j];
    const std::string where = indexed("targets", j);
    require_finite(target.position, where + ".position");
    std::visit(ValidateMotion{where}, target.motion);
    validate_covariance(target.process_noise, where + ".process_noise");
  }
  if (!scenario.tracker.priors.empty() && scenario.tracker.priors.size() != scenario.world.targets.size())
    throw InvalidInput("tracker.priors", "one per target: " + std::to_string(scenario.world.targets.size()) +
                                             " targets, " + std::to_string(scenario.tracker.priors.size()) + " priors");
  for (std::size_t j = 0; j < scenario.tracker.priors.size(); ++j) {
    // The scenario file gives each target's prior in its own entry, and names it there.
    const TargetPrior& prior = scenario.tracker.priors[j];
    const std::string where = indexed("targets", j);
    validate_covariance(prior.covariance, where + ".initial_covariance");
    if (prior.error) require_finite(*prior.error, where + ".initial_error");
  }
  for (std::size_t k = 0; k < scenario.world.failures.size(); ++k)
    validate(scenario.world.failures[k], scenario.fleet.robots.size(), indexed("failures", k));
  for (std::size_t k = 0; k < scenario.world.adversarial_failures.size(); ++k)
    validate(scenario.world.adversarial_failures[k], indexed("adversarial failures", k));
  validate_detection_settings(scenario);
  if (scenario.world.births) validate(*scenario.world.births);
  validate_presence(scenario);
  if (scenario.fleet.communication) {
    validate(*scenario.fleet.communication, scenario);
    if (scenario.search)
      throw InvalidInput("search", "the decentralized loop (a communication section) has no shared search map: "
                                   "each robot would need its own");
  }
  if (scenario.search) search_cell_count(scenario.world.width, scenario.world.height, *scenario.search);
}

}  // namespace mrtt
