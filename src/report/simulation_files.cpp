#include "mrtt/report/simulation_files.hpp"

#include <array>
#include <charconv>
#include <nlohmann/json.hpp>

#include "enum_names.hpp"
#include "shortest_number.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/report/replay_html.hpp"
#include "mrtt/report/simulation_figures.hpp"
#include "mrtt/report/tracks_csv.hpp"

namespace mrtt {

namespace {

std::string number(double value) { return detail::shortest_number(value); }

template <typename Values, typename Format>
std::string joined(const Values& values, Format format) {
  std::string text;
  for (const auto& value : values) {
    if (!text.empty()) text += ';';
    text += format(value);
  }
  return text;
}

std::string_view status_name(RobotStatus status) {
  constexpr detail::EnumNames<RobotStatus, 3> names{
      {{RobotStatus::assigned, "assigned"}, {RobotStatus::idle, "idle"}, {RobotStatus::failed, "failed"}}};
  return detail::name_of(names, status);
}

/// The action a robot executed; none (zero) when it failed.
Action executed_action(const Scenario& scenario, int robot, int action) {
  if (action < 0) return {};
  return robot_actions(scenario.fleet.robots[static_cast<std::size_t>(robot)], scenario.fleet.actions)[static_cast<std::size_t>(action)];
}

/// The median of `values`; null when there are none.
nlohmann::ordered_json median(std::vector<double> values) {
  if (values.empty()) return nullptr;
  std::ranges::sort(values);
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

std::string steps_csv(const SimulationResult& result) {
  // The decentralized loop adds its radio's step (the same on each of the step's rows) and the
  // target's belief spread (tracking detections: the step's GOSPA between robots' beliefs); tracking from detections its step's GOSPA, detections and tracks,
  // and a row only for each target alive, its estimate (its paired track's) empty when it has none;
  // a search map its total mass after the step.
  const bool decentralized = result.scenario.fleet.communication.has_value();
  const bool detections = tracks_detections(result.scenario);
  const bool search = result.scenario.search.has_value();
  std::string csv = "step,time,target,true_x,true_y,estimate_x,estimate_y,cov_xx,cov_xy,cov_yy,cov_trace,error,robots,actions,measured";
  if (decentralized) csv += detections ? ",rounds,bytes,duplicated,belief_gospa_mean,belief_gospa_max" : ",rounds,bytes,duplicated,spread";
  if (detections)
    csv += ",track,gospa,gospa_localisation,gospa_missed,gospa_false,detections,clutter,tracks_confirmed,tracks_tentative";
  if (search) csv += ",search_mass";
  csv += '\n';
  for (const StepRecord& step : result.steps)
    for (std::size_t j = 0; j < step.targets.size(); ++j) {
      const TargetRecord& t = step.targets[j];
      if (!t.alive) continue;
      const Eigen::Matrix2d& P = t.estimate.covariance;
      const auto action_of = [&](int robot) { return std::to_string(step.robots[static_cast<std::size_t>(robot)].action); };
      csv += std::to_string(step.step) + ',' + number(step.time) + ',' + std::to_string(j) + ',' + number(t.truth.x()) +
             ',' + number(t.truth.y()) + ',';
      csv += t.estimated ? number(t.estimate.mean.x()) + ',' + number(t.estimate.mean.y()) + ',' + number(P(0, 0)) + ',' +
                               number(P(0, 1)) + ',' + number(P(1, 1)) + ',' + number(P.trace()) + ',' +
                               number((t.estimate.mean - t.truth).norm())
                         : std::string(",,,,,,");
      csv += ',' + joined(t.robots, [](int r) { return std::to_string(r); }) + ',' + joined(t.robots, action_of) + ',' +
             (t.measured ? '1' : '0');
      if (decentralized) {
        const RadioRecord radio = step.radio.value_or(RadioRecord{});
        csv += ',' + std::to_string(radio.planning.rounds) + ',' + std::to_string(radio.bytes()) + ',' +
               joined(radio.planning.duplicated_robots, [](int r) { return std::to_string(r); }) + ',';
        if (const std::optional<DetectionRecord>& d = step.detection)
          csv += number(d->belief_gospa_mean) + ',' + number(d->belief_gospa_max);
        else
          csv += number(t.spread);
      }
      if (detections) {
        const DetectionRecord d = step.detection.value_or(DetectionRecord{});
        csv += ',' + (t.track >= 0 ? std::to_string(t.track) : std::string()) + ',' + number(d.gospa) + ',' +
               number(d.gospa_localisation) + ',' + number(d.gospa_missed) + ',' + number(d.gospa_false) + ',' +
               std::to_string(d.detections) + ',' + std::to_string(d.clutter) + ',' + std::to_string(d.confirmed) + ',' +
               std::to_string(d.tentative);
      }
      if (search) csv += ',' + number(step.search.value_or(SearchRecord{}).mass);
      csv += '\n';
    }
  return csv;
}

std::string tracks_csv(const SimulationResult& result) {
  std::string csv = tracks_csv_header();
  for (const StepRecord& step : result.steps) {
    if (!step.detection) continue;
    std::vector<Track> tracks;
    std::vector<int> targets;
    for (const TrackRecord& t : step.detection->tracks) tracks.push_back(t.track), targets.push_back(t.target);
    append_tracks_csv(csv, step.step, step.time, tracks, targets);
  }
  return csv;
}

std::string robots_csv(const SimulationResult& result) {
  std::string csv = "step,time,robot,x,y,theta,status,action,v,omega,target\n";
  for (const StepRecord& step : result.steps)
    for (std::size_t i = 0; i < step.robots.size(); ++i) {
      const RobotRecord& r = step.robots[i];
      const Action a = executed_action(result.scenario, static_cast<int>(i), r.action);
      csv += std::to_string(step.step) + ',' + number(step.time) + ',' + std::to_string(i) + ',' + number(r.pose.x) +
             ',' + number(r.pose.y) + ',' + number(r.pose.theta) + ',' + std::string(status_name(r.status)) + ',' +
             std::to_string(r.action) + ',' + number(a.v) + ',' + number(a.omega) + ',' + std::to_string(r.target) +
             '\n';
    }
  return csv;
}

std::string summary_json(const SimulationResult& result, const FigureSettings& figures) {
  const SimulationSummary s = summarize(result);
  nlohmann::ordered_json out;
  out["scenario_name"] = result.scenario.name;
  out["algorithm"] = to_string(result.scenario.tracker.algorithm);
  out["steps"] = result.scenario.steps;
  out["steps_completed"] = result.steps_completed();  // fewer when the run was interrupted
  out["mean_covariance_trace"] = s.mean_trace;
  out["final_covariance_trace"] = s.final_trace;
  out["mean_estimation_error"] = s.mean_error;
  out["final_estimation_error"] = s.final_error;
  out["planning_seconds"] = {{"median", s.median_planning_seconds}, {"max", s.max_planning_seconds}};
  if (tracks_detections(result.scenario)) {
    std::vector<double> delays = s.confirmation_delays;
    std::ranges::sort(delays);
    out["detections"] = {{"association", association_name(result.scenario.tracker.association)},
                         {"mean_gospa", s.mean_gospa},
                         {"mean_gospa_localisation", s.mean_gospa_localisation},
                         {"mean_gospa_missed", s.mean_gospa_missed},
                         {"mean_gospa_false", s.mean_gospa_false},
                         {"track_switches", s.track_switches},
                         {"targets_found", delays.size()},
                         {"targets_never_confirmed", s.never_confirmed},
                         {"confirmation_delay", {{"median", median(delays)},
                                                 {"max", delays.empty() ? nlohmann::ordered_json(nullptr)
                                                                        : nlohmann::ordered_json(delays.back())}}}};
  }
  if (const std::optional<SearchSettings>& search = result.scenario.search) {
    out["search"] = {{"cells", search_cell_count(result.scenario.world.width, result.scenario.world.height, *search)},
                     {"final_mass", result.steps.empty() ? 0.0 : result.steps.back().search.value_or(SearchRecord{}).mass},
                     {"undiscovered_targets", s.undiscovered},
                     {"targets_discovered", s.discovered},
                     {"discovered_fraction", s.undiscovered > 0 ? nlohmann::ordered_json(static_cast<double>(s.discovered) / s.undiscovered)
                                                                : nlohmann::ordered_json(nullptr)},
                     {"targets_detected", s.detection_delays.size()},
                     {"mean_time_to_first_detection", s.mean_time_to_first_detection() ? nlohmann::ordered_json(*s.mean_time_to_first_detection())
                                                                                      : nlohmann::ordered_json(nullptr)},
                     {"median_time_to_first_detection", median(s.detection_delays)}};
  }
  if (result.scenario.fleet.communication)
    out["network"] = {{"mean_rounds", s.mean_rounds},
                      {"max_rounds", s.max_rounds},
                      {"mean_bytes_per_robot", s.mean_bytes_per_robot},
                      {"max_spread", s.max_spread}};
  out["scenario"] = nlohmann::ordered_json::parse(to_json(result.scenario, figures));
  return out.dump(2) + "\n";
}

namespace {

constexpr std::array<const char*, 6> kSimulationFiles = {"steps.csv", "robots.csv", "summary.json",
                                                         "snapshots.svg", "tracking.svg", "replay.html"};
constexpr const char* kTracksFile = "tracks.csv";  ///< tracking from detections only

}  // namespace

void check_simulation_directory(const std::filesystem::path& directory, bool overwrite) {
  namespace fs = std::filesystem;
  if (fs::exists(directory) && !fs::is_directory(directory))
    throw IoError(directory.string(), "is a file, not a directory", std::make_error_code(std::errc::not_a_directory));
  if (!overwrite && fs::exists(directory) && !fs::is_empty(directory))
    throw IoError(directory.string(), "directory is not empty", std::make_error_code(std::errc::file_exists));
  std::vector<const char*> names(kSimulationFiles.begin(), kSimulationFiles.end());
  names.push_back(kTracksFile);
  for (const char* name : names)
    if (fs::is_directory(fs::symlink_status(directory / name)))
      throw IoError((directory / name).string(), "is a directory, not a file", std::make_error_code(std::errc::is_a_directory));
}

std::vector<std::filesystem::path> write_simulation_files(const SimulationResult& result,
                                                          const std::filesystem::path& directory, bool overwrite,
                                                          const FigureSettings& figures) {
  namespace fs = std::filesystem;
  check_simulation_directory(directory, overwrite);
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw IoError(directory.string(), "cannot create directory: " + error.message(), error);

  // Render everything before writing anything, so a failure leaves no partial set of outputs.
  const std::array<std::string, kSimulationFiles.size()> contents = {
      steps_csv(result),           robots_csv(result),
      summary_json(result, figures), render_snapshots_svg(result, figures),
      render_tracking_svg(result), render_replay_html(result, figures)};
  std::vector<fs::path> written;
  std::vector<OutputFile> outputs;
  for (std::size_t k = 0; k < contents.size(); ++k) {
    written.push_back(directory / kSimulationFiles[k]);
    outputs.push_back({written.back(), contents[k]});
  }
  const std::string tracks = tracks_detections(result.scenario) ? tracks_csv(result) : std::string();
  if (tracks_detections(result.scenario)) {
    written.push_back(directory / kTracksFile);
    outputs.push_back({written.back(), tracks});  // holds a view of it
  }
  write_output_files(outputs, /*overwrite=*/true);
  return written;
}

}  // namespace mrtt
