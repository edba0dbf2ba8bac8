// Reading scenarios from YAML with yaml-cpp. Types and structure are checked here, with the line
// of every field; the meaning (ranges, positive definiteness, cross-field rules) is checked by
// validate(Scenario), whose error paths are mapped back to the lines they came from.

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "format/builtin_scenarios.hpp"
#include "portable_random.hpp"

namespace mrtt {

namespace {

/// A YAML node with the path that leads to it; every field read records its line.
class Field {
 public:
  Field(YAML::Node node, std::string path, std::map<std::string, int>& lines)
      : node_(std::move(node)), path_(std::move(path)), lines_(&lines) {
    (*lines_)[path_] = line();
  }

  const std::string& path() const { return path_; }
  int line() const { return std::max(node_.Mark().line, 0) + 1; }
  [[noreturn]] void fail(const std::string& problem) const {
    throw InvalidInput(std::to_string(line()) + (path_.empty() ? "" : ": " + path_), problem);
  }

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key]; }

  /// Requires a mapping whose keys are all in `allowed`.
  void map(std::initializer_list<std::string_view> allowed) const {
    if (!node_.IsMap()) fail("expected a mapping");
    for (const auto& item : node_) {
      const auto key = item.first.as<std::string>();
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        Field(item.first, child_path(key), *lines_).fail("unknown field");
    }
  }
  Field operator[](const std::string& key) const { return {node_[key], child_path(key), *lines_}; }
  Field operator[](std::size_t i) const { return {node_[i], path_ + "[" + std::to_string(i) + "]", *lines_}; }
  Field required(const std::string& key) const {
    if (!has(key)) fail("missing required field \"" + key + "\"");
    return (*this)[key];
  }

  std::size_t sequence(std::size_t expected_size = 0) const {
    if (!node_.IsSequence()) fail("expected a list");
    if (expected_size && node_.size() != expected_size)
      fail("expected a list of " + std::to_string(expected_size) + " numbers, got " + std::to_string(node_.size()));
    return node_.size();
  }
  std::string string() const {
    if (!node_.IsScalar()) fail("expected a string");
    return node_.Scalar();
  }
  double number() const {
    const std::string text = scalar("a number");
    double value = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) fail("expected a number, got \"" + text + "\"");
    if (!std::isfinite(value)) fail("not a finite number");
    return value;
  }
  template <typename Integer>
  Integer integer() const {
    const std::string text = scalar("an integer");
    Integer value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error == std::errc::result_out_of_range) fail("integer out of range: " + text);
    if (error != std::errc() || end != text.data() + text.size()) fail("expected an integer, got \"" + text + "\"");
    return value;
  }
  bool boolean() const {
    const std::string text = scalar("true or false");
    if (text == "true") return true;
    if (text == "false") return false;
    fail("expected true or false, got \"" + text + "\"");
  }
  Eigen::Vector2d vector2() const {
    sequence(2);
    return {(*this)[0].number(), (*this)[1].number()};
  }
  /// A 2×2 matrix as [[a, b], [c, d]], or a scalar s for s·I.
  Eigen::Matrix2d matrix2() const {
    if (node_.IsScalar()) return number() * Eigen::Matrix2d::Identity();
    if (!node_.IsSequence() || node_.size() != 2) fail("expected a number or a 2×2 matrix [[a, b], [c, d]]");
    Eigen::Matrix2d m;
    for (std::size_t r = 0; r < 2; ++r) m.row(static_cast<int>(r)) = (*this)[r].vector2().transpose();
    return m;
  }
  template <typename Enum>
  Enum choice(std::optional<Enum> (*parse)(std::string_view), std::string_view options) const {
    const std::string text = string();
    const auto value = parse(text);
    if (!value) fail("unknown value \"" + text + "\" (expected " + std::string(options) + ")");
    return *value;
  }

 private:
  std::string scalar(const char* what) const {
    if (!node_.IsScalar()) fail(std::string("expected ") + what);
    return node_.Scalar();
  }
  std::string child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

  YAML::Node node_;
  std::string path_;
  std::map<std::string, int>* lines_;
};

std::optional<TrackerMotion> parse_tracker_motion(std::string_view name) {
  if (name == "target") return TrackerMotion::target;
  if (name == "random_walk") return TrackerMotion::random_walk;
  return std::nullopt;
}

/// A list of [v, omega] pairs, or a grid {speeds: [...], turn_rates: [...]}.
std::vector<Action> read_actions(const Field& field) {
  if (field.is_map()) {
    field.map({"speeds", "turn_rates"});
    std::vector<double> speeds, turn_rates;
    const Field s = field.required("speeds"), w = field.required("turn_rates");
    for (std::size_t k = 0; k < s.sequence(); ++k) speeds.push_back(s[k].number());
    for (std::size_t k = 0; k < w.sequence(); ++k) turn_rates.push_back(w[k].number());
    return action_grid(speeds, turn_rates);
  }
  std::vector<Action> actions;
  for (std::size_t k = 0; k < field.sequence(); ++k) {
    const Eigen::Vector2d a = field[k].vector2();
    actions.push_back({a.x(), a.y()});
  }
  return actions;
}

DistanceNoise read_distance_noise(const Field& field, DistanceNoise noise) {
  field.map({"base", "per_meter"});
  if (field.has("base")) noise.base = field["base"].number();
  if (field.has("per_meter")) noise.per_meter = field["per_meter"].number();
  return noise;
}

Pose read_pose(const Field& field) {
  field.sequence(3);
  return {field[0].number(), field[1].number(), field[2].number()};
}

/// One sensor kind, or a list cycled over the robots placed at random.
std::vector<SensorKind> read_sensors(const Field& field) {
  constexpr std::string_view options = "range, bearing or range_bearing";
  if (!field.is_sequence()) return {field.choice(parse_sensor_kind, options)};
  std::vector<SensorKind> sensors;
  for (std::size_t k = 0; k < field.sequence(); ++k) sensors.push_back(field[k].choice(parse_sensor_kind, options));
  if (sensors.empty()) field.fail("empty list of sensors");
  return sensors;
}

std::vector<RobotSpec> read_robots(const Field& field, const Scenario& scenario) {
  std::vector<RobotSpec> robots;
  if (field.is_map()) {  // a count, placed uniformly at random
    field.map({"count", "sensor"});
    const int count = field.required("count").integer<int>();
    if (count < 1 || count > 100000) field["count"].fail("must be in [1, 100000], got " + std::to_string(count));
    const std::vector<SensorKind> sensors =
        field.has("sensor") ? read_sensors(field["sensor"]) : std::vector{SensorKind::range_bearing};
    detail::PortableRandom random(scenario.seed ^ 0x9e3779b97f4a7c15ULL);  // its own stream, apart from the noise
    for (int i = 0; i < count; ++i) {
      RobotSpec robot;
      robot.pose.x = random.uniform(0.0, scenario.world_width);
      robot.pose.y = random.uniform(0.0, scenario.world_height);
      robot.pose.theta = wrap_angle(random.uniform(-std::numbers::pi, std::numbers::pi));
      robot.sensor = sensors[static_cast<std::size_t>(i) % sensors.size()];
      robots.push_back(robot);
    }
    return robots;
  }
  for (std::size_t i = 0; i < field.sequence(); ++i) {
    const Field item = field[i];
    item.map({"pose", "sensor", "actions"});
    RobotSpec robot;
    robot.pose = read_pose(item.required("pose"));
    if (item.has("sensor")) robot.sensor = item["sensor"].choice(parse_sensor_kind, "range, bearing or range_bearing");
    if (item.has("actions")) {
      robot.actions = read_actions(item["actions"]);
      if (robot.actions.empty()) item["actions"].fail("empty action set");
    }
    robots.push_back(robot);
  }
  return robots;
}

ScenarioTarget read_target(const Field& field) {
  const Field model_field = field.required("motion");
  const std::string model = model_field.string();
  ScenarioTarget target;
  bool position_given = field.has("position");
  if (position_given) target.position = field["position"].vector2();

  if (model == "random_walk") {
    field.map({"motion", "position", "process_noise", "initial_covariance", "initial_error"});
    target.motion = RandomWalk{};
  } else if (model == "constant_velocity") {
    field.map({"motion", "position", "velocity", "process_noise", "initial_covariance", "initial_error"});
    target.motion = ConstantVelocity{field.required("velocity").vector2()};
  } else if (model == "circular") {
    field.map({"motion", "position", "center", "turn_rate", "speed", "phase", "process_noise", "initial_covariance",
               "initial_error"});
    CircularMotion circle{field.required("center").vector2(), field.required("turn_rate").number()};
    if (position_given == field.has("speed"))
      field.fail("a circular target needs either \"position\" or \"speed\" (with an optional \"phase\")");
    if (!position_given) {  // start on the circle of radius speed / |turn rate| at angle phase
      const double speed = field["speed"].number();
      if (speed < 0.0) field["speed"].fail("must be >= 0, got " + std::to_string(speed));
      if (circle.turn_rate == 0.0) field["turn_rate"].fail("must not be 0 when the circle is given by its speed");
      const double phase = field.has("phase") ? field["phase"].number() : 0.0;
      target.position = circle.center + speed / std::abs(circle.turn_rate) * Eigen::Vector2d(std::cos(phase), std::sin(phase));
      position_given = true;
    } else if (field.has("phase")) {
      field["phase"].fail("\"phase\" goes with \"speed\", not with \"position\"");
    }
    target.motion = circle;
  } else if (model == "waypoints") {
    field.map({"motion", "position", "points", "speed", "loop", "process_noise", "initial_covariance", "initial_error"});
    WaypointMotion route;
    const Field points = field.required("points");
    for (std::size_t k = 0; k < points.sequence(); ++k) route.points.push_back(points[k].vector2());
    route.speed = field.required("speed").number();
    if (field.has("loop")) route.loop = field["loop"].boolean();
    if (!position_given && !route.points.empty()) target.position = route.points.front(), position_given = true;
    target.motion = route;
  } else {
    model_field.fail("unknown motion model \"" + model + "\" (expected circular, constant_velocity, random_walk or waypoints)");
  }
  if (!position_given) field.fail("missing required field \"position\"");
  if (field.has("process_noise")) target.process_noise = field["process_noise"].matrix2();
  if (field.has("initial_covariance")) target.initial_covariance = field["initial_covariance"].matrix2();
  if (field.has("initial_error")) target.initial_error = field["initial_error"].vector2();
  return target;
}

TrackerSettings read_tracker(const Field& field, TrackerSettings tracker) {
  field.map({"metric", "team_size", "algorithm", "motion", "process_noise"});
  if (field.has("metric")) tracker.metric = field["metric"].choice(parse_metric, "trace, logdet or max_eigenvalue");
  if (field.has("team_size")) tracker.team_size = field["team_size"].integer<int>();
  if (field.has("algorithm"))
    tracker.algorithm = field["algorithm"].choice(parse_algorithm, "greedy, optimal, exhaustive or random");
  if (field.has("motion")) tracker.motion = field["motion"].choice(parse_tracker_motion, "target or random_walk");
  if (field.has("process_noise")) tracker.process_noise = field["process_noise"].matrix2();
  return tracker;
}

std::vector<RobotFailure> read_failures(const Field& field) {
  std::vector<RobotFailure> failures;
  for (std::size_t k = 0; k < field.sequence(); ++k) {
    const Field item = field[k];
    item.map({"robot", "step", "recover"});
    RobotFailure failure{item.required("robot").integer<int>(), item.required("step").integer<int>()};
    if (item.has("recover")) failure.recover_step = item["recover"].integer<int>();
    failures.push_back(failure);
  }
  return failures;
}

ScenarioOutputs read_outputs(const Field& field, ScenarioOutputs outputs) {
  field.map({"snapshot_times", "trail_seconds"});
  if (field.has("snapshot_times")) {
    const Field times = field["snapshot_times"];
    outputs.snapshot_times.clear();
    for (std::size_t k = 0; k < times.sequence(); ++k) outputs.snapshot_times.push_back(times[k].number());
  }
  if (field.has("trail_seconds")) outputs.trail_seconds = field["trail_seconds"].number();
  return outputs;
}

Scenario read_scenario(const Field& root, const ScenarioOverrides& overrides) {
  root.map({"name", "world", "dt", "steps", "seed", "actions", "sensor_noise", "robots", "targets", "tracker",
            "failures", "outputs"});
  Scenario scenario;
  if (root.has("name")) scenario.name = root["name"].string();
  if (root.has("world")) {
    const Field world = root["world"];
    world.map({"width", "height"});
    if (world.has("width")) scenario.world_width = world["width"].number();
    if (world.has("height")) scenario.world_height = world["height"].number();
  }
  if (root.has("dt")) scenario.dt = root["dt"].number();
  if (root.has("steps")) scenario.steps = root["steps"].integer<int>();
  if (root.has("seed")) scenario.seed = root["seed"].integer<std::uint64_t>();
  if (overrides.seed) scenario.seed = *overrides.seed;
  if (overrides.steps) scenario.steps = *overrides.steps;
  if (root.has("actions")) scenario.actions = read_actions(root["actions"]);
  if (root.has("sensor_noise")) {
    const Field noise = root["sensor_noise"];
    noise.map({"range", "bearing"});
    if (noise.has("range")) scenario.sensor_noise.range = read_distance_noise(noise["range"], scenario.sensor_noise.range);
    if (noise.has("bearing"))
      scenario.sensor_noise.bearing = read_distance_noise(noise["bearing"], scenario.sensor_noise.bearing);
  }
  scenario.robots = read_robots(root.required("robots"), scenario);
  const Field targets = root.required("targets");
  for (std::size_t j = 0; j < targets.sequence(); ++j) scenario.targets.push_back(read_target(targets[j]));
  if (root.has("tracker")) scenario.tracker = read_tracker(root["tracker"], scenario.tracker);
  if (overrides.algorithm) scenario.tracker.algorithm = *overrides.algorithm;
  if (root.has("failures")) scenario.failures = read_failures(root["failures"]);
  if (root.has("outputs")) scenario.outputs = read_outputs(root["outputs"], scenario.outputs);
  return scenario;
}

/// The line of `path`, or of its nearest recorded ancestor ("targets[2].process_noise[0][1]"
/// → "targets[2].process_noise" → "targets[2]" → ...).
int line_of(std::string path, const std::map<std::string, int>& lines) {
  while (!path.empty()) {
    if (const auto it = lines.find(path); it != lines.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    path.erase(cut == std::string::npos ? 0 : cut);
  }
  return 1;
}

}  // namespace

Scenario parse_scenario(std::string_view yaml, const std::string& source, const ScenarioOverrides& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& error) {
    throw InvalidInput(source + ":" + std::to_string(error.mark.line + 1) + ":" + std::to_string(error.mark.column + 1),
                       "YAML syntax error: " + error.msg);
  }
  std::map<std::string, int> lines;
  try {
    Scenario scenario = read_scenario(Field(root, "", lines), overrides);
    validate(scenario);
    return scenario;
  } catch (const InvalidInput& error) {
    if (!error.where().empty() && std::isdigit(static_cast<unsigned char>(error.where()[0])))
      throw InvalidInput(source + ":" + error.where(), error.problem());  // already carries its line
    throw InvalidInput(source + ":" + std::to_string(line_of(error.where(), lines)) + ": " + error.where(),
                       error.problem());
  } catch (const YAML::Exception& error) {
    throw InvalidInput(source + ":" + std::to_string(error.mark.line + 1), error.msg);
  }
}

Scenario load_scenario(const std::filesystem::path& path, const ScenarioOverrides& overrides) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InvalidInput(path.string(), "cannot open file");
  std::stringstream text;
  text << file.rdbuf();
  return parse_scenario(text.str(), path.string(), overrides);
}

std::optional<std::string_view> builtin_scenario(std::string_view name) {
  for (const auto& [stem, yaml] : detail::builtin_scenarios())
    if (stem == name) return yaml;
  return std::nullopt;
}

std::vector<std::string_view> builtin_scenario_names() {
  std::vector<std::string_view> names;
  for (const auto& [stem, yaml] : detail::builtin_scenarios()) names.push_back(stem);
  return names;
}

}  // namespace mrtt
