// Reading scenarios from YAML with yaml-cpp. Types and structure are checked here, with the line
// of every field; the meaning (ranges, positive definiteness, cross-field rules) is checked by
// validate(Scenario), whose error paths are mapped back to the lines they came from.

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <type_traits>

#include "format/input_file.hpp"
#include "format/model_reader.hpp"
#include "format/path_reader.hpp"
#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "format/builtin_scenarios.hpp"
#include "portable_random.hpp"

namespace mrtt {

namespace {

/// A yaml-cpp tree seen through a PathReader. Scalars are text, converted here; every value read
/// records its line, for the errors that validate(Scenario) finds later.
class YamlTree {
 public:
  using Node = YAML::Node;
  using Reader = detail::PathReader<YamlTree>;
  static constexpr detail::FormatWords words{.mapping = "a mapping", .key = "field", .list = "a list",
                                             .items = "numbers", .names_the_kind = false};

  void visit(const Node& node, const std::string& path) { lines_[path] = line(node); }
  std::string where(const Node& node, const std::string& path) const {
    return std::to_string(line(node)) + (path.empty() ? "" : ": " + path);
  }

  bool is_mapping(const Node& node) const { return node.IsMap(); }
  bool is_list(const Node& node) const { return node.IsSequence(); }
  std::size_t size(const Node& node) const { return node.size(); }
  bool has(const Node& node, const std::string& key) const { return node.IsMap() && node[key]; }
  Node child(const Node& node, const std::string& key) const { return node[key]; }
  Node element(const Node& node, std::size_t i) const { return node[i]; }
  template <typename Visit>
  void for_each_key(const Node& node, Visit visit) const {
    for (const auto& item : node) visit(item.first.as<std::string>(), item.first);
  }

  double number(const Reader& value) const {
    const std::string text = scalar(value, "a number");
    double number = 0.0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), number);
    if (error != std::errc() || end != text.data() + text.size()) value.fail("expected a number, got \"" + text + "\"");
    return number;
  }
  template <typename Integer>
  Integer integer(const Reader& value) const {
    const std::string text = scalar(value, "an integer");
    Integer integer = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), integer);
    // An unsigned field (a seed) given a negative integer: say what it must be, not that it is no integer.
    if constexpr (std::is_unsigned_v<Integer>)
      if (error != std::errc() && !text.empty() && text[0] == '-' &&
          std::all_of(text.begin() + 1, text.end(), [](char c) { return c >= '0' && c <= '9'; }) && text.size() > 1)
        value.fail("must be >= 0, got " + text);
    if (error == std::errc::result_out_of_range) value.fail("integer out of range: " + text);
    if (error != std::errc() || end != text.data() + text.size()) value.fail("expected an integer, got \"" + text + "\"");
    return integer;
  }
  bool boolean(const Reader& value) const {
    const std::string text = scalar(value, "true or false");
    if (text == "true") return true;
    if (text == "false") return false;
    value.fail("expected true or false, got \"" + text + "\"");
  }
  std::string string(const Reader& value) const { return scalar(value, "a string"); }

  /// The line of `path`, or of its nearest recorded ancestor ("targets[2].process_noise[0][1]"
  /// → "targets[2].process_noise" → "targets[2]" → ...).
  int line_of(std::string path) const {
    while (!path.empty()) {
      if (const auto it = lines_.find(path); it != lines_.end()) return it->second;
      const auto cut = path.find_last_of(".[");
      path.erase(cut == std::string::npos ? 0 : cut);
    }
    return 1;
  }

 private:
  static int line(const Node& node) { return std::max(node.Mark().line, 0) + 1; }
  static std::string scalar(const Reader& value, const char* what) {
    if (!value.node().IsScalar()) value.fail(std::string("expected ") + what);
    return value.node().Scalar();
  }

  std::map<std::string, int> lines_;
};

using Field = YamlTree::Reader;

/// The nodes of a YAML document with every alias expanded, from the parser's events, without
/// expanding anything: an anchored node's count is kept, so an alias costs a lookup and a list
/// shared 10⁴ times is measured in one pass. Refuses nesting deeper than max_input_nesting (block
/// nesting; flow nesting is refused before, from the text).
class ExpandedSize final : public YAML::EventHandler {
 public:
  explicit ExpandedSize(const std::string& source) : source_(source) {}
  double nodes() const { return nodes_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t anchor) override { leaf(anchor); }
  void OnAlias(const YAML::Mark&, YAML::anchor_t anchor) override { add(anchor < expanded_.size() ? expanded_[anchor] : 1.0); }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t anchor, const std::string&) override { leaf(anchor); }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor, YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Collection {
    YAML::anchor_t anchor;
    double nodes;
  };

  void add(double nodes) { (open_.empty() ? nodes_ : open_.back().nodes) += nodes; }
  void record(YAML::anchor_t anchor, double nodes) {
    if (anchor == YAML::NullAnchor) return;
    if (expanded_.size() <= anchor) expanded_.resize(anchor + 1, 1.0);  // an alias inside its own anchor counts 1
    expanded_[anchor] = nodes;
  }
  void leaf(YAML::anchor_t anchor) { record(anchor, 1.0), add(1.0); }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (static_cast<int>(open_.size()) >= max_input_nesting)
      throw InvalidInput(source_ + ":" + std::to_string(mark.line + 1), detail::too_deep());
    open_.push_back({anchor, 1.0});
  }
  void close() {
    const Collection done = open_.back();
    open_.pop_back();
    record(done.anchor, done.nodes), add(done.nodes);
  }

  const std::string& source_;
  std::vector<double> expanded_;  ///< per anchor
  std::vector<Collection> open_;
  double nodes_ = 0.0;
};

/// About what reading one node of the expanded document costs: the reader's path of it and its
/// line, the value, and yaml-cpp's iteration (1000 robots sharing a 1000-action list, 3·10⁶
/// nodes: estimated 459 MiB, peak 471 MiB above the process's own).
constexpr double bytes_per_node = 160.0;

/// Refuses (LimitExceeded, Limit::memory_bytes) a document whose expanded nodes would need more
/// than limits.max_memory_bytes to read, before YAML::Load and the reader expand its aliases.
void check_expanded_size(std::string_view yaml, const std::string& source, const InputLimits& limits) {
  std::istringstream stream{std::string(yaml)};
  YAML::Parser parser(stream);
  ExpandedSize size(source);
  parser.HandleNextDocument(size);
  char nodes[32];
  std::snprintf(nodes, sizeof nodes, "%.3g", size.nodes());
  check_memory_limit(size.nodes() * bytes_per_node, limits.max_memory_bytes,
                     source + ": the scenario, its YAML aliases expanded, has " + nodes + " nodes, which", "need about");
}

/// A 2×2 matrix as [[a, b], [c, d]], or a scalar s for s·I.
Eigen::Matrix2d read_matrix2(const Field& field) {
  if (field.node().IsScalar()) return field.number() * Eigen::Matrix2d::Identity();
  if (!field.is_list() || field.node().size() != 2) field.fail("expected a number or a 2×2 matrix [[a, b], [c, d]]");
  return field.matrix2();
}

std::optional<TrackerMotion> parse_tracker_motion(std::string_view name) {
  if (name == "target") return TrackerMotion::target;
  if (name == "random_walk") return TrackerMotion::random_walk;
  return std::nullopt;
}

/// A list of [v, omega] pairs, or a grid {speeds: [...], turn_rates: [...]}.
std::vector<Action> read_actions(const Field& field) {
  if (field.is_mapping()) {
    field.mapping({"speeds", "turn_rates"});
    std::vector<double> speeds, turn_rates;
    const Field s = field.required("speeds"), w = field.required("turn_rates");
    for (std::size_t k = 0; k < s.list(); ++k) speeds.push_back(s[k].number());
    for (std::size_t k = 0; k < w.list(); ++k) turn_rates.push_back(w[k].number());
    return action_grid(speeds, turn_rates);
  }
  return detail::read_action_list(field);
}

/// A sensing limit given as null (`~`) is unlimited, as in the instance JSON.
bool unlimited(const Field& field) { return field.node().IsNull(); }

/// One sensor kind, or a list cycled over the robots placed at random.
std::vector<SensorKind> read_sensors(const Field& field) {
  if (!field.is_list()) return {field.choice(parse_sensor_kind, "sensor", detail::sensor_names)};
  std::vector<SensorKind> sensors;
  for (std::size_t k = 0; k < field.list(); ++k)
    sensors.push_back(field[k].choice(parse_sensor_kind, "sensor", detail::sensor_names));
  if (sensors.empty()) field.fail("empty list of sensors");
  return sensors;
}

std::vector<RobotSpec> read_robots(const Field& field, const Scenario& scenario) {
  std::vector<RobotSpec> robots;
  if (field.is_mapping()) {  // a count, placed uniformly at random
    field.mapping({"count", "sensor", "max_range", "fov"});
    const int count = field.required("count").integer<int>();
    if (count < 1 || count > 100000) field["count"].fail("must be in [1, 100000], got " + std::to_string(count));
    const std::vector<SensorKind> sensors =
        field.has("sensor") ? read_sensors(field["sensor"]) : std::vector{SensorKind::range_bearing};
    std::optional<double> max_range, fov;  // the whole team's; none: the scenario's shared limits
    if (field.has("max_range")) max_range = detail::read_max_range(field["max_range"], unlimited);
    if (field.has("fov")) fov = detail::read_fov(field["fov"], unlimited);
    // Checked here, where they are written once for the whole team, rather than per robot.
    validate_sensing({max_range.value_or(SensingRegion{}.max_range), fov.value_or(SensingRegion{}.fov)}, "robots");
    detail::PortableRandom random(scenario.seed ^ 0x9e3779b97f4a7c15ULL);  // its own stream, apart from the noise
    for (int i = 0; i < count; ++i) {
      RobotSpec robot;
      robot.pose.x = random.uniform(0.0, scenario.world.width);
      robot.pose.y = random.uniform(0.0, scenario.world.height);
      robot.pose.theta = wrap_angle(random.uniform(-std::numbers::pi, std::numbers::pi));
      robot.sensor = sensors[static_cast<std::size_t>(i) % sensors.size()];
      robot.max_range = max_range;
      robot.fov = fov;
      robots.push_back(robot);
    }
    return robots;
  }
  for (std::size_t i = 0; i < field.list(); ++i) robots.push_back(detail::read_robot(field[i], read_actions, unlimited));
  return robots;
}

ScenarioTarget read_target(const Field& field) {
  const Field model_field = field.required("motion");
  const std::string model = model_field.string();
  ScenarioTarget target;
  bool position_given = field.has("position");
  if (position_given) target.position = field["position"].vector<2>();

  if (model == "random_walk") {
    field.mapping({"motion", "position", "process_noise", "initial_covariance", "initial_error", "birth", "death"});
    target.motion = RandomWalk{};
  } else if (model == "constant_velocity") {
    field.mapping({"motion", "position", "velocity", "process_noise", "initial_covariance", "initial_error", "birth", "death"});
    target.motion = ConstantVelocity{field.required("velocity").vector<2>()};
  } else if (model == "circular") {
    field.mapping({"motion", "position", "center", "turn_rate", "speed", "phase", "process_noise", "initial_covariance",
               "initial_error", "birth", "death"});
    CircularMotion circle{field.required("center").vector<2>(), field.required("turn_rate").number()};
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
    field.mapping({"motion", "position", "points", "speed", "loop", "process_noise", "initial_covariance", "initial_error", "birth", "death"});
    WaypointMotion route;
    const Field points = field.required("points");
    for (std::size_t k = 0; k < points.list(); ++k) route.points.push_back(points[k].vector<2>());
    route.speed = field.required("speed").number();
    if (field.has("loop")) route.loop = field["loop"].boolean();
    if (!position_given && !route.points.empty()) target.position = route.points.front(), position_given = true;
    target.motion = route;
  } else {
    model_field.fail("unknown motion model \"" + model + "\" (expected circular, constant_velocity, random_walk or waypoints)");
  }
  if (!position_given) field.fail("missing required field \"position\"");
  if (field.has("process_noise")) target.process_noise = read_matrix2(field["process_noise"]);
  if (field.has("birth")) target.birth = field["birth"].number();
  if (field.has("death")) target.death = field["death"].number();
  return target;
}

/// `births: {rate, region: [[x_min, y_min], [x_max, y_max]], motion, velocity, process_noise, lifetime}`.
BirthProcess read_births(const Field& field) {
  field.mapping({"rate", "region", "motion", "velocity", "process_noise", "lifetime"});
  BirthProcess births;
  births.rate = field.required("rate").number();
  const Field region = field.required("region");
  region.list(2);
  births.low = region[0].vector<2>();
  births.high = region[1].vector<2>();
  const std::string motion = field.has("motion") ? field["motion"].string() : "random_walk";
  if (motion == "constant_velocity")
    births.motion = ConstantVelocity{field.required("velocity").vector<2>()};
  else if (motion != "random_walk")
    field["motion"].fail("unknown motion model \"" + motion + "\" for births (expected random_walk or constant_velocity)");
  else if (field.has("velocity"))
    field["velocity"].fail("only a constant_velocity motion has a velocity");
  if (field.has("process_noise")) births.process_noise = read_matrix2(field["process_noise"]);
  if (field.has("lifetime")) births.lifetime = field["lifetime"].number();
  return births;
}

/// `world: {width, height, detection_probability, p_edge, clutter_rate, clutter_range, births}`.
void read_world(const Field& field, ScenarioWorld& world) {
  field.mapping({"width", "height", "detection_probability", "p_edge", "clutter_rate", "clutter_range", "births"});
  if (field.has("width")) world.width = field["width"].number();
  if (field.has("height")) world.height = field["height"].number();
  if (field.has("detection_probability")) world.detection.probability = field["detection_probability"].number();
  if (field.has("p_edge")) world.detection.edge_probability = field["p_edge"].number();
  if (field.has("clutter_rate")) world.clutter_rate = field["clutter_rate"].number();
  if (field.has("clutter_range")) world.clutter_range = field["clutter_range"].number();
  if (field.has("births")) world.births = read_births(field["births"]);
}

/// `search: {cell, expected_targets, birth_rate, find_value, horizon, max_cells}`.
SearchSettings read_search(const Field& field) {
  field.mapping({"cell", "expected_targets", "birth_rate", "find_value", "horizon", "max_cells"});
  SearchSettings search;
  if (field.has("cell")) search.cell = field["cell"].number();
  if (field.has("expected_targets")) search.expected_targets = field["expected_targets"].number();
  if (field.has("birth_rate")) search.birth_rate = field["birth_rate"].number();
  if (field.has("find_value")) search.find_value = field["find_value"].number();
  if (field.has("horizon")) search.horizon = field["horizon"].integer<int>();
  if (field.has("max_cells")) search.max_cells = field["max_cells"].integer<long long>();
  return search;
}

/// The tracker's prior of a target, given in the target's own entry (read_target checks its keys).
TargetPrior read_prior(const Field& field) {
  TargetPrior prior;
  if (field.has("initial_covariance")) prior.covariance = read_matrix2(field["initial_covariance"]);
  if (field.has("initial_error")) prior.error = field["initial_error"].vector<2>();
  return prior;
}

TrackerSettings read_tracker(const Field& field, TrackerSettings tracker) {
  field.mapping({"metric", "team_size", "algorithm", "motion", "process_noise", "association", "gate_probability", "confirm",
                 "miss_limit", "max_trace", "max_joint_events", "birth_covariance", "birth_process_noise", "gospa_cutoff",
                 "expected_information"});
  if (field.has("metric")) tracker.metric = field["metric"].choice(parse_metric, "metric", detail::metric_names);
  if (field.has("team_size")) tracker.team_size = field["team_size"].integer<int>();
  if (field.has("algorithm"))
    tracker.algorithm = field["algorithm"].choice(parse_algorithm, "algorithm", "greedy, optimal, exhaustive or random");
  if (field.has("motion")) tracker.motion = field["motion"].choice(parse_tracker_motion, "tracker motion", "target or random_walk");
  if (field.has("process_noise")) tracker.process_noise = read_matrix2(field["process_noise"]);
  if (field.has("association"))
    tracker.association = field["association"].choice(parse_scenario_association, "association", "known, gnn or jpda");
  if (field.has("gate_probability")) tracker.gate_probability = field["gate_probability"].number();
  if (field.has("confirm")) {
    const Field confirm = field["confirm"];
    confirm.list(2);
    tracker.confirm_hits = confirm[0].integer<int>();
    tracker.confirm_steps = confirm[1].integer<int>();
  }
  if (field.has("miss_limit")) tracker.miss_limit = field["miss_limit"].integer<int>();
  if (field.has("max_trace") && !unlimited(field["max_trace"])) tracker.max_trace = field["max_trace"].number();
  if (field.has("max_joint_events")) tracker.max_joint_events = field["max_joint_events"].integer<long long>();
  if (field.has("birth_covariance")) tracker.birth_covariance = read_matrix2(field["birth_covariance"]);
  if (field.has("birth_process_noise")) tracker.birth_process_noise = read_matrix2(field["birth_process_noise"]);
  if (field.has("gospa_cutoff")) tracker.gospa_cutoff = field["gospa_cutoff"].number();
  if (field.has("expected_information")) tracker.expected_information = field["expected_information"].boolean();
  return tracker;
}

/// Each entry {robot, step, recover} into scenario.world.failures, {adversarial, step} into
/// scenario.world.adversarial_failures; each checked here, under its index in this one list (after the
/// robots are read), since the two lists' own indices are not the file's.
void read_failures(const Field& field, Scenario& scenario) {
  for (std::size_t k = 0; k < field.list(); ++k) {
    const Field item = field[k];
    const std::string where = "failures[" + std::to_string(k) + "]";
    if (item.has("adversarial")) {
      item.mapping({"adversarial", "step"});
      const AdversarialFailure failure{item["adversarial"].integer<int>(), item.required("step").integer<int>()};
      validate(failure, where);
      scenario.world.adversarial_failures.push_back(failure);
      continue;
    }
    item.mapping({"robot", "step", "recover"});
    RobotFailure failure{item.required("robot").integer<int>(), item.required("step").integer<int>()};
    if (item.has("recover")) failure.recover_step = item["recover"].integer<int>();
    validate(failure, scenario.fleet.robots.size(), where);
    scenario.world.failures.push_back(failure);
  }
}

FigureSettings read_outputs(const Field& field) {
  FigureSettings outputs;
  field.mapping({"snapshot_times", "trail_seconds"});
  if (field.has("snapshot_times")) {
    const Field times = field["snapshot_times"];
    outputs.snapshot_times.clear();
    for (std::size_t k = 0; k < times.list(); ++k) outputs.snapshot_times.push_back(times[k].number());
  }
  if (field.has("trail_seconds")) outputs.trail_seconds = field["trail_seconds"].number();
  return outputs;
}

/// The radio's fields (as in the instance JSON) and
/// `partitions: [{from_step, to_step, groups: [[robot, ...], ...]}]`.
ScenarioCommunication read_communication(const Field& field, std::size_t robots) {
  field.mapping({"comm_range", "drop_probability", "hops", "max_rounds", "links", "seed", "partitions"});
  ScenarioCommunication communication;
  if (field.has("partitions")) {
    const Field partitions = field["partitions"];
    for (std::size_t k = 0; k < partitions.list(); ++k) {
      const Field item = partitions[k];
      item.mapping({"from_step", "to_step", "groups"});
      CommunicationPartition partition{item.required("from_step").integer<int>(), item.required("to_step").integer<int>(), {}};
      const Field groups = item.required("groups");
      for (std::size_t g = 0; g < groups.list(); ++g) {
        partition.groups.emplace_back();
        for (std::size_t m = 0; m < groups[g].list(); ++m) partition.groups.back().push_back(groups[g][m].integer<int>());
      }
      communication.partitions.push_back(std::move(partition));
    }
  }
  // A range spelled inf (or null, as in the instance JSON) is unlimited.
  const auto infinite = [](const Field& value) {
    return unlimited(value) || (value.node().IsScalar() && (value.node().Scalar() == "inf" || value.node().Scalar() == ".inf"));
  };
  communication.radio = detail::read_communication(field, robots, infinite);
  return communication;
}

ScenarioFile read_scenario(const Field& root, const ScenarioOverrides& overrides) {
  root.mapping({"name", "world", "dt", "steps", "seed", "actions", "sensor_noise", "robots", "targets", "tracker",
            "failures", "outputs", "sensing", "unicycle", "communication", "measure", "search"});
  Scenario scenario;
  if (root.has("name")) scenario.name = root["name"].string();
  if (root.has("world")) read_world(root["world"], scenario.world);
  if (root.has("dt")) scenario.dt = root["dt"].number();
  if (root.has("steps")) scenario.steps = root["steps"].integer<int>();
  if (root.has("seed")) scenario.seed = root["seed"].integer<std::uint64_t>();
  if (overrides.seed) scenario.seed = *overrides.seed;
  if (overrides.steps) scenario.steps = *overrides.steps;
  if (root.has("actions")) scenario.fleet.actions = read_actions(root["actions"]);
  if (root.has("sensor_noise")) scenario.fleet.sensor_noise = detail::read_sensor_noise(root["sensor_noise"], scenario.fleet.sensor_noise);
  if (root.has("sensing")) scenario.fleet.sensing = detail::read_sensing_region(root["sensing"], scenario.fleet.sensing, unlimited);
  if (root.has("measure")) scenario.fleet.measure = root["measure"].choice(parse_measure, "measure", "team or region");
  if (root.has("unicycle"))
    scenario.fleet.unicycle = root["unicycle"].choice(parse_unicycle_order, "unicycle order", "move_then_turn or turn_then_move");
  scenario.fleet.robots = read_robots(root.required("robots"), scenario);
  const Field targets = root.required("targets");
  if (root.has("tracker")) scenario.tracker = read_tracker(root["tracker"], scenario.tracker);
  for (std::size_t j = 0; j < targets.list(); ++j) {
    scenario.world.targets.push_back(read_target(targets[j]));
    scenario.tracker.priors.push_back(read_prior(targets[j]));
  }
  if (overrides.algorithm) scenario.tracker.algorithm = *overrides.algorithm;
  if (overrides.association) scenario.tracker.association = *overrides.association;
  if (root.has("failures")) read_failures(root["failures"], scenario);
  if (root.has("search")) scenario.search = read_search(root["search"]);
  if (root.has("communication")) scenario.fleet.communication = read_communication(root["communication"], scenario.fleet.robots.size());
  return {scenario, root.has("outputs") ? read_outputs(root["outputs"]) : FigureSettings{}};
}

}  // namespace

ScenarioFile parse_scenario_file(std::string_view yaml, const std::string& source, const ScenarioOverrides& overrides,
                                 const InputLimits& limits) {
  detail::check_input_size(static_cast<double>(yaml.size()), source, limits);
  detail::check_utf8(yaml, source);
  detail::check_yaml_flow_nesting(yaml, source);
  YAML::Node root;
  try {
    check_expanded_size(yaml, source, limits);
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& error) {
    throw InvalidInput(source + ":" + std::to_string(error.mark.line + 1) + ":" + std::to_string(error.mark.column + 1),
                       "YAML syntax error: " + error.msg);
  }
  YamlTree tree;
  try {
    ScenarioFile file = read_scenario(Field(tree, root, ""), overrides);
    validate(file.scenario);
    validate(file.figures, "outputs");
    return file;
  } catch (const InvalidInput& error) {
    if (!error.where().empty() && std::isdigit(static_cast<unsigned char>(error.where()[0])))
      throw InvalidInput(source + ":" + error.where(), error.problem());  // already carries its line
    throw InvalidInput(source + ":" + std::to_string(tree.line_of(error.where())) + ": " + error.where(),
                       error.problem());
  } catch (const YAML::Exception& error) {
    throw InvalidInput(source + ":" + std::to_string(error.mark.line + 1), error.msg);
  }
}

Scenario parse_scenario(std::string_view yaml, const std::string& source, const ScenarioOverrides& overrides,
                        const InputLimits& limits) {
  return parse_scenario_file(yaml, source, overrides, limits).scenario;
}

Scenario load_scenario(const std::filesystem::path& path, const ScenarioOverrides& overrides, const InputLimits& limits) {
  return parse_scenario(detail::read_input_file(path, limits), path.string(), overrides, limits);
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
