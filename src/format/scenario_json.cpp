// The resolved scenario as JSON, in the YAML format's own field names, so that it documents a
// run completely and parse_scenario reads it back (JSON is a subset of YAML).

#include <nlohmann/json.hpp>

#include "mrtt/format/scenario_yaml.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;

ordered_json vector2(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }
ordered_json matrix2(const Eigen::Matrix2d& m) {
  return {{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}};
}

ordered_json actions(const std::vector<Action>& list) {
  ordered_json out = ordered_json::array();
  for (const Action& a : list) out.push_back({a.v, a.omega});
  return out;
}

ordered_json noise(const DistanceNoise& n) { return {{"base", n.base}, {"per_meter", n.per_meter}}; }

struct MotionFields {
  ordered_json& out;
  void operator()(const RandomWalk&) const { out["motion"] = "random_walk"; }
  void operator()(const ConstantVelocity& m) const {
    out["motion"] = "constant_velocity";
    out["velocity"] = vector2(m.velocity);
  }
  void operator()(const CircularMotion& m) const {
    out["motion"] = "circular";
    out["center"] = vector2(m.center);
    out["turn_rate"] = m.turn_rate;
  }
  void operator()(const WaypointMotion& m) const {
    out["motion"] = "waypoints";
    ordered_json points = ordered_json::array();
    for (const Eigen::Vector2d& p : m.points) points.push_back(vector2(p));
    out["points"] = points;
    out["speed"] = m.speed;
    out["loop"] = m.loop;
  }
};

std::string_view tracker_motion_name(TrackerMotion motion) {
  return motion == TrackerMotion::target ? "target" : "random_walk";
}

}  // namespace

std::string to_json(const Scenario& scenario) {
  ordered_json out;
  out["name"] = scenario.name;
  out["world"] = {{"width", scenario.world_width}, {"height", scenario.world_height}};
  out["dt"] = scenario.dt;
  out["steps"] = scenario.steps;
  out["seed"] = scenario.seed;
  out["actions"] = actions(scenario.actions);
  out["sensor_noise"] = {{"range", noise(scenario.sensor_noise.range)},
                         {"bearing", noise(scenario.sensor_noise.bearing)}};
  for (const RobotSpec& robot : scenario.robots) {
    ordered_json r = {{"pose", {robot.pose.x, robot.pose.y, robot.pose.theta}}, {"sensor", to_string(robot.sensor)}};
    if (!robot.actions.empty()) r["actions"] = actions(robot.actions);
    out["robots"].push_back(r);
  }
  for (const ScenarioTarget& target : scenario.targets) {
    ordered_json t;
    std::visit(MotionFields{t}, target.motion);
    t["position"] = vector2(target.position);
    t["process_noise"] = matrix2(target.process_noise);
    t["initial_covariance"] = matrix2(target.initial_covariance);
    if (target.initial_error) t["initial_error"] = vector2(*target.initial_error);
    out["targets"].push_back(t);
  }
  ordered_json& tracker = out["tracker"];
  tracker["metric"] = to_string(scenario.tracker.metric);
  tracker["team_size"] = scenario.tracker.team_size;
  tracker["algorithm"] = to_string(scenario.tracker.algorithm);
  tracker["motion"] = tracker_motion_name(scenario.tracker.motion);
  if (scenario.tracker.process_noise) tracker["process_noise"] = matrix2(*scenario.tracker.process_noise);
  out["failures"] = ordered_json::array();
  for (const RobotFailure& f : scenario.failures) {
    ordered_json failure = {{"robot", f.robot}, {"step", f.step}};
    if (f.recover_step) failure["recover"] = *f.recover_step;
    out["failures"].push_back(failure);
  }
  out["outputs"] = {{"snapshot_times", scenario.outputs.snapshot_times},
                    {"trail_seconds", scenario.outputs.trail_seconds}};
  return out.dump(2);
}

}  // namespace mrtt
