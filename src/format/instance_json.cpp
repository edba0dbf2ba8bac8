#include "mrtt/format/instance_json.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrtt/error.hpp"

namespace mrtt {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

/// A JSON value with the path that leads to it, for error messages.
struct Node {
  const json& value;
  std::string path;

  Node operator[](std::size_t i) const { return {value[i], path + "[" + std::to_string(i) + "]"}; }
  Node field(const std::string& key) const { return {value.at(key), path.empty() ? key : path + "." + key}; }
  [[noreturn]] void fail(const std::string& problem) const { throw InvalidInput(path, problem); }

  void object(std::initializer_list<std::string_view> allowed) const {
    if (!value.is_object()) fail("expected an object");
    for (const auto& [key, _] : value.items())
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
        throw InvalidInput(path.empty() ? key : path + "." + key, "unknown key");
  }
  bool has(const std::string& key) const { return value.contains(key); }
  Node required(const std::string& key) const {
    if (!has(key)) fail("missing required key \"" + key + "\"");
    return field(key);
  }
  double number() const {
    if (!value.is_number()) fail("expected a number");
    return value.get<double>();
  }
  int integer() const {
    if (!value.is_number_integer()) fail("expected an integer");
    const auto v = value.get<std::int64_t>();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) fail("integer out of range");
    return static_cast<int>(v);
  }
  std::string string() const {
    if (!value.is_string()) fail("expected a string");
    return value.get<std::string>();
  }
  std::size_t array(std::size_t expected_size = 0) const {
    if (!value.is_array()) fail("expected an array");
    if (expected_size && value.size() != expected_size)
      fail("expected an array of " + std::to_string(expected_size) + " elements, got " + std::to_string(value.size()));
    return value.size();
  }
};

std::vector<Action> read_actions(const Node& node) {
  std::vector<Action> actions;
  for (std::size_t k = 0, n = node.array(); k < n; ++k) {
    const Node a = node[k];
    a.array(2);
    actions.push_back({a[0].number(), a[1].number()});
  }
  return actions;
}

DistanceNoise read_noise(const Node& node) {
  node.object({"base", "per_meter"});
  DistanceNoise noise;
  if (node.has("base")) noise.base = node.field("base").number();
  if (node.has("per_meter")) noise.per_meter = node.field("per_meter").number();
  return noise;
}

SensorKind read_sensor(const Node& node) {
  const std::string name = node.string();
  if (const auto kind = parse_sensor_kind(name)) return *kind;
  node.fail("unknown sensor \"" + name + "\" (expected range, bearing or range_bearing)");
}

RobotSpec read_robot(const Node& node) {
  node.object({"pose", "sensor", "actions"});
  RobotSpec robot;
  const Node pose = node.required("pose");
  pose.array(3);
  robot.pose = {pose[0].number(), pose[1].number(), pose[2].number()};
  if (node.has("sensor")) robot.sensor = read_sensor(node.field("sensor"));
  if (node.has("actions")) {
    robot.actions = read_actions(node.field("actions"));
    if (robot.actions.empty()) node.field("actions").fail("empty action set");
  }
  return robot;
}

Estimate read_target(const Node& node) {
  node.object({"mean", "covariance"});
  Estimate target;
  const Node mean = node.required("mean");
  mean.array(2);
  target.mean = {mean[0].number(), mean[1].number()};
  const Node cov = node.required("covariance");
  cov.array(2);
  for (std::size_t r = 0; r < 2; ++r) {
    cov[r].array(2);
    for (std::size_t c = 0; c < 2; ++c)
      target.covariance(static_cast<int>(r), static_cast<int>(c)) = cov[r][c].number();
  }
  return target;
}

Instance read_instance(const Node& root) {
  root.object({"team_size", "dt", "metric", "actions", "sensor_noise", "robots", "targets"});
  Instance instance;
  instance.actions = paper_actions();
  if (root.has("team_size")) instance.team_size = root.field("team_size").integer();
  if (root.has("dt")) instance.dt = root.field("dt").number();
  if (root.has("metric")) {
    const Node node = root.field("metric");
    const auto metric = parse_metric(node.string());
    if (!metric) node.fail("unknown metric \"" + node.string() + "\" (expected trace, logdet or max_eigenvalue)");
    instance.metric = *metric;
  }
  if (root.has("actions")) instance.actions = read_actions(root.field("actions"));
  if (root.has("sensor_noise")) {
    const Node noise = root.field("sensor_noise");
    noise.object({"range", "bearing"});
    if (noise.has("range")) instance.sensor_noise.range = read_noise(noise.field("range"));
    if (noise.has("bearing")) instance.sensor_noise.bearing = read_noise(noise.field("bearing"));
  }
  const Node robots = root.required("robots");
  for (std::size_t i = 0, n = robots.array(); i < n; ++i) instance.robots.push_back(read_robot(robots[i]));
  const Node targets = root.required("targets");
  for (std::size_t j = 0, n = targets.array(); j < n; ++j) instance.targets.push_back(read_target(targets[j]));
  validate(instance);
  return instance;
}

/// Line and column (1-based) of a byte offset, for parse errors.
std::string position(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t k = 0; k + 1 < byte; ++k) {
    if (text[k] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// nlohmann's message without its "[json.exception.kind.id] " tag and repeated position.
std::string without_prefix(const std::string& what) {
  std::string message = what.substr(what.find(']') == std::string::npos ? 0 : what.find(']') + 2);
  const auto detail = message.find(": ");
  return message.rfind("parse error", 0) == 0 && detail != std::string::npos ? message.substr(detail + 2) : message;
}

ordered_json actions_json(std::span<const Action> actions) {
  ordered_json list = ordered_json::array();
  for (const Action& a : actions) list.push_back({a.v, a.omega});
  return list;
}

ordered_json noise_json(const DistanceNoise& noise) { return {{"base", noise.base}, {"per_meter", noise.per_meter}}; }

}  // namespace

Instance parse_instance_json(std::string_view text, const std::string& source) {
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InvalidInput(source, "invalid JSON at " + position(text, e.byte) + ": " + without_prefix(e.what()));
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw InvalidInput(source, std::string("invalid JSON: ") + without_prefix(e.what()));
  }
  try {
    return read_instance(Node{root, ""});
  } catch (const InvalidInput& e) {
    throw InvalidInput(source, e.what());
  }
}

Instance read_instance_json(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InvalidInput(path.string(), "cannot open file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw InvalidInput(path.string(), "cannot read file");
  return parse_instance_json(text.str(), path.string());
}

std::string instance_to_json(const Instance& instance) {
  ordered_json robots = ordered_json::array();
  for (const RobotSpec& r : instance.robots) {
    ordered_json robot = {{"pose", {r.pose.x, r.pose.y, r.pose.theta}}, {"sensor", to_string(r.sensor)}};
    if (!r.actions.empty()) robot["actions"] = actions_json(r.actions);
    robots.push_back(std::move(robot));
  }
  ordered_json targets = ordered_json::array();
  for (const Estimate& t : instance.targets) {
    const Eigen::Matrix2d& P = t.covariance;
    targets.push_back({{"mean", {t.mean.x(), t.mean.y()}},
                       {"covariance", {{P(0, 0), P(0, 1)}, {P(1, 0), P(1, 1)}}}});
  }
  const ordered_json root = {{"team_size", instance.team_size},
                     {"dt", instance.dt},
                     {"metric", to_string(instance.metric)},
                     {"actions", actions_json(instance.actions)},
                     {"sensor_noise",
                      {{"range", noise_json(instance.sensor_noise.range)},
                       {"bearing", noise_json(instance.sensor_noise.bearing)}}},
                     {"robots", std::move(robots)},
                     {"targets", std::move(targets)}};
  return root.dump(1) + "\n";
}

}  // namespace mrtt
