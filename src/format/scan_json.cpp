#include "mrtt/format/scan_json.hpp"

#include <algorithm>
#include <variant>
#include <nlohmann/json.hpp>

#include "format/input_file.hpp"
#include "format/json_reader.hpp"
#include "format/model_json.hpp"
#include "format/model_reader.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"
#include "shortest_number.hpp"

namespace mrtt {

using nlohmann::json;
using nlohmann::ordered_json;

namespace {

using detail::JsonText;
using detail::JsonTree;
using detail::read_json;
using Reader = JsonTree::Reader;


/// JSON spells an unlimited sensing range or field of view, and no max_trace, null.
bool is_null(const Reader& field) { return field.node()->is_null(); }

/// {kind, max_range, fov}: the sensor and the region it sees.
void read_sensor(const Reader& field, Scan& scan) {
  field.mapping({"kind", "max_range", "fov"});
  scan.sensor = field.required("kind").choice(parse_sensor_kind, "sensor", detail::sensor_names);
  if (field.has("max_range")) scan.region.max_range = detail::read_max_range(field["max_range"], is_null);
  if (field.has("fov")) scan.region.fov = detail::read_fov(field["fov"], is_null);
  validate_sensing(scan.region, "sensor");
}

StampedScan read_scan(const Reader& root) {
  root.mapping({"stamp", "robot", "pose", "sensor", "detections"});
  StampedScan line;
  line.stamp = root.required("stamp").number();
  Scan& scan = line.scan;
  if (root.has("robot")) scan.robot = root["robot"].integer<int>();
  const Eigen::Vector3d pose = root.required("pose").vector<3>();
  scan.pose = {pose.x(), pose.y(), pose.z()};
  read_sensor(root.required("sensor"), scan);
  const Reader detections = root.required("detections");
  const int size = measurement_size(scan.sensor);
  for (std::size_t k = 0, n = detections.list(); k < n; ++k) {
    const Reader z = detections[k];
    if (z.list() != static_cast<std::size_t>(size))
      z.fail("a " + std::string(to_string(scan.sensor)) + " sensor measures " + std::to_string(size) + " values, got " +
             std::to_string(z.list()));
    Detection detection(size);
    for (int d = 0; d < size; ++d) detection[d] = z[static_cast<std::size_t>(d)].number();
    scan.detections.push_back(detection);
  }
  return line;
}

/// {motion: random_walk | constant_velocity, velocity, process_noise}, defaulting to `model`'s.
TargetModel read_target_model(const Reader& field, TargetModel model) {
  if (field.has("motion")) {
    const std::string motion = field["motion"].string();
    if (motion == "random_walk")
      model.motion = RandomWalk{};
    else if (motion == "constant_velocity")
      model.motion = ConstantVelocity{field.required("velocity").vector<2>()};
    else
      field["motion"].fail("unknown motion model \"" + motion + "\" (expected random_walk or constant_velocity)");
  }
  if (field.has("velocity") && !std::holds_alternative<ConstantVelocity>(model.motion))
    field["velocity"].fail("only a constant_velocity motion has a velocity");
  if (field.has("process_noise")) model.process_noise = field["process_noise"].matrix2();
  return model;
}

KnownTarget read_known_target(const Reader& field, const std::string& where) {
  field.mapping({"mean", "covariance", "motion", "velocity", "process_noise"});
  KnownTarget target;
  target.estimate.mean = field.required("mean").vector<2>();
  target.estimate.covariance = field.required("covariance").matrix2();
  validate_covariance(target.estimate.covariance, where + ".covariance");
  target.model = read_target_model(field, target.model);
  return target;
}

TrackerSetup read_tracker(const Reader& root) {
  root.mapping({"association", "detection_probability", "p_edge", "clutter_rate", "clutter_range", "gate_probability",
                "sensor_noise", "dt", "birth_model", "birth_covariance", "min_crossing_angle", "confirm", "miss_limit",
                "max_trace", "max_joint_events", "max_tracks", "start_time", "targets"});
  TrackerSetup setup;
  AssociationSettings& s = setup.settings;
  if (root.has("association")) s.association = root["association"].choice(parse_association, "association", "gnn or jpda");
  if (root.has("detection_probability")) s.detection.probability = root["detection_probability"].number();
  if (root.has("p_edge")) s.detection.edge_probability = root["p_edge"].number();
  if (root.has("clutter_rate")) s.clutter_rate = root["clutter_rate"].number();
  if (root.has("clutter_range")) s.clutter_range = root["clutter_range"].number();
  if (root.has("gate_probability")) s.gate_probability = root["gate_probability"].number();
  if (root.has("sensor_noise")) s.noise = detail::read_sensor_noise(root["sensor_noise"], s.noise);
  if (root.has("dt")) s.dt = root["dt"].number();
  if (root.has("birth_model")) {
    root["birth_model"].mapping({"motion", "velocity", "process_noise"});
    s.birth_model = read_target_model(root["birth_model"], s.birth_model);
  }
  if (root.has("birth_covariance")) s.birth_covariance = root["birth_covariance"].matrix2();
  if (root.has("min_crossing_angle")) s.min_crossing_angle = root["min_crossing_angle"].number();
  if (root.has("confirm")) {
    const Reader confirm = root["confirm"];
    confirm.list(2);
    s.confirm_hits = confirm[0].integer<int>();
    s.confirm_steps = confirm[1].integer<int>();
  }
  if (root.has("miss_limit")) s.miss_limit = root["miss_limit"].integer<int>();
  if (root.has("max_trace") && !is_null(root["max_trace"])) s.max_trace = root["max_trace"].number();
  if (root.has("max_joint_events")) s.max_joint_events = root["max_joint_events"].integer<long long>();
  if (root.has("max_tracks")) s.max_tracks = root["max_tracks"].integer<long long>();
  validate(s);  // its fields are named as the keys are
  if (root.has("start_time")) setup.start_time = root["start_time"].number();
  if (root.has("targets")) {
    const Reader targets = root["targets"];
    for (std::size_t j = 0, n = targets.list(); j < n; ++j)
      setup.known.push_back(read_known_target(targets[j], "targets[" + std::to_string(j) + "]"));
  }
  return setup;
}

}  // namespace

std::vector<ScanStep> parse_scans_jsonl(std::string_view text, const std::string& source, const InputLimits& limits) {
  detail::check_input_size(static_cast<double>(text.size()), source, limits);
  detail::check_utf8(text, source);
  std::vector<ScanStep> steps;
  int line_number = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    const std::string where = source + ":" + std::to_string(line_number);
    const StampedScan scan = read_json(line, where, "", [&](const Reader& root) {
      StampedScan read = read_scan(root);
      if (!steps.empty() && read.stamp < steps.back().stamp)
        root["stamp"].fail("before the previous line's " + detail::shortest_number(steps.back().stamp) + ", got " + detail::shortest_number(read.stamp));
      return read;
    }, JsonText::line);
    if (steps.empty() || scan.stamp != steps.back().stamp) steps.push_back({scan.stamp, {}});
    steps.back().scans.push_back(scan.scan);
  }
  return steps;
}

std::vector<ScanStep> read_scans_file(const std::filesystem::path& path, const InputLimits& limits) {
  return parse_scans_jsonl(detail::read_input_file(path, limits), path.string(), limits);
}

StampedScan parse_scan_json(std::string_view json, const std::string& source) {
  return read_json(json, source, "", read_scan);
}

std::string scans_to_jsonl(const std::vector<ScanStep>& steps) {
  std::string text;
  for (const ScanStep& step : steps)
    for (const Scan& scan : step.scans) {
      ordered_json detections = ordered_json::array();
      for (const Detection& z : scan.detections) detections.push_back(std::vector<double>(z.data(), z.data() + z.size()));
      const ordered_json line = {
          {"stamp", step.stamp},
          {"robot", scan.robot},
          {"pose", {scan.pose.x, scan.pose.y, scan.pose.theta}},
          {"sensor", {{"kind", to_string(scan.sensor)},
                      {"max_range", detail::max_range_json(scan.region.max_range)},
                      {"fov", scan.region.fov}}},
          {"detections", std::move(detections)}};
      text += line.dump() + '\n';
    }
  return text;
}

TrackerSetup parse_tracker_json(std::string_view text, const std::string& source, const InputLimits& limits) {
  detail::check_input_size(static_cast<double>(text.size()), source, limits);
  return read_json(text, source, "", read_tracker);
}

TrackerSetup read_tracker_file(const std::filesystem::path& path, const InputLimits& limits) {
  return parse_tracker_json(detail::read_input_file(path, limits), path.string(), limits);
}

}  // namespace mrtt
