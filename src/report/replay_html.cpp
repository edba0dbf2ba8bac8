#include "mrtt/report/replay_html.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "mrtt/solve/solve.hpp"
#include "mrtt/estimation/confidence_ellipse.hpp"
#include "report/detection_shape.hpp"
#include "report/replay_assets.hpp"
#include "report/svg_writer.hpp"

namespace mrtt {
namespace {

using nlohmann::ordered_json;

/// One of the page's asset files (src/report/assets/), compiled in.
std::string_view asset(std::string_view name) {
  for (const auto& [file, text] : detail::replay_assets())
    if (file == name) return text;
  throw std::logic_error("replay page asset " + std::string(name) + " is not compiled in");
}

/// `page` with every {{key}} replaced by its value; the values are not scanned again.
std::string fill(std::string_view page, std::initializer_list<std::pair<std::string_view, std::string_view>> values) {
  std::string out;
  for (std::size_t at = 0;;) {
    const std::size_t open = page.find("{{", at);
    out.append(page.substr(at, open - at));
    if (open == std::string_view::npos) return out;
    const std::size_t close = page.find("}}", open);
    const std::string_view key = page.substr(open + 2, close - open - 2);
    const auto value = std::find_if(values.begin(), values.end(), [&](const auto& v) { return v.first == key; });
    if (value == values.end()) throw std::logic_error("replay.html: no value for {{" + std::string(key) + "}}");
    out.append(value->second);
    at = close + 2;
  }
}

/// Positions to the millimetre: plenty for a figure, and short. Adding 0.0 turns -0 into 0.
double millimetres(double value) { return std::round(value * 1000.0) / 1000.0 + 0.0; }

/// Covariances and charted values span orders of magnitude: four significant digits. JSON
/// writes the shortest text that reads back to the same double, so the rounding makes it short.
double significant(double value) {
  if (!std::isfinite(value) || value == 0.0) return value + 0.0;  // non-finite: JSON null
  std::array<char, 40> text{};
  char* end = std::to_chars(text.data(), text.data() + text.size(), value, std::chars_format::scientific, 3).ptr;
  double rounded = value;
  std::from_chars(text.data(), end, rounded);
  return rounded;
}

/// Index into the page's "statuses" list.
int status_index(RobotStatus status) {
  switch (status) {
    case RobotStatus::assigned: return 0;
    case RobotStatus::idle: return 1;
    case RobotStatus::failed: return 2;
  }
  return 1;
}

/// A mean over targets as charted: NaN (drawn as a gap) when the step has no targets.
double charted(const StepRecord& step, double (*mean_over_targets)(const StepRecord&)) {
  return step.targets.empty() ? std::numeric_limits<double>::quiet_NaN() : mean_over_targets(step);
}

/// A search map's cells as the page draws them: each in hundredths of the heaviest cell's mass
/// (all 0 when the map is empty), short enough for a map of every step.
ordered_json search_shares(const SearchRecord& search) {
  const float heaviest = search.cells.empty() ? 0.0f : *std::max_element(search.cells.begin(), search.cells.end());
  ordered_json shares = ordered_json::array();
  for (const float mass : search.cells) shares.push_back(heaviest > 0.0f ? static_cast<int>(std::lround(100.0 * mass / heaviest)) : 0);
  return shares;
}

/// Whether the run tracked detections: its page draws the detections and the tracks.
bool has_detection_records(const SimulationResult& result) {
  return std::ranges::any_of(result.steps, [](const StepRecord& step) { return step.detection.has_value(); });
}

/// A step of tracking from detections, as the page's track layer (replay_tracks.js) reads it:
/// each detection as [target (-1: clutter), x0, y0, x1, y1, ...], the points of detection_shape;
/// each live track as [id, confirmed (0 or 1), target GOSPA paired it with (-1: none), x, y,
/// P_xx, P_xy, P_yy].
void add_detections(const SimulationResult& result, const StepRecord& step, ordered_json& frame) {
  ordered_json& detections = frame["detections"] = ordered_json::array();
  for (const ReportedDetection& z : step.detection->reported) {
    ordered_json mark = ordered_json::array({z.target});
    for (const Eigen::Vector2d& p : detection_shape(result.scenario, step.robots, z))
      mark.push_back(millimetres(p.x())), mark.push_back(millimetres(p.y()));
    detections.push_back(std::move(mark));
  }
  ordered_json& tracks = frame["tracks"] = ordered_json::array();
  for (const TrackRecord& t : step.detection->tracks) {
    if (t.track.status == TrackStatus::deleted) continue;
    const Estimate& e = t.track.estimate;
    tracks.push_back({t.track.id, t.track.status == TrackStatus::confirmed ? 1 : 0, t.target, millimetres(e.mean.x()),
                      millimetres(e.mean.y()), significant(e.covariance(0, 0)),
                      significant(0.5 * (e.covariance(0, 1) + e.covariance(1, 0))), significant(e.covariance(1, 1))});
  }
}

/// The run as the page reads it: per step, robots as [x, y, theta, status, target] and targets
/// as [x, y, estimate x, estimate y, P_xx, P_xy, P_yy] (positions of truth, then estimate).
/// Tracking from detections, a robot adds the id of the track its team was planned for (-1:
/// none), a target has no estimate (the tracks are the estimates), and a step has its detections
/// and tracks (add_detections).
ordered_json replay_data(const SimulationResult& result, double trail_seconds) {
  validate_detection_records(result);
  const Scenario& scenario = result.scenario;
  const bool tracked = has_detection_records(result);
  ordered_json steps = ordered_json::array(), traces = ordered_json::array(), errors = ordered_json::array();
  for (const StepRecord& step : result.steps) {
    ordered_json robots = ordered_json::array();
    for (const RobotRecord& robot : step.robots) {
      robots.push_back(ordered_json::array({millimetres(robot.pose.x), millimetres(robot.pose.y),
                                            millimetres(robot.pose.theta), status_index(robot.status), robot.target}));
      if (tracked) robots.back().push_back(robot.track);
    }
    ordered_json targets = ordered_json::array();
    for (const TargetRecord& target : step.targets) {
      const Eigen::Matrix2d& p = target.estimate.covariance;
      ordered_json shown = ordered_json::array(
          {millimetres(target.truth.x()), millimetres(target.truth.y()), millimetres(target.estimate.mean.x()),
           millimetres(target.estimate.mean.y()), significant(p(0, 0)), significant(0.5 * (p(0, 1) + p(1, 0))),
           significant(p(1, 1))});
      // A target not there, or without an estimate (tracking from detections), is null where
      // the page skips what is not finite.
      for (std::size_t k = 0; k < shown.size(); ++k)
        if (!target.alive || (k >= 2 && (!target.estimated || tracked))) shown[k] = nullptr;
      targets.push_back(std::move(shown));
    }
    steps.push_back({{"step", step.step},
                     {"t", millimetres(step.time)},
                     {"value", significant(step.planned_value)},
                     {"seconds", significant(step.planning_seconds)},
                     {"robots", std::move(robots)},
                     {"targets", std::move(targets)}});
    if (step.search) steps.back()["search"] = search_shares(*step.search);
    if (step.detection) add_detections(result, step, steps.back());
    if (step.radio) {  // the decentralized loop's links as [a, b, dropped]
      ordered_json& links = steps.back()["links"] = ordered_json::array();
      for (const LinkRecord& link : step.radio->links) links.push_back({link.a, link.b, link.dropped ? 1 : 0});
    }
    traces.push_back(significant(charted(step, mean_covariance_trace)));
    errors.push_back(significant(charted(step, mean_estimation_error)));
  }
  ordered_json data = {{"name", scenario.name},
                       {"algorithm", std::string(to_string(scenario.tracker.algorithm))},
                       {"team_size", scenario.tracker.team_size},
                       {"dt", scenario.dt},
                       {"world", {scenario.world.width, scenario.world.height}},
                       {"trail_seconds", trail_seconds},
                       {"ellipse_chi_square", chi_square_95_2dof},
                       {"statuses", {"assigned", "idle", "failed"}},
                       {"robot_fields", {"x", "y", "theta", "status", "target"}},
                       {"target_fields", {"x", "y", "estimate_x", "estimate_y", "p_xx", "p_xy", "p_yy"}},
                       {"steps", std::move(steps)},
                       {"trace", std::move(traces)},
                       {"error", std::move(errors)}};
  if (tracked) {
    data["robot_fields"].push_back("track");
    data["detection_fields"] = {"target", "x", "y", "..."};
    data["track_fields"] = {"id", "confirmed", "target", "x", "y", "p_xx", "p_xy", "p_yy"};
  }
  if (any_sensing_limit(scenario)) {  // per robot [max_range (null: unlimited), fov]
    ordered_json& sensing = data["sensing"] = ordered_json::array();
    for (int i = 0; i < static_cast<int>(scenario.fleet.robots.size()); ++i) {
      const SensingRegion region = sensing_region(scenario, i);
      sensing.push_back({std::isfinite(region.max_range) ? ordered_json(region.max_range) : ordered_json(), region.fov});
    }
  }
  if (const std::optional<SearchSettings>& search = scenario.search)
    data["search"] = {{"cell", search->cell},
                      {"columns", static_cast<int>(std::ceil(scenario.world.width / search->cell))},
                      {"rows", static_cast<int>(std::ceil(scenario.world.height / search->cell))}};
  return data;
}

/// The page's script. Its sensing-region layer (replay_regions.js, the call that draws it in
/// every frame and its legend entry) fills the holes of replay.js only when some robot has a
/// limit, its radio layer (replay_links.js) only for a decentralized run, and its layer of
/// detections and tracks (replay_tracks.js, with its part of the self-check) only for a run that
/// tracked detections; otherwise they close up, and pages of other runs stay as they were, byte
/// for byte.
std::string replay_script(const Scenario& scenario, bool tracked) {
  const bool regions = any_sensing_limit(scenario), links = scenario.fleet.communication.has_value();
  const bool search = scenario.search.has_value();
  return fill(asset("replay.js"),
              {{"tracks", tracked ? asset("replay_tracks.js") : ""},
               {"tracks_draw", tracked ? "  drawDetections(ctx, s);\n  drawTracks(ctx, s);\n" : ""},
               {"tracks_legend", tracked ? "  trackLegend(ctx, entry);\n" : ""},
               {"tracks_check", tracked ? "    checkTrackLayers(problems);\n" : ""},
               {"regions", regions ? asset("replay_regions.js") : ""},
               {"regions_draw", regions ? "  drawRegions(ctx, s);\n" : ""},
               {"regions_legend", regions ? "  entry((cx, cy) => region(ctx, cx - 10, cy + 6, Math.PI / 4, 20, 1.2), "
                                            "'sensing region');\n"
                                          : ""},
               {"links", links ? asset("replay_links.js") : ""},
               {"links_draw", links ? "  drawLinks(ctx, s);\n" : ""},
               {"links_legend", links ? "  entry((cx, cy) => link(ctx, cx - 12, cy, cx + 12, cy, false), 'radio link');\n"
                                        "  entry((cx, cy) => link(ctx, cx - 12, cy, cx + 12, cy, true), 'link that lost a message');\n"
                                      : ""},
               {"search", search ? asset("replay_search.js") : ""},
               {"search_draw", search ? "  drawSearch(ctx, s);\n" : ""},
               {"search_legend", search ? "  entry((cx, cy) => { ctx.fillStyle = 'rgba(230, 85, 13, 0.3)'; ctx.fillRect(cx - 10, cy - 6, 20, 12); }, "
                                          "'search map (mass not yet found)');\n"
                                        : ""}});
}

}  // namespace

// The page is static text around one JSON literal. The script reads the data only through
// JSON.parse, so nothing in a scenario (its name) is ever evaluated as code.
std::string render_replay_html(const SimulationResult& result, const FigureSettings& figures) {
  const Scenario& scenario = result.scenario;
  // Invalid UTF-8 in a name becomes U+FFFD rather than an exception: a page is still wanted.
  const std::string json = replay_data(result, figures.trail_seconds).dump(-1, ' ', false, ordered_json::error_handler_t::replace);
  // '<' occurs in JSON only inside strings, where \u003c means the same: no "</script>" survives.
  std::string data;
  data.reserve(json.size());
  for (const char c : json) {
    if (c == '<')
      data.append("\\u003c");
    else
      data.push_back(c);
  }
  const std::size_t robots = result.steps.empty() ? scenario.fleet.robots.size() : result.steps.front().robots.size();
  const std::size_t targets = result.steps.empty() ? scenario.world.targets.size() : result.steps.front().targets.size();
  const std::size_t steps = result.steps.empty() ? 0 : result.steps.size() - 1;
  const std::string name = svg::escape(scenario.name), team_size = std::to_string(scenario.tracker.team_size),
                    robot_count = std::to_string(robots), target_count = std::to_string(targets),
                    step_count = std::to_string(steps), dt = svg::general(scenario.dt),
                    width = svg::general(scenario.world.width), height = svg::general(scenario.world.height);
  return fill(asset("replay.html"), {{"name", name},
                                     {"algorithm", to_string(scenario.tracker.algorithm)},
                                     {"team_size", team_size},
                                     {"robots", robot_count},
                                     {"targets", target_count},
                                     {"steps", step_count},
                                     {"dt", dt},
                                     {"width", width},
                                     {"height", height},
                                     {"style", asset("replay.css")},
                                     {"data", data},
                                     {"script", replay_script(scenario, has_detection_records(result))}});
}

}  // namespace mrtt
