#include "mrtt/report/simulation_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <string_view>
#include <vector>

#include "mrtt/solve/solve.hpp"
#include "mrtt/estimation/confidence_ellipse.hpp"
#include "mrtt/error.hpp"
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
std::string ellipse_shape(double x, double y, double rx, double ry, double angle, const std::string& stroke) {
  return "<ellipse class=\"ellipse\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" rx=\"" + px(rx) + "\" ry=\"" + px(ry) +
         "\" transform=\"rotate(" + px(angle) + " " + px(x) + " " + px(y) + ")\" fill=\"" + stroke +
         "\" fill-opacity=\"0.12\" stroke=\"" + stroke + "\" stroke-width=\"1.2\"/>\n";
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
    out << "<clipPath id=\"" << clip << "\"><rect x=\"" << px(plot.left) << "\" y=\"" << px(plot.top)
        << "\" width=\"" << px(plot.width) << "\" height=\"" << px(plot.height) << "\"/></clipPath>\n";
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

  // Team lines under the markers they join: member to the estimate it plans on.
  for (std::size_t j = 0; j < now.targets.size(); ++j) {
    const TargetRecord& target = now.targets[j];
    if (!target.alive || !target.estimated) continue;  // targets come and go with a tracker of detections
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
    out << robot_shape(plot.map_x(robot.pose.x), plot.map_y(robot.pose.y), -robot.pose.theta, style, tooltip);
  }
  out << "</g>\n";
  return out.str();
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
  bool any_failed = false, any_idle = false;
  for (const std::size_t k : shown) {
    for (const RobotRecord& robot : result.steps[k].robots) {
      any_failed = any_failed || robot.status == RobotStatus::failed;
      any_idle = any_idle || std::string_view(robot_style(robot).status) == "idle";
    }
  }
  const std::string c0 = colour(0);
  struct Entry {
    std::string label{};
    std::string (*sample)(double, double, const std::string&) = nullptr;  // draws at the sample's centre
  };
  std::vector<Entry> entries;
  // Plain functions: the legend samples reuse the panels' shapes.
  entries.push_back({"robot in a team (its target's colour)", [](double x, double y, const std::string& c) {
                       return robot_shape(x, y, 0.0, RobotStyle{c, "#1a1a1a", "assigned"}, "");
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
  entries.push_back({"estimate, 95 % ellipse", [](double x, double y, const std::string& c) {
                       return ellipse_shape(x, y, 12.0, 6.0, 0.0, c) + estimate_cross(x, y, c);
                     }});
  entries.push_back({"trail, last " + general(trail) + " s", [](double x, double y, const std::string& c) {
                       return "<path class=\"legend-line\" d=\"M" + px(x - 14) + " " + px(y) + "h28\" stroke=\"" + c +
                              "\" stroke-width=\"1.6\"/>\n";
                     }});
  entries.push_back({"team member to estimate", [](double x, double y, const std::string& c) {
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
  for (const Entry& entry : entries) {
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

std::string render_tracking_svg(const SimulationResult& result) {
  validate(result);
  // Targets may come and go (tracking from detections): a target's lines have gaps at the steps
  // where it is not there or has no estimate.
  std::size_t targets = 0;
  for (const StepRecord& step : result.steps) targets = std::max(targets, step.targets.size());
  constexpr double absent = std::numeric_limits<double>::quiet_NaN();

  // values[panel][series][k]: series 0..M-1 the targets, M their mean (none without targets); the
  // decentralized loop adds a third panel, the belief spread, whose last series is the worst target's.
  const std::size_t panels = result.scenario.fleet.communication ? 3 : 2;
  const std::size_t series_count = targets > 0 ? targets + 1 : 0;
  std::vector<std::vector<std::vector<double>>> values(panels, std::vector<std::vector<double>>(series_count));
  for (const StepRecord& step : result.steps) {
    for (std::size_t j = 0; j < targets; ++j) {
      const bool shown = j < step.targets.size() && step.targets[j].alive && step.targets[j].estimated;
      const TargetRecord& target = shown ? step.targets[j] : TargetRecord{};
      values[0][j].push_back(shown ? target.estimate.covariance.trace() : absent);
      values[1][j].push_back(shown ? (target.estimate.mean - target.truth).norm() : absent);
      if (panels == 3) values[2][j].push_back(shown ? target.spread : absent);
    }
    if (targets > 0) {
      values[0][targets].push_back(mean_covariance_trace(step));
      values[1][targets].push_back(mean_estimation_error(step));
      if (panels == 3)
        values[2][targets].push_back(std::ranges::max(step.targets, {}, &TargetRecord::spread).spread);
    }
  }

  // Layout: title, panels of equal height sharing the time axis, legends right of each.
  const double width = 760.0, title_h = 40.0, panel_h = 190.0, gap = 22.0, bottom = 54.0;
  const double height = title_h + static_cast<double>(panels) * panel_h + static_cast<double>(panels - 1) * gap + bottom;
  const std::vector<std::string> means = {"mean over targets", "err_T (mean)", "worst target"};
  std::size_t name_chars = 0;
  for (std::size_t panel = 0; panel < panels; ++panel) name_chars = std::max(name_chars, svg::text_length(means[panel]));
  if (!name_targets(targets)) name_chars = std::max(name_chars, svg::text_length("each target"));
  const double legend_w = 56.0 + svg::kCharWidth * static_cast<double>(name_chars);

  std::vector<svg::Plot> plots(panels);
  for (std::size_t panel = 0; panel < panels; ++panel) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    for (const auto& series : values[panel])
      for (const double v : series)
        if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    svg::Plot& plot = plots[panel];
    plot.top = title_h + static_cast<double>(panel) * (panel_h + gap);
    plot.height = panel_h;
    plot.inset = 4.0;
    // A trace that starts decades above where it settles is unreadable on a linear axis.
    if (panel == 0 && lo > 0.0 && hi / lo > 100.0)
      plot.y = svg::log_scale(lo, hi, static_cast<int>(panel_h / 28.0));
    else
      plot.y = svg::nice_scale(0.0, hi > 0.0 ? hi : 1.0, static_cast<int>(panel_h / 40.0), false, true,
                               "steps[].targets[]");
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
  const std::vector<std::string> y_labels = {"tr(P) (m\u00B2)", "error (m)", "belief spread (m)"};
  for (std::size_t panel = 0; panel < panels; ++panel) {
    svg::Plot& plot = plots[panel];
    plot.left = left;
    plot.width = plot_w;
    plot.x = time;
    out << "<g class=\"panel\">\n"
        << svg::axes(plot, panel + 1 == panels ? "time (s)" : "", y_labels[panel], panel + 1 == panels);
    for (std::size_t s = 0; s < values[panel].size(); ++s) {
      const bool mean = s == targets;
      // One polyline per run of steps with a value.
      for (std::size_t k = 0; k < result.steps.size();) {
        std::vector<Eigen::Vector2d> line;
        for (; k < result.steps.size() && !std::isnan(values[panel][s][k]); ++k)
          line.emplace_back(plot.map_x(result.steps[k].time), plot.map_y(values[panel][s][k]));
        for (; k < result.steps.size() && std::isnan(values[panel][s][k]); ++k) {
        }
        if (line.empty()) continue;
        out << "<polyline class=\"" << (mean ? "mean-line" : "target-line") << "\" points=\"" << points(line)
            << "\" fill=\"none\" stroke=\"" << (mean ? kMeanColour : colour(static_cast<int>(s)))
            << "\" stroke-width=\"" << (mean ? "2.6" : "1.1") << "\" stroke-linejoin=\"round\"><title>"
            << escape(mean ? means[panel] : "target " + std::to_string(s)) << "</title></polyline>\n";
      }
    }
    // Legend: a line sample per target (one for all once colours repeat) and the mean.
    std::vector<std::pair<std::string, std::string>> entries;  // label, colour
    if (name_targets(targets))
      for (std::size_t j = 0; j < targets; ++j) entries.emplace_back("target " + std::to_string(j), colour(static_cast<int>(j)));
    else
      entries.emplace_back("each target", colour(0));
    if (targets > 0) entries.emplace_back(means[panel], kMeanColour);
    for (std::size_t e = 0; e < entries.size(); ++e) {
      const double ly = plot.top + 10.0 + 18.0 * static_cast<double>(e), lx = plot.right() + 14.0;
      const bool mean = e + 1 == entries.size() && targets > 0;
      out << "<path class=\"legend-line\" d=\"M" << px(lx) << " " << px(ly) << "h28\" stroke=\"" << entries[e].second
          << "\" stroke-width=\"" << (mean ? "2.6" : "1.1") << "\"/>\n"
          << svg::legend_text(lx + 36, ly, entries[e].first);
    }
    out << "</g>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace mrtt
