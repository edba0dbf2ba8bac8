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
#include "format/json_reader.hpp"
#include "format/model_reader.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

using detail::JsonTree;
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
  if (root.has("sensing")) instance.sensing = detail::read_sensing_region(root["sensing"], instance.sensing, is_null, detail::DetectionFields::read);
  if (root.has("unicycle"))
    instance.unicycle = root["unicycle"].choice(parse_unicycle_order, "unicycle", "move_then_turn or turn_then_move");
  const Reader robots = root.required("robots");
  for (std::size_t i = 0, n = robots.list(); i < n; ++i)
    instance.robots.push_back(detail::read_robot(robots[i], detail::read_action_list<JsonTree>, is_null, detail::DetectionFields::read));
  const Reader targets = root.required("targets");
  for (std::size_t j = 0, n = targets.list(); j < n; ++j) instance.targets.push_back(read_target(targets[j]));
  validate(instance);
  std::optional<Communication> communication;
  if (root.has("communication")) communication = read_communication(root["communication"], instance.robots.size());
  return {std::move(instance), std::move(communication)};
}

/// `read` of the JSON `text` at `path`, after checking its size; errors name `source` first.
template <typename Read>
auto read_json(std::string_view text, const std::string& source, const std::string& path, Read read,
               const InputLimits& limits = {}) {
  detail::check_input_size(static_cast<double>(text.size()), source, limits);
  return detail::read_json(text, source, path, read);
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
  if (!instance.sensing.unlimited() || !instance.sensing.detection.certain())
    root["sensing"] = detail::sensing_region_json(instance.sensing);
  if (instance.unicycle != UnicycleOrder::move_then_turn) root["unicycle"] = to_string(instance.unicycle);
  if (communication) root["communication"] = detail::communication_json(*communication);
  return root.dump(1) + "\n";
}

}  // namespace mrtt
