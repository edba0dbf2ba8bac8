#include "mrtt/report/simulation_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include "mrtt/solve/solve.hpp"
#include "mrtt/estimation/confidence_ellipse.hpp"
#include "mrtt/error.hpp"
#include "report/detection_shape.hpp"
#include "report/svg_writer.hpp"

namespace mrtt {
namespace {

using svg::escape, svg::general, svg::px;

constexpr double kMapPixels = 300.0;      // the longer side of a snapshot panel
constexpr std::size_t kMaxColumns = 4;    // snapshot panels per row
constexpr const char* kFailedFill = "#c8c8c8";
constexpr const char* kFailedStroke = "#6e6e6e";
constexpr const char* kIdleStroke = "#333333";
constexpr const char* kMeanColour = "#222222";
constexpr const char* kClutterColour = "#8c8c8c";
constexpr const char* kUnpairedTrack = "#555555";  // a track GOSPA pairs with no target
constexpr const char* kFalseTrack = "#d62728";
constexpr const char* kTrackTeamFill = "#9a9a9a";  // a robot whose team's track stands for no target

std::string colour(int target) { return svg::kPalette[static_cast<std::size_t>(target) % svg::kPalette.size()]; }

/// Targets get a legend entry each only while the palette does not repeat.
bool name_targets(std::size_t targets) { return targets <= svg::kPalette.size(); }

std::string title(const SimulationResult& result) {
  const TrackerSettings& tracker = result.scenario.tracker;
  return result.scenario.name + " \u2014 " + std::string(to_string(tracker.algorithm)) +
         ", team size " + std::to_string(tracker.team_size);
}

/// The first problem, as InvalidInput naming its step and robot or target (`steps[7].targets[1].
/// estimate.covariance`), so a broken simulator or a hand-made result is easy to find.
void validate(const SimulationResult& result) {
  if (result.steps.empty()) throw InvalidInput("steps", "none; a figure needs at least step 0");
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const StepRecord& step = result.steps[k];
    const int robots = static_cast<int>(step.robots.size()), targets = static_cast<int>(step.targets.size());
    const std::string at = "steps[" + std::to_string(k) + "]";
    const auto finite = [&](double value, const std::string& where) {
      if (!std::isfinite(value)) throw InvalidInput(where, "not finite (" + general(value) + ")");
    };
    finite(step.time, at + ".time");
    for (int i = 0; i < robots; ++i) {
      const RobotRecord& robot = step.robots[static_cast<std::size_t>(i)];
      const std::string where = at + ".robots[" + std::to_string(i) + "]";
      finite(robot.pose.x, where + ".pose.x");
      finite(robot.pose.y, where + ".pose.y");
      finite(robot.pose.theta, where + ".pose.theta");
      if (robot.target < -1 || robot.target >= targets)
        throw InvalidInput(where + ".target", std::to_string(robot.target) + " is not a target of the step");
    }
    for (int j = 0; j < targets; ++j) {
      const TargetRecord& target = step.targets[static_cast<std::size_t>(j)];
      const std::string where = at + ".targets[" + std::to_string(j) + "]";
      finite(target.truth.x(), where + ".truth.x");
      finite(target.truth.y(), where + ".truth.y");
      finite(target.estimate.mean.x(), where + ".estimate.mean.x");
      finite(target.estimate.mean.y(), where + ".estimate.mean.y");
      if (!target.estimate.covariance.allFinite()) throw InvalidInput(where + ".estimate.covariance", "not finite");
      for (const int member : target.robots)
        if (member < 0 || member >= robots)
          throw InvalidInput(where + ".robots", "robot " + std::to_string(member) + " is not a robot of the step");
    }
  }
  validate_detection_records(result);
}

std::string points(const std::vector<Eigen::Vector2d>& pixels) {
  std::string text;
  for (const Eigen::Vector2d& p : pixels) {
    if (!text.empty()) text += ' ';
    text.append(px(p.x())).append(",").append(px(p.y()));
  }
  return text;
}

// --- snapshots ------------------------------------------------------------------------------

/// The step nearest each snapshot time (the first on ties), each step once, in the given order.
std::vector<std::size_t> snapshot_steps(const SimulationResult& result, const std::vector<double>& times) {
  std::vector<std::size_t> chosen;
  for (std::size_t n = 0; n < times.size(); ++n) {
    if (!std::isfinite(times[n]))
      throw InvalidInput("figures.snapshot_times[" + std::to_string(n) + "]", "not finite (" + general(times[n]) + ")");
    std::size_t best = 0;
    for (std::size_t k = 1; k < result.steps.size(); ++k)
      if (std::abs(result.steps[k].time - times[n]) < std::abs(result.steps[best].time - times[n])) best = k;
    if (std::find(chosen.begin(), chosen.end(), best) == chosen.end()) chosen.push_back(best);
  }
  if (chosen.empty()) chosen.push_back(result.steps.size() - 1);
  return chosen;
}

/// The first step of the trail of `trail` seconds that ends at step `last`.
std::size_t trail_start(const SimulationResult& result, double trail, std::size_t last) {
  std::size_t first = last;
  while (first > 0 && result.steps[first - 1].time >= result.steps[last].time - trail - 1e-9) --first;
  return first;
}

/// How a robot is drawn at a step: fill and outline.
struct RobotStyle {
  std::string fill{}, stroke{};
  const char* status = "idle";
};

RobotStyle robot_style(const RobotRecord& robot) {
  if (robot.status == RobotStatus::failed) return {kFailedFill, kFailedStroke, "failed"};
  if (robot.status == RobotStatus::assigned && robot.target >= 0) return {colour(robot.target), "#1a1a1a", "assigned"};
  // Tracking from detections: its team's track stands for no target (tentative, or false).
  if (robot.status == RobotStatus::assigned && robot.track >= 0) return {kTrackTeamFill, "#1a1a1a", "assigned"};
  return {"white", kIdleStroke, "idle"};
}

/// A robot: a triangle centred on (x, y) pointing along `heading` (page angle, y down), with a
/// cross over it when failed.
std::string robot_shape(double x, double y, double heading, const RobotStyle& style, const std::string& tooltip) {
  const double c = std::cos(heading), s = std::sin(heading);
  const auto corner = [&](double ahead, double left) { return px(x + ahead * c + left * s) + " " + px(y + ahead * s - left * c); };
  std::string shape = "<path class=\"robot " + std::string(style.status) + "\" d=\"M" + corner(9.0, 0.0) + "L" +
                      corner(-5.0, 5.5) + "L" + corner(-5.0, -5.5) + "Z\" fill=\"" + style.fill + "\" stroke=\"" +
                      style.stroke + "\" stroke-width=\"1\" stroke-linejoin=\"round\">";
  shape += tooltip.empty() ? "</path>\n" : "<title>" + escape(tooltip) + "</title></path>\n";
  if (std::string_view(style.status) == "failed")
    shape += "<path class=\"failed-cross\" d=\"M" + px(x - 6) + " " + px(y - 6) + "l12 12m0 -12l-12 12\" stroke=\"" +
             std::string(kFailedStroke) + "\" stroke-width=\"1.6\"/>\n";
  return shape;
}

/// A sensing region, faint: a disc of radius `reach` (pixels), or the wedge of full angle `fov`
/// about `heading` (page angle, y down); `extra` attributes, e.g. a clip path.
std::string region_shape(double x, double y, double heading, double reach, double fov, const std::string& colour,
                         const std::string& extra = "") {
  std::string shape;
  if (fov >= 2.0 * std::numbers::pi) {
    shape = "<circle class=\"sensing-region\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" r=\"" + px(reach) + "\"";
  } else {
    const auto edge = [&](double angle) { return px(x + reach * std::cos(angle)) + " " + px(y + reach * std::sin(angle)); };
    // The arc runs from heading − fov/2 to heading + fov/2: clockwise on the page, SVG's sweep 1.
    shape = "<path class=\"sensing-region\" d=\"M" + px(x) + " " + px(y) + "L" + edge(heading - fov / 2) + "A" +
            px(reach) + " " + px(reach) + " 0 " + (fov > std::numbers::pi ? "1" : "0") + " 1 " + edge(heading + fov / 2) +
            "Z\"";
  }
  return shape + " fill=\"" + colour + "\" fill-opacity=\"0.07\" stroke=\"" + colour +
         "\" stroke-opacity=\"0.3\" stroke-width=\"0.8\"" + extra + "/>\n";
}

/// A radio link between two robots (page coordinates): thin grey, or dashed red when a message
/// over it was lost.
std::string radio_link(double x0, double y0, double x1, double y1, bool dropped) {
  return "<path class=\"radio-link" + std::string(dropped ? " dropped" : "") + "\" d=\"M" + px(x0) + " " + px(y0) + "L" +
         px(x1) + " " + px(y1) + (dropped ? "\" stroke=\"#d62728\" stroke-width=\"0.9\" stroke-dasharray=\"2 2\"/>\n"
                                         : "\" stroke=\"#8c8c8c\" stroke-width=\"0.8\"/>\n");
}

std::string target_dot(double x, double y, const std::string& fill, const std::string& tooltip) {
  std::string dot = "<circle class=\"target\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" r=\"4\" fill=\"" + fill +
                    "\" stroke=\"white\" stroke-width=\"1\">";
  return dot + (tooltip.empty() ? "</circle>\n" : "<title>" + escape(tooltip) + "</title></circle>\n");
}

std::string estimate_cross(double x, double y, const std::string& stroke) {
  return "<path class=\"estimate\" d=\"M" + px(x - 4) + " " + px(y - 4) + "l8 8m0 -8l-8 8\" stroke=\"" + stroke +
         "\" stroke-width=\"1.8\"/>\n";
}

/// rx, ry in pixels; `angle` in degrees, clockwise on the page.
/// `extra` attributes, e.g. a dash pattern.
std::string ellipse_shape(double x, double y, double rx, double ry, double angle, const std::string& stroke,
                          const std::string& extra = "") {
  return "<ellipse class=\"ellipse\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" rx=\"" + px(rx) + "\" ry=\"" + px(ry) +
         "\" transform=\"rotate(" + px(angle) + " " + px(x) + " " + px(y) + ")\" fill=\"" + stroke +
         "\" fill-opacity=\"0.12\" stroke=\"" + stroke + "\" stroke-width=\"1.2\"" + extra + "/>\n";
}

/// A detection (page coordinates, detection_shape's points): one point is a small dot in its
/// target's colour, or a grey plus for clutter; a bearing's ray or a range's arc is a thin line,
/// dashed for clutter.
std::string detection_mark(const std::vector<Eigen::Vector2d>& pixels, const std::string& colour, bool clutter) {
  const std::string kind = clutter ? "clutter" : "detection";
  if (pixels.size() == 1) {
    const Eigen::Vector2d& p = pixels.front();
    if (clutter)
      return "<path class=\"clutter\" d=\"M" + px(p.x() - 3) + " " + px(p.y()) + "h6m-3 -3v6\" stroke=\"" + colour +
             "\" stroke-width=\"1.1\"/>\n";
    return "<circle class=\"detection\" cx=\"" + px(p.x()) + "\" cy=\"" + px(p.y()) + "\" r=\"2\" fill=\"" + colour +
           "\"/>\n";
  }
  return "<polyline class=\"" + kind + "\" points=\"" + points(pixels) + "\" fill=\"none\" stroke=\"" + colour +
         "\" stroke-width=\"0.8\" stroke-opacity=\"0.7\"" + (clutter ? " stroke-dasharray=\"2 2\"" : "") + "/>\n";
}

/// How a track of the tracker of detections is drawn.
enum class TrackLook { tentative, confirmed, false_track };

/// A track at (x, y): its 95 % ellipse (rx, ry, angle as ellipse_shape's) and a cross, dashed
/// while tentative; a confirmed track's id above right; a false one (confirmed, but GOSPA pairs it
/// with no target) ringed, its id below right in the ring's red.
std::string track_shape(double x, double y, double rx, double ry, double angle, const std::string& stroke, TrackLook look,
                        int id, const std::string& tooltip) {
  std::string shape = "<g class=\"track " + std::string(look == TrackLook::tentative ? "tentative"
                                                         : look == TrackLook::confirmed ? "confirmed"
                                                                                         : "false") + "\">";
  if (!tooltip.empty()) shape += "<title>" + escape(tooltip) + "</title>";
  shape += "\n" + ellipse_shape(x, y, rx, ry, angle, stroke, look == TrackLook::tentative ? " stroke-dasharray=\"3 2\"" : "");
  shape += look == TrackLook::tentative
               ? "<path class=\"estimate\" d=\"M" + px(x - 3) + " " + px(y - 3) + "l6 6m0 -6l-6 6\" stroke=\"" + stroke +
                     "\" stroke-width=\"1.2\"/>\n"
               : estimate_cross(x, y, stroke);
  if (look == TrackLook::false_track)
    shape += "<circle class=\"false-ring\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" r=\"7.5\" fill=\"none\" stroke=\"" +
             kFalseTrack + "\" stroke-width=\"1.5\"/>\n";
  // A false track is often a second one on a target's: its id goes below, the other's above.
  if (look != TrackLook::tentative)
    shape += "<text class=\"track-id\" x=\"" + px(x + 8) + "\" y=\"" + px(look == TrackLook::false_track ? y + 14 : y - 6) +
             "\" font-size=\"10\" fill=\"" +
             (look == TrackLook::false_track ? std::string(kFalseTrack) : stroke) +
             "\" stroke=\"white\" stroke-width=\"2.5\" paint-order=\"stroke\">" + std::to_string(id) + "</text>\n";
  return shape + "</g>\n";
}

/// The search map after a step as a faint heat layer (DESIGN.md §10): each cell's opacity up to
/// 0.35 in proportion to its mass against the step's heaviest cell, cells below 2 % of it left out;
/// a run of cells of one opacity along a row is one rectangle.
std::string search_heat(const Scenario& scenario, const SearchRecord& search, const svg::Plot& plot, double scale) {
  if (!scenario.search || search.cells.empty()) return {};
  const float heaviest = *std::max_element(search.cells.begin(), search.cells.end());
  if (!(heaviest > 0.0f)) return {};
  const double cell = scenario.search->cell, width = scenario.world.width, height = scenario.world.height;
  const int columns = static_cast<int>(std::ceil(width / cell)), rows = static_cast<int>(search.cells.size()) / columns;
  const auto opacity = [&](int c) {
    const double share = search.cells[static_cast<std::size_t>(c)] / heaviest;
    return share < 0.02 ? std::string() : px(0.35 * share);
  };
  std::string out = "<g class=\"search-map\" fill=\"#e6550d\">\n";
  for (int row = 0; row < rows; ++row)
    for (int column = 0; column < columns;) {
      const std::string shade = opacity(row * columns + column);
      int end = column + 1;
      while (end < columns && opacity(row * columns + end) == shade) ++end;
      if (!shade.empty()) {
        const double x0 = column * cell, x1 = std::min(end * cell, width), y0 = row * cell, y1 = std::min(y0 + cell, height);
        out += "<rect x=\"" + px(plot.map_x(x0)) + "\" y=\"" + px(plot.map_y(y1)) + "\" width=\"" + px((x1 - x0) * scale) +
               "\" height=\"" + px((y1 - y0) * scale) + "\" fill-opacity=\"" + shade + "\"/>\n";
      }
      column = end;
    }
  return out + "</g>\n";
}

/// Everything a panel draws, in metres, so every panel can share one view.
struct Extent {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  void add(double x, double y, double rx = 0.0, double ry = 0.0) {
    x_lo = std::min(x_lo, x - rx);
    x_hi = std::max(x_hi, x + rx);
    y_lo = std::min(y_lo, y - ry);
    y_hi = std::max(y_hi, y + ry);
  }
};

Extent drawn_extent(const SimulationResult& result, const std::vector<std::size_t>& shown, double trail) {
  Extent extent;
  const Scenario& scenario = result.scenario;
  if (std::isfinite(scenario.world.width) && std::isfinite(scenario.world.height)) {
    extent.add(0.0, 0.0);
    extent.add(scenario.world.width, scenario.world.height);
  }
  for (const std::size_t last : shown) {
    for (std::size_t k = trail_start(result, trail, last); k <= last; ++k) {
      for (const RobotRecord& robot : result.steps[k].robots) extent.add(robot.pose.x, robot.pose.y);
      for (const TargetRecord& target : result.steps[k].targets) extent.add(target.truth.x(), target.truth.y());
    }
    for (const TargetRecord& target : result.steps[last].targets) {
      // The ellipse's bounding box: its half-widths are sqrt(χ² P_xx), sqrt(χ² P_yy).
      const Eigen::Matrix2d& p = target.estimate.covariance;
      extent.add(target.estimate.mean.x(), target.estimate.mean.y(),
                 std::sqrt(chi_square_95_2dof * std::max(p(0, 0), 0.0)),
                 std::sqrt(chi_square_95_2dof * std::max(p(1, 1), 0.0)));
    }
  }
  // A margin keeps markers, which have a size in pixels, inside the frame.
  const double margin = 0.04 * std::max({extent.x_hi - extent.x_lo, extent.y_hi - extent.y_lo, 1.0});
  extent.add(0.5 * (extent.x_lo + extent.x_hi), 0.5 * (extent.y_lo + extent.y_hi),
             0.5 * (extent.x_hi - extent.x_lo) + margin, 0.5 * (extent.y_hi - extent.y_lo) + margin);
  return extent;
}

/// A clip path `id` of the plot's rectangle.
std::string plot_clip(const std::string& id, const svg::Plot& plot) {
  return "<clipPath id=\"" + id + "\"><rect x=\"" + px(plot.left) + "\" y=\"" + px(plot.top) + "\" width=\"" +
         px(plot.width) + "\" height=\"" + px(plot.height) + "\"/></clipPath>\n";
}

// --- tracking from detections: the step's detections and tracks --------------------------------

/// The step's detections as the world made them, clipped to the plot (clutter may lie past the
/// world's edge): a target's in its colour, clutter grey.
std::string detection_layer(const SimulationResult& result, const StepRecord& now, const svg::Plot& plot,
                            const std::string& clip) {
  std::string layer = "<g class=\"detections\" clip-path=\"url(#" + clip + ")\">\n";
  for (const ReportedDetection& z : now.detection->reported) {
    std::vector<Eigen::Vector2d> pixels;
    for (const Eigen::Vector2d& p : detection_shape(result.scenario, now.robots, z))
      pixels.emplace_back(plot.map_x(p.x()), plot.map_y(p.y()));
    layer += detection_mark(pixels, z.target >= 0 ? colour(z.target) : kClutterColour, z.target < 0);
  }
  return layer + "</g>\n";
}

/// A track's colour: its GOSPA partner's, or a neutral grey (tentative or false).
std::string track_colour(const TrackRecord& t) { return t.target >= 0 ? colour(t.target) : kUnpairedTrack; }

TrackLook track_look(const TrackRecord& t) {
  if (t.track.status == TrackStatus::tentative) return TrackLook::tentative;
  return t.target >= 0 ? TrackLook::confirmed : TrackLook::false_track;
}

/// The live track of id `id` in the step's record, or null.
const TrackRecord* live_track(const StepRecord& now, int id) {
  for (const TrackRecord& t : now.detection->tracks)
    if (t.track.id == id && t.track.status != TrackStatus::deleted) return &t;
  return nullptr;
}

/// Each team member to the track its team was planned for (a false track's team too), in the
/// track's colour.
std::string track_team_lines(const StepRecord& now, const svg::Plot& plot) {
  std::string lines;
  for (const RobotRecord& robot : now.robots) {
    const TrackRecord* t = robot.track >= 0 ? live_track(now, robot.track) : nullptr;
    if (t == nullptr) continue;
    lines += "<path class=\"team-line\" d=\"M" + px(plot.map_x(robot.pose.x)) + " " + px(plot.map_y(robot.pose.y)) + "L" +
             px(plot.map_x(t->track.estimate.mean.x())) + " " + px(plot.map_y(t->track.estimate.mean.y())) +
             "\" stroke=\"" + track_colour(*t) + "\" stroke-width=\"0.9\" stroke-dasharray=\"4 3\"/>\n";
  }
  return lines;
}

/// The step's live tracks, tentative under confirmed, clipped to the plot.
std::string track_layer(const StepRecord& now, const svg::Plot& plot, const std::string& clip) {
  const double scale = plot.width / (plot.x.hi - plot.x.lo);
  std::string layer = "<g class=\"tracks\" clip-path=\"url(#" + clip + ")\">\n";
  for (const bool confirmed : {false, true}) {
    for (const TrackRecord& t : now.detection->tracks) {
      if (t.track.status == TrackStatus::deleted || (t.track.status == TrackStatus::confirmed) != confirmed) continue;
      const ConfidenceEllipse ellipse = confidence_ellipse(t.track.estimate.covariance);
      const TrackLook look = track_look(t);
      const std::string tooltip = "track " + std::to_string(t.track.id) + ": " +
                                  (look == TrackLook::tentative ? std::string("tentative")
                                   : look == TrackLook::confirmed ? "confirmed, paired with target " + std::to_string(t.target)
                                                                  : std::string("confirmed, no target near (false)"));
      layer += track_shape(plot.map_x(t.track.estimate.mean.x()), plot.map_y(t.track.estimate.mean.y()),
                           ellipse.major * scale, ellipse.minor * scale, -ellipse.angle * 180.0 / std::numbers::pi,
                           track_colour(t), look, t.track.id, tooltip);
    }
  }
  return layer + "</g>\n";
}

/// Labelled measurements: each target's estimate (a cross and its 95 % ellipse) and the lines of
/// its team, in its colour.
std::string estimate_layer(const StepRecord& now, const svg::Plot& plot) {
  const double scale = plot.width / (plot.x.hi - plot.x.lo);
  const auto at = [&](double x, double y) { return Eigen::Vector2d(plot.map_x(x), plot.map_y(y)); };
  std::ostringstream out;
  // Team lines under the markers they join: member to the estimate it plans on.
  for (std::size_t j = 0; j < now.targets.size(); ++j) {
    const TargetRecord& target = now.targets[j];
    if (!target.alive || !target.estimated) continue;
    const Eigen::Vector2d e = at(target.estimate.mean.x(), target.estimate.mean.y());
    for (const int member : target.robots) {
      const Pose& pose = now.robots[static_cast<std::size_t>(member)].pose;
      out << "<path class=\"team-line\" d=\"M" << px(plot.map_x(pose.x)) << " " << px(plot.map_y(pose.y)) << "L"
          << px(e.x()) << " " << px(e.y()) << "\" stroke=\"" << colour(static_cast<int>(j))
          << "\" stroke-width=\"0.9\" stroke-dasharray=\"4 3\"/>\n";
    }
  }
  for (std::size_t j = 0; j < now.targets.size(); ++j) {
    const TargetRecord& target = now.targets[j];
    if (!target.alive || !target.estimated) continue;
    const ConfidenceEllipse ellipse = confidence_ellipse(target.estimate.covariance);
    const Eigen::Vector2d e = at(target.estimate.mean.x(), target.estimate.mean.y());
    // The page's y axis points down, so a counter-clockwise angle in the world is clockwise-negative.
    out << ellipse_shape(e.x(), e.y(), ellipse.major * scale, ellipse.minor * scale,
                         -ellipse.angle * 180.0 / std::numbers::pi, colour(static_cast<int>(j)))
        << estimate_cross(e.x(), e.y(), colour(static_cast<int>(j)));
  }
  return out.str();
}

/// One top view: the state at step `last` and the trails since `first`.
std::string snapshot_panel(const SimulationResult& result, const svg::Plot& plot, std::size_t first, std::size_t last) {
  const StepRecord& now = result.steps[last];
  const Scenario& scenario = result.scenario;
  const double scale = plot.width / (plot.x.hi - plot.x.lo);  // pixels per metre, both axes
  const auto at = [&](double x, double y) { return Eigen::Vector2d(plot.map_x(x), plot.map_y(y)); };
  std::ostringstream out;
  out << "<g class=\"panel\" data-step=\"" << last << "\">\n"
      << "<text class=\"panel-title\" x=\"" << px(plot.left + plot.width / 2) << "\" y=\"" << px(plot.top - 8)
      << "\" text-anchor=\"middle\" font-size=\"13\">t = " << general(now.time) << " s</text>\n";
  if (std::isfinite(scenario.world.width) && std::isfinite(scenario.world.height))
    out << "<rect class=\"world\" x=\"" << px(plot.map_x(0.0)) << "\" y=\"" << px(plot.map_y(scenario.world.height))
        << "\" width=\"" << px(scenario.world.width * scale) << "\" height=\"" << px(scenario.world.height * scale)
        << "\" fill=\"#f6f6f6\" stroke=\"#bdbdbd\"/>\n";
  if (now.search) out << search_heat(scenario, *now.search, plot, scale);
  out << svg::axes(plot, "x (m)", "y (m)");

  // Sensing regions under everything else, clipped to the plot: an unlimited range reaches past
  // its edges. A failed robot senses nothing; one without limits would only tint the panel.
  if (any_sensing_limit(scenario)) {
    const std::string clip = "regions-" + std::to_string(last);
    const double unlimited_reach = std::hypot(plot.width, plot.height);
    out << plot_clip(clip, plot);
    for (std::size_t i = 0; i < now.robots.size() && i < scenario.fleet.robots.size(); ++i) {
      const RobotRecord& robot = now.robots[i];
      const SensingRegion region = sensing_region(scenario, static_cast<int>(i));
      if (robot.status == RobotStatus::failed || region.unlimited()) continue;
      const RobotStyle style = robot_style(robot);
      const double reach = std::isfinite(region.max_range) ? region.max_range * scale : unlimited_reach;
      out << region_shape(plot.map_x(robot.pose.x), plot.map_y(robot.pose.y), -robot.pose.theta, reach, region.fov,
                          std::string_view(style.status) == "assigned" ? style.fill : kIdleStroke,
                          " clip-path=\"url(#" + clip + ")\"");
    }
  }

  // The decentralized loop's radio links at this step, under the trails: grey, or dashed red
  // where a message over the link was lost.
  if (now.radio)
    for (const LinkRecord& link : now.radio->links) {
      const Pose &a = now.robots[static_cast<std::size_t>(link.a)].pose, &b = now.robots[static_cast<std::size_t>(link.b)].pose;
      out << radio_link(plot.map_x(a.x), plot.map_y(a.y), plot.map_x(b.x), plot.map_y(b.y), link.dropped);
    }

  // Trails: targets solid; robots thinner, each piece in the colour the robot had then, so a
  // change of team shows.
  for (std::size_t j = 0; j < now.targets.size(); ++j) {
    std::vector<Eigen::Vector2d> trail;
    for (std::size_t k = first; k <= last; ++k)
      if (j < result.steps[k].targets.size() && result.steps[k].targets[j].alive) trail.push_back(at(result.steps[k].targets[j].truth.x(), result.steps[k].targets[j].truth.y()));
    if (trail.size() > 1)
      out << "<polyline class=\"target-trail\" points=\"" << points(trail) << "\" fill=\"none\" stroke=\""
          << colour(static_cast<int>(j)) << "\" stroke-width=\"1.6\" stroke-linejoin=\"round\"/>\n";
  }
  for (std::size_t i = 0; i < now.robots.size(); ++i) {
    std::vector<Eigen::Vector2d> piece;
    std::string piece_colour;
    const auto flush = [&] {
      if (piece.size() > 1)
        out << "<polyline class=\"robot-trail\" points=\"" << points(piece) << "\" fill=\"none\" stroke=\""
            << piece_colour << "\" stroke-width=\"1\" stroke-opacity=\"0.7\" stroke-linejoin=\"round\"/>\n";
    };
    for (std::size_t k = first; k <= last; ++k) {
      if (i >= result.steps[k].robots.size()) continue;
      const RobotRecord& robot = result.steps[k].robots[i];
      const RobotStyle style = robot_style(robot);
      const std::string c = std::string_view(style.status) == "assigned" ? style.fill : style.stroke;
      const Eigen::Vector2d p = at(robot.pose.x, robot.pose.y);
      if (!piece.empty() && c != piece_colour) {  // the segment into step k has step k's colour
        const Eigen::Vector2d joint = piece.back();
        flush();
        piece = {joint};
      }
      piece_colour = c;
      piece.push_back(p);
    }
    flush();
  }

  // The estimates: with labelled measurements each target's, with its team's lines; tracking from
  // detections, the step's detections over the trails, then the tracks (the estimates) and the
  // lines of the teams planned on them; clipped to the plot, as clutter and its tracks may lie
  // past the world's edge.
  if (now.detection) {
    const std::string clip = "detections-" + std::to_string(last);
    out << plot_clip(clip, plot) << detection_layer(result, now, plot, clip) << track_team_lines(now, plot)
        << track_layer(now, plot, clip);
  } else {
    out << estimate_layer(now, plot);
  }
  for (std::size_t j = 0; j < now.targets.size(); ++j) {
    const TargetRecord& target = now.targets[j];
    if (!target.alive) continue;
    const Eigen::Vector2d p = at(target.truth.x(), target.truth.y());
    const double error = (target.estimate.mean - target.truth).norm();
    out << target_dot(p.x(), p.y(), colour(static_cast<int>(j)),
                      "target " + std::to_string(j) +
                          (target.estimated ? ": error " + general(error) + " m, tr(P) " +
                                                  general(target.estimate.covariance.trace()) + " m\u00B2"
                                            : ": no confirmed track"));
  }
  for (std::size_t i = 0; i < now.robots.size(); ++i) {
    const RobotRecord& robot = now.robots[i];
    const RobotStyle style = robot_style(robot);
    std::string tooltip = "robot " + std::to_string(i) + ": " + style.status;
    if (robot.target >= 0) tooltip += " to target " + std::to_string(robot.target);
    if (robot.track >= 0) tooltip += ", planned for track " + std::to_string(robot.track);
    out << robot_shape(plot.map_x(robot.pose.x), plot.map_y(robot.pose.y), -robot.pose.theta, style, tooltip);
  }
  out << "</g>\n";
  return out.str();
}

/// A legend entry of snapshots.svg: its label and a sample, drawn at its centre in a colour.
struct LegendEntry {
  std::string label{};
  std::string (*sample)(double, double, const std::string&) = nullptr;
};

/// Tracking from detections: the tracks (as track_layer draws them) and the detections.
void add_track_entries(std::vector<LegendEntry>& entries, const Scenario& scenario) {
  entries.push_back({"confirmed track, its id, 95 % ellipse", [](double x, double y, const std::string& c) {
                       return track_shape(x - 4, y + 1, 11.0, 5.5, 0.0, c, TrackLook::confirmed, 7, "");
                     }});
  entries.push_back({"tentative track", [](double x, double y, const std::string&) {
                       return track_shape(x, y, 11.0, 5.5, 0.0, kUnpairedTrack, TrackLook::tentative, 0, "");
                     }});
  entries.push_back({"false track (confirmed, no target near)", [](double x, double y, const std::string&) {
                       return track_shape(x - 4, y - 4, 11.0, 5.5, 0.0, kUnpairedTrack, TrackLook::false_track, 9, "");
                     }});
  entries.push_back({"detection of a target", [](double x, double y, const std::string& c) {
                       return detection_mark({{x - 6, y + 2}}, c, false) + detection_mark({{x + 5, y - 2}}, c, false);
                     }});
  entries.push_back({"clutter (false detection)", [](double x, double y, const std::string&) {
                       return detection_mark({{x - 6, y + 2}}, kClutterColour, true) +
                              detection_mark({{x + 5, y - 2}}, kClutterColour, true);
                     }});
  const auto unpointed = [](const RobotSpec& robot) { return robot.sensor != SensorKind::range_bearing; };
  if (std::ranges::any_of(scenario.fleet.robots, unpointed))
    entries.push_back({"bearing: ray, range: arc", [](double x, double y, const std::string& c) {
                         return detection_mark({{x - 14, y + 4}, {x + 2, y - 6}}, c, false) +
                                detection_mark({{x - 2, y + 6}, {x + 6, y + 3}, {x + 12, y - 3}, {x + 14, y - 7}}, c, false);
                       }});
}

}  // namespace

std::string render_snapshots_svg(const SimulationResult& result, const FigureSettings& figures) {
  validate(result);
  const double trail = figures.trail_seconds;
  if (!std::isfinite(trail)) throw InvalidInput("figures.trail_seconds", "not finite (" + general(trail) + ")");
  const std::vector<std::size_t> shown = snapshot_steps(result, figures.snapshot_times);
  const Extent extent = drawn_extent(result, shown, trail);

  // One view for all panels: equal metres per pixel on both axes, the same ticks on both.
  const double span_x = extent.x_hi - extent.x_lo, span_y = extent.y_hi - extent.y_lo;
  const double scale = kMapPixels / std::max(span_x, span_y);
  const double step = svg::nice_step(0.0, std::max(span_x, span_y), static_cast<int>(kMapPixels / 50.0), false);
  svg::Plot view{.width = span_x * scale, .height = span_y * scale,
                 .x = svg::linear_scale(extent.x_lo, extent.x_hi, step, false),
                 .y = svg::linear_scale(extent.y_lo, extent.y_hi, step, false)};
  const double left = 34.0 + svg::kCharWidth * static_cast<double>(view.y.label_chars()), right = 16.0;
  const double title_h = 40.0, panel_title_h = 22.0, bottom = 54.0;
  const std::size_t columns = std::min(shown.size(), kMaxColumns), rows = (shown.size() + columns - 1) / columns;
  const double cell_w = left + view.width + right, cell_h = panel_title_h + view.height + bottom;
  const double width = std::max(static_cast<double>(columns) * cell_w, 360.0);

  // Legend below the panels, wrapped to the figure's width; samples are 28 px wide.
  bool any_failed = false, any_idle = false, any_untargeted = false;
  for (const std::size_t k : shown) {
    for (const RobotRecord& robot : result.steps[k].robots) {
      any_failed = any_failed || robot.status == RobotStatus::failed;
      any_idle = any_idle || std::string_view(robot_style(robot).status) == "idle";
      any_untargeted = any_untargeted || robot_style(robot).fill == kTrackTeamFill;
    }
  }
  const std::string c0 = colour(0);
  std::vector<LegendEntry> entries;
  // Plain functions: the legend samples reuse the panels' shapes.
  entries.push_back({"robot in a team (its target's colour)", [](double x, double y, const std::string& c) {
                       return robot_shape(x, y, 0.0, RobotStyle{c, "#1a1a1a", "assigned"}, "");
                     }});
  if (any_untargeted)
    entries.push_back({"robot in a team of a track with no target", [](double x, double y, const std::string&) {
                         return robot_shape(x, y, 0.0, RobotStyle{kTrackTeamFill, "#1a1a1a", "assigned"}, "");
                       }});
  if (any_idle)
    entries.push_back({"idle robot", [](double x, double y, const std::string&) {
                         return robot_shape(x, y, 0.0, RobotStyle{"white", kIdleStroke, "idle"}, "");
                       }});
  if (any_failed)
    entries.push_back({"failed robot", [](double x, double y, const std::string&) {
                         return robot_shape(x, y, 0.0, RobotStyle{kFailedFill, kFailedStroke, "failed"}, "");
                       }});
  entries.push_back({"true target position", [](double x, double y, const std::string& c) { return target_dot(x, y, c, ""); }});
  const bool tracked = std::ranges::any_of(shown, [&](std::size_t k) { return result.steps[k].detection.has_value(); });
  if (tracked)
    add_track_entries(entries, result.scenario);
  else
    entries.push_back({"estimate, 95 % ellipse", [](double x, double y, const std::string& c) {
                         return ellipse_shape(x, y, 12.0, 6.0, 0.0, c) + estimate_cross(x, y, c);
                       }});
  entries.push_back({"trail, last " + general(trail) + " s", [](double x, double y, const std::string& c) {
                       return "<path class=\"legend-line\" d=\"M" + px(x - 14) + " " + px(y) + "h28\" stroke=\"" + c +
                              "\" stroke-width=\"1.6\"/>\n";
                     }});
  entries.push_back({tracked ? "team member to its track" : "team member to estimate", [](double x, double y, const std::string& c) {
                       return "<path class=\"legend-line\" d=\"M" + px(x - 14) + " " + px(y) + "h28\" stroke=\"" + c +
                              "\" stroke-width=\"0.9\" stroke-dasharray=\"4 3\"/>\n";
                     }});
  if (result.scenario.fleet.communication) {
    entries.push_back({"radio link", [](double x, double y, const std::string&) { return radio_link(x - 14, y, x + 14, y, false); }});
    entries.push_back({"link that lost a message",
                       [](double x, double y, const std::string&) { return radio_link(x - 14, y, x + 14, y, true); }});
  }
  if (any_sensing_limit(result.scenario))
    entries.push_back({"sensing region", [](double x, double y, const std::string& c) {
                         return region_shape(x - 12, y + 6, -std::numbers::pi / 4, 22.0, 1.2, c);
                       }});
  std::size_t targets = 0;
  for (const std::size_t k : shown) targets = std::max(targets, result.steps[k].targets.size());
  std::string legend;
  double lx = 16.0, ly = title_h + static_cast<double>(rows) * cell_h + 4.0;
  const auto place = [&](const std::string& label, double extra) {
    const double w = 28.0 + 8.0 + svg::kCharWidth * static_cast<double>(svg::text_length(label)) + extra;
    if (lx + w > width - 8.0 && lx > 16.0) lx = 16.0, ly += 22.0;
    const double x = lx;
    lx += w + 18.0;
    return x;
  };
  for (const LegendEntry& entry : entries) {
    const double x = place(entry.label, 0.0);
    legend += entry.sample(x + 14.0, ly, c0) + svg::legend_text(x + 36.0, ly, entry.label);
  }
  if (name_targets(targets)) {
    lx = 16.0, ly += 22.0;
    for (std::size_t j = 0; j < targets; ++j) {
      const std::string label = "target " + std::to_string(j);
      const double x = place(label, -20.0);
      legend += target_dot(x + 8.0, ly, colour(static_cast<int>(j)), "") + svg::legend_text(x + 16.0, ly, label);
    }
  }
  const double height = ly + 22.0;

  std::ostringstream out;
  out << svg::open_document(width, height) << svg::kBackground << "<text class=\"title\" x=\"" << px(width / 2)
      << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" << escape(title(result))
      << "</text>\n";
  for (std::size_t p = 0; p < shown.size(); ++p) {
    svg::Plot plot = view;
    plot.left = static_cast<double>(p % columns) * cell_w + left;
    plot.top = title_h + static_cast<double>(p / columns) * cell_h + panel_title_h;
    out << snapshot_panel(result, plot, trail_start(result, trail, shown[p]), shown[p]);
  }
  out << "<g class=\"legend\">\n" << legend << "</g>\n</svg>\n";
  return out.str();
}

// --- tracking -----------------------------------------------------------------------------------

namespace {

/// One line of a tracking.svg panel: its value at each step (NaN: a gap), and how it is drawn.
struct PanelLine {
  std::vector<double> values{};
  std::string name{}, colour{};
  const char* kind = "target-line";  ///< the polyline's class
  bool thick = false;                ///< a mean or a total
};

/// A legend entry of a panel: a line sample and its label.
struct PanelKey {
  std::string label{}, colour{};
  bool thick = false;
};

/// A panel over time: its lines, their legend, and its y axis.
struct TimePanel {
  std::string y_label{};
  std::vector<PanelLine> lines{};
  std::vector<PanelKey> keys{};
  bool may_be_logarithmic = false;  ///< a trace that falls by decades
  std::string context{};            ///< the values drawn, for an InvalidInput on a range too wide
};

/// The panels of a target-wise quantity: a thin line per target (`value` of its record; gaps where
/// it is not there or has no estimate), and a thick one of `mean` over the step's targets.
TimePanel target_panel(const SimulationResult& result, std::size_t targets, std::string y_label, std::string mean_name,
                       double (*value)(const TargetRecord&), const std::function<double(const StepRecord&)>& mean) {
  constexpr double absent = std::numeric_limits<double>::quiet_NaN();
  TimePanel panel{.y_label = std::move(y_label), .context = "steps[].targets[]"};
  for (std::size_t j = 0; j < targets; ++j) {
    PanelLine line{.name = "target " + std::to_string(j), .colour = colour(static_cast<int>(j))};
    for (const StepRecord& step : result.steps) {
      const bool shown = j < step.targets.size() && step.targets[j].alive && step.targets[j].estimated;
      line.values.push_back(shown ? value(step.targets[j]) : absent);
    }
    panel.lines.push_back(std::move(line));
  }
  if (targets > 0) {
    PanelLine line{.name = mean_name, .colour = kMeanColour, .kind = "mean-line", .thick = true};
    for (const StepRecord& step : result.steps) line.values.push_back(mean(step));
    panel.lines.push_back(std::move(line));
  }
  // A line sample per target (one for all once colours repeat) and the mean.
  if (name_targets(targets))
    for (std::size_t j = 0; j < targets; ++j) panel.keys.push_back({"target " + std::to_string(j), colour(static_cast<int>(j))});
  else
    panel.keys.push_back({"each target", colour(0)});
  if (targets > 0) panel.keys.push_back({std::move(mean_name), kMeanColour, true});
  return panel;
}

/// Tracking from detections: GOSPA² (DESIGN.md §9) and its three parts, which sum to it, per step.
TimePanel gospa_panel(const SimulationResult& result) {
  constexpr double absent = std::numeric_limits<double>::quiet_NaN();
  TimePanel panel{.y_label = "GOSPA\u00B2 (m\u00B2)", .context = "steps[].detection.gospa"};
  panel.lines = {{.name = "total d\u00B2", .colour = kMeanColour, .kind = "gospa-line", .thick = true},
                 {.name = "localisation", .colour = svg::kPalette[0], .kind = "gospa-part"},
                 {.name = "missed targets", .colour = svg::kPalette[2], .kind = "gospa-part"},
                 {.name = "false tracks", .colour = kFalseTrack, .kind = "gospa-part"}};
  for (const StepRecord& step : result.steps) {
    const std::optional<DetectionRecord>& d = step.detection;
    const std::array<double, 4> values = d ? std::array{d->gospa * d->gospa, d->gospa_localisation, d->gospa_missed,
                                                        d->gospa_false}
                                           : std::array{absent, absent, absent, absent};
    for (std::size_t n = 0; n < values.size(); ++n) panel.lines[n].values.push_back(values[n]);
  }
  for (const PanelLine& line : panel.lines) panel.keys.push_back({line.name, line.colour, line.thick});
  return panel;
}

/// The decentralized loop of detections: GOSPA between two robots' confirmed tracks, the max
/// and the mean over the pairs of robots up, per step.
TimePanel belief_gospa_panel(const SimulationResult& result) {
  constexpr double absent = std::numeric_limits<double>::quiet_NaN();
  TimePanel panel{.y_label = "belief GOSPA (m)", .context = "steps[].detection.belief_gospa_max"};
  panel.lines = {{.name = "max over robot pairs", .colour = kMeanColour, .kind = "belief-gospa-line", .thick = true},
                 {.name = "mean over robot pairs", .colour = svg::kPalette[0], .kind = "belief-gospa-mean"}};
  for (const StepRecord& step : result.steps) {
    const std::optional<DetectionRecord>& d = step.detection;
    panel.lines[0].values.push_back(d ? d->belief_gospa_max : absent);
    panel.lines[1].values.push_back(d ? d->belief_gospa_mean : absent);
  }
  for (const PanelLine& line : panel.lines) panel.keys.push_back({line.name, line.colour, line.thick});
  return panel;
}

}  // namespace

std::string render_tracking_svg(const SimulationResult& result) {
  validate(result);
  // Targets may come and go (tracking from detections): a target's lines have gaps at the steps
  // where it is not there or has no estimate.
  std::size_t targets = 0;
  for (const StepRecord& step : result.steps) targets = std::max(targets, step.targets.size());
  const bool tracked = std::ranges::any_of(result.steps, [](const StepRecord& step) { return step.detection.has_value(); });

  // tr(P) and the error per target; the decentralized loop adds the belief spread, whose thick
  // line is the worst target's (of detections: the GOSPA between robots' beliefs); tracking from
  // detections, GOSPA.
  std::vector<TimePanel> panels;
  panels.push_back(target_panel(result, targets, "tr(P) (m\u00B2)", "mean over targets",
                                [](const TargetRecord& t) { return t.estimate.covariance.trace(); }, mean_covariance_trace));
  panels.back().may_be_logarithmic = true;
  panels.push_back(target_panel(result, targets, "error (m)", "err_T (mean)",
                                [](const TargetRecord& t) { return (t.estimate.mean - t.truth).norm(); }, mean_estimation_error));
  if (result.scenario.fleet.communication && tracked)
    panels.push_back(belief_gospa_panel(result));
  else if (result.scenario.fleet.communication)
    panels.push_back(target_panel(result, targets, "belief spread (m)", "worst target",
                                  [](const TargetRecord& t) { return t.spread; }, [](const StepRecord& step) {
                                    return std::ranges::max(step.targets, {}, &TargetRecord::spread).spread;
                                  }));
  if (tracked) panels.push_back(gospa_panel(result));

  // Layout: title, panels of equal height sharing the time axis, legends right of each.
  const double width = 760.0, title_h = 40.0, panel_h = 190.0, gap = 22.0, bottom = 54.0;
  const auto count = static_cast<double>(panels.size());
  const double height = title_h + count * panel_h + (count - 1.0) * gap + bottom;
  std::size_t name_chars = 0;
  for (const TimePanel& panel : panels)
    for (const PanelKey& key : panel.keys) name_chars = std::max(name_chars, svg::text_length(key.label));
  const double legend_w = 56.0 + svg::kCharWidth * static_cast<double>(name_chars);

  std::vector<svg::Plot> plots(panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const PanelLine& line : panels[p].lines)
      for (const double v : line.values)
        if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    svg::Plot& plot = plots[p];
    plot.top = title_h + static_cast<double>(p) * (panel_h + gap);
    plot.height = panel_h;
    plot.inset = 4.0;
    // A trace that starts decades above where it settles is unreadable on a linear axis.
    if (panels[p].may_be_logarithmic && lo > 0.0 && hi / lo > 100.0)
      plot.y = svg::log_scale(lo, hi, static_cast<int>(panel_h / 28.0));
    else
      plot.y = svg::nice_scale(0.0, hi > 0.0 ? hi : 1.0, static_cast<int>(panel_h / 40.0), false, true, panels[p].context);
  }
  std::size_t label_chars = 0;
  for (const svg::Plot& plot : plots) label_chars = std::max(label_chars, plot.y.label_chars());
  const double left = 34.0 + svg::kCharWidth * static_cast<double>(label_chars);
  const double plot_w = width - left - legend_w;
  const svg::Scale time = svg::nice_scale(result.steps.front().time, result.steps.back().time,
                                          static_cast<int>(plot_w / 60.0), false, true, "steps[].time");

  std::ostringstream out;
  out << svg::open_document(width, height) << svg::kBackground << "<text class=\"title\" x=\"" << px(left + plot_w / 2)
      << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" font-weight=\"bold\">" << escape(title(result))
      << "</text>\n";
  for (std::size_t p = 0; p < panels.size(); ++p) {
    svg::Plot& plot = plots[p];
    plot.left = left;
    plot.width = plot_w;
    plot.x = time;
    const bool last = p + 1 == panels.size();
    out << "<g class=\"panel\">\n" << svg::axes(plot, last ? "time (s)" : "", panels[p].y_label, last);
    for (const PanelLine& series : panels[p].lines) {
      // One polyline per run of steps with a value.
      for (std::size_t k = 0; k < result.steps.size();) {
        std::vector<Eigen::Vector2d> line;
        for (; k < result.steps.size() && !std::isnan(series.values[k]); ++k)
          line.emplace_back(plot.map_x(result.steps[k].time), plot.map_y(series.values[k]));
        for (; k < result.steps.size() && std::isnan(series.values[k]); ++k) {
        }
        if (line.empty()) continue;
        out << "<polyline class=\"" << series.kind << "\" points=\"" << points(line) << "\" fill=\"none\" stroke=\""
            << series.colour << "\" stroke-width=\"" << (series.thick ? "2.6" : "1.1")
            << "\" stroke-linejoin=\"round\"><title>" << escape(series.name) << "</title></polyline>\n";
      }
    }
    for (std::size_t e = 0; e < panels[p].keys.size(); ++e) {
      const PanelKey& key = panels[p].keys[e];
      const double ly = plot.top + 10.0 + 18.0 * static_cast<double>(e), lx = plot.right() + 14.0;
      out << "<path class=\"legend-line\" d=\"M" << px(lx) << " " << px(ly) << "h28\" stroke=\"" << key.colour
          << "\" stroke-width=\"" << (key.thick ? "2.6" : "1.1") << "\"/>\n"
          << svg::legend_text(lx + 36, ly, key.label);
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace mrtt
