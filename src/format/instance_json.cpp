#include "mrtt/format/instance_json.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <utility>

#include "format/input_file.hpp"
#include "format/model_json.hpp"
#include "format/model_reader.hpp"
#include "format/path_reader.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

/// nlohmann::json seen through a PathReader.
class JsonTree {
 public:
  using Node = const json*;
  using Reader = detail::PathReader<JsonTree>;
  static constexpr detail::FormatWords words{.mapping = "an object", .key = "key", .list = "an array",
                                             .items = "elements", .names_the_kind = true};

  void visit(Node, const std::string&) {}
  std::string where(Node, const std::string& path) const { return path; }

  bool is_mapping(Node node) const { return node->is_object(); }
  bool is_list(Node node) const { return node->is_array(); }
  std::size_t size(Node node) const { return node->size(); }
  bool has(Node node, const std::string& key) const { return node->contains(key); }
  Node child(Node node, const std::string& key) const { return &node->at(key); }
  Node element(Node node, std::size_t i) const { return &(*node)[i]; }
  template <typename Visit>
  void for_each_key(Node node, Visit visit) const {
    for (const auto& [key, value] : node->items()) visit(key, &value);
  }

  double number(const Reader& value) const {
    if (!value.node()->is_number()) value.fail("expected a number");
    return value.node()->get<double>();
  }
  template <typename Integer>
  Integer integer(const Reader& value) const {
    const json& node = *value.node();
    if (!node.is_number_integer()) value.fail("expected an integer");
    // Non-negative integers are stored unsigned: read each kind as itself, so none wraps around.
    if (node.is_number_unsigned()) return in_range<Integer>(value, node.get<std::uint64_t>());
    return in_range<Integer>(value, node.get<std::int64_t>());
  }
  std::string string(const Reader& value) const {
    if (!value.node()->is_string()) value.fail("expected a string");
    return value.node()->get<std::string>();
  }

 private:
  template <typename Integer, typename Stored>
  static Integer in_range(const Reader& value, Stored stored) {
    if (!std::in_range<Integer>(stored)) value.fail("integer out of range");
    return static_cast<Integer>(stored);
  }
};

using Reader = JsonTree::Reader;

Estimate read_target(const Reader& field) {
  field.mapping({"mean", "covariance"});
  Estimate target;
  target.mean = field.required("mean").vector<2>();
  target.covariance = field.required("covariance").matrix2();
  return target;
}

/// JSON spells an unlimited sensing range or field of view null (DESIGN.md §7).
bool is_null(const Reader& field) { return field.node()->is_null(); }

/// DESIGN.md §6's communication object.
Communication read_communication(const Reader& field, std::size_t robots) {
  field.mapping({"comm_range", "drop_probability", "hops", "max_rounds", "links", "seed"});
  return detail::read_communication(field, robots, is_null);
}

InstanceFile read_instance(const Reader& root) {
  root.mapping({"team_size", "dt", "metric", "actions", "sensor_noise", "robots", "targets", "communication", "sensing",
                "unicycle"});
  Instance instance;
  instance.actions = paper_actions();
  if (root.has("team_size")) instance.team_size = root["team_size"].integer<int>();
  if (root.has("dt")) instance.dt = root["dt"].number();
  if (root.has("metric")) instance.metric = root["metric"].choice(parse_metric, "metric", detail::metric_names);
  if (root.has("actions")) instance.actions = detail::read_action_list(root["actions"]);
  if (root.has("sensor_noise")) instance.sensor_noise = detail::read_sensor_noise(root["sensor_noise"], instance.sensor_noise);
  if (root.has("sensing")) instance.sensing = detail::read_sensing_region(root["sensing"], instance.sensing, is_null);
  if (root.has("unicycle"))
    instance.unicycle = root["unicycle"].choice(parse_unicycle_order, "unicycle", "move_then_turn or turn_then_move");
  const Reader robots = root.required("robots");
  for (std::size_t i = 0, n = robots.list(); i < n; ++i)
    instance.robots.push_back(detail::read_robot(robots[i], detail::read_action_list<JsonTree>, is_null));
  const Reader targets = root.required("targets");
  for (std::size_t j = 0, n = targets.list(); j < n; ++j) instance.targets.push_back(read_target(targets[j]));
  validate(instance);
  std::optional<Communication> communication;
  if (root.has("communication")) communication = read_communication(root["communication"], instance.robots.size());
  return {std::move(instance), std::move(communication)};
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

/// `read` of the parsed `text` at `path`; every error names `source` first, then the JSON path.
template <typename Read>
auto read_json(std::string_view text, const std::string& source, const std::string& path, Read read,
               const InputLimits& limits = {}) {
  detail::check_input_size(static_cast<double>(text.size()), source, limits);
  detail::check_json_nesting(text, source);
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InvalidInput(source, "invalid JSON at " + position(text, e.byte) + ": " + without_prefix(e.what()));
  } catch (const json::exception& e) {  // e.g. a number too large for a double
    throw InvalidInput(source, std::string("invalid JSON: ") + without_prefix(e.what()));
  }
  try {
    JsonTree tree;
    return read(Reader(tree, &root, path));
  } catch (const InvalidInput& e) {  // the file goes in front of the JSON path, as error.hpp says
    const std::string where = source.empty() || e.where().empty() ? source + e.where() : source + ": " + e.where();
    throw InvalidInput(where, e.problem());
  }
}

}  // namespace

InstanceFile parse_instance_file(std::string_view text, const std::string& source, const InputLimits& limits) {
  return read_json(text, source, "", read_instance, limits);
}

Communication parse_communication_json(std::string_view text, int robots, const std::string& source) {
  return read_json(text, source, "communication",
                   [robots](const Reader& field) { return read_communication(field, static_cast<std::size_t>(robots)); });
}

InstanceFile read_instance_file(const std::filesystem::path& path, const InputLimits& limits) {
  return parse_instance_file(detail::read_input_file(path, limits), path.string(), limits);
}

Instance read_instance_json(const std::filesystem::path& path) { return read_instance_file(path).instance; }

std::string instance_to_json(const Instance& instance, const std::optional<Communication>& communication) {
  ordered_json robots = ordered_json::array();
  for (const RobotSpec& robot : instance.robots) robots.push_back(detail::robot_json(robot));
  ordered_json targets = ordered_json::array();
  for (const Estimate& t : instance.targets)
    targets.push_back({{"mean", detail::vector2_json(t.mean)}, {"covariance", detail::matrix2_json(t.covariance)}});
  ordered_json root = {{"team_size", instance.team_size},
                       {"dt", instance.dt},
                       {"metric", to_string(instance.metric)},
                       {"actions", detail::actions_json(instance.actions)},
                       {"sensor_noise", detail::sensor_noise_json(instance.sensor_noise)},
                       {"robots", std::move(robots)},
                       {"targets", std::move(targets)}};
  // Written only where they differ from the defaults, so files without them read and write as before.
  if (!instance.sensing.unlimited()) root["sensing"] = detail::sensing_region_json(instance.sensing);
  if (instance.unicycle != UnicycleOrder::move_then_turn) root["unicycle"] = to_string(instance.unicycle);
  if (communication) root["communication"] = detail::communication_json(*communication);
  return root.dump(1) + "\n";
}

}  // namespace mrtt
