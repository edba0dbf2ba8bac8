// The resolved scenario as JSON, in the YAML format's own field names, so that it documents a
// run completely and parse_scenario reads it back (JSON is a subset of YAML).

#include <cmath>
#include <nlohmann/json.hpp>

#include "format/model_json.hpp"
#include "mrtt/format/scenario_yaml.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;

using detail::matrix2_json;
using detail::vector2_json;

struct MotionFields {
  ordered_json& out;
  void operator()(const RandomWalk&) const { out["motion"] = "random_walk"; }
  void operator()(const ConstantVelocity& m) const {
    out["motion"] = "constant_velocity";
    out["velocity"] = vector2_json(m.velocity);
  }
  void operator()(const CircularMotion& m) const {
    out["motion"] = "circular";
    out["center"] = vector2_json(m.center);
    out["turn_rate"] = m.turn_rate;
  }
  void operator()(const WaypointMotion& m) const {
    out["motion"] = "waypoints";
    ordered_json points = ordered_json::array();
    for (const Eigen::Vector2d& p : m.points) points.push_back(vector2_json(p));
    out["points"] = points;
    out["speed"] = m.speed;
    out["loop"] = m.loop;
  }
};

std::string_view tracker_motion_name(TrackerMotion motion) {
  return motion == TrackerMotion::target ? "target" : "random_walk";
}

}  // namespace

std::string to_json(const Scenario& scenario, const FigureSettings& figures) {
  validate(scenario);  // one prior per target, among others
  ordered_json out;
  out["name"] = scenario.name;
  out["world"] = {{"width", scenario.world.width}, {"height", scenario.world.height}};
  out["dt"] = scenario.dt;
  out["steps"] = scenario.steps;
  out["seed"] = scenario.seed;
  out["actions"] = detail::actions_json(scenario.fleet.actions);
  out["sensor_noise"] = detail::sensor_noise_json(scenario.fleet.sensor_noise);
  for (const RobotSpec& robot : scenario.fleet.robots) out["robots"].push_back(detail::robot_json(robot));
  for (std::size_t j = 0; j < scenario.world.targets.size(); ++j) {
    const ScenarioTarget& target = scenario.world.targets[j];
    const TargetPrior& given = prior(scenario, j);
    ordered_json t;
    std::visit(MotionFields{t}, target.motion);
    t["position"] = vector2_json(target.position);
    t["process_noise"] = matrix2_json(target.process_noise);
    t["initial_covariance"] = matrix2_json(given.covariance);
    if (given.error) t["initial_error"] = vector2_json(*given.error);
    if (target.birth) t["birth"] = *target.birth;
    if (target.death) t["death"] = *target.death;
    out["targets"].push_back(t);
  }
  ordered_json& tracker = out["tracker"];
  tracker["metric"] = to_string(scenario.tracker.metric);
  tracker["team_size"] = scenario.tracker.team_size;
  tracker["algorithm"] = to_string(scenario.tracker.algorithm);
  tracker["motion"] = tracker_motion_name(scenario.tracker.motion);
  if (scenario.tracker.process_noise) tracker["process_noise"] = matrix2_json(*scenario.tracker.process_noise);
  if (scenario.tracker.expected_information) tracker["expected_information"] = true;  // absent: false, as before
  out["failures"] = ordered_json::array();
  for (const RobotFailure& f : scenario.world.failures) {
    ordered_json failure = {{"robot", f.robot}, {"step", f.step}};
    if (f.recover_step) failure["recover"] = *f.recover_step;
    out["failures"].push_back(failure);
  }
  for (const AdversarialFailure& f : scenario.world.adversarial_failures)
    out["failures"].push_back({{"adversarial", f.attacks}, {"step", f.step}});
  out["outputs"] = {{"snapshot_times", figures.snapshot_times},
                    {"trail_seconds", figures.trail_seconds}};
  // Written only where they differ from the defaults, so runs without them document as before.
  if (!scenario.fleet.sensing.unlimited()) out["sensing"] = detail::sensing_region_json(scenario.fleet.sensing);
  if (scenario.fleet.unicycle != UnicycleOrder::move_then_turn) out["unicycle"] = to_string(scenario.fleet.unicycle);
  if (scenario.fleet.measure != Measure::team) out["measure"] = to_string(scenario.fleet.measure);
  const DetectionModel& detection = scenario.world.detection;
  if (detection.probability != 1.0) out["world"]["detection_probability"] = detection.probability;
  if (!std::isnan(detection.edge_probability)) out["world"]["p_edge"] = detection.edge_probability;
  if (scenario.world.clutter_rate != 0.0) out["world"]["clutter_rate"] = scenario.world.clutter_rate;
  if (scenario.world.clutter_range != ScenarioWorld{}.clutter_range) out["world"]["clutter_range"] = scenario.world.clutter_range;
  if (const std::optional<BirthProcess>& births = scenario.world.births) {
    ordered_json b = {{"rate", births->rate}, {"region", {vector2_json(births->low), vector2_json(births->high)}}};
    std::visit(MotionFields{b}, births->motion);
    b["process_noise"] = matrix2_json(births->process_noise);
    if (births->lifetime) b["lifetime"] = *births->lifetime;
    out["world"]["births"] = b;
  }
  if (const TrackerSettings& t = scenario.tracker; t.association) {
    tracker["association"] = association_name(t.association);
    tracker["gate_probability"] = t.gate_probability;
    tracker["confirm"] = {t.confirm_hits, t.confirm_steps};
    tracker["miss_limit"] = t.miss_limit;
    tracker["max_trace"] = std::isfinite(t.max_trace) ? ordered_json(t.max_trace) : ordered_json(nullptr);
    tracker["max_joint_events"] = t.max_joint_events;
    tracker["birth_covariance"] = matrix2_json(t.birth_covariance);
    tracker["birth_process_noise"] = matrix2_json(t.birth_process_noise);
    tracker["gospa_cutoff"] = t.gospa_cutoff;
  }
  if (const std::optional<SearchSettings>& search = scenario.search)
    out["search"] = {{"cell", search->cell},
                     {"expected_targets", search->expected_targets},
                     {"birth_rate", search->birth_rate},
                     {"find_value", search->find_value},
                     {"horizon", search->horizon},
                     {"max_cells", search->max_cells}};
  if (scenario.fleet.communication) {
    ordered_json communication = detail::communication_json(scenario.fleet.communication->radio);
    communication["partitions"] = ordered_json::array();
    for (const CommunicationPartition& p : scenario.fleet.communication->partitions)
      communication["partitions"].push_back({{"from_step", p.from_step}, {"to_step", p.to_step}, {"groups", p.groups}});
    out["communication"] = communication;
  }
  return out.dump(2);
}

}  // namespace mrtt
