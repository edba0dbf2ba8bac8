#include "mrtt/report/simulation_figures.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace mrtt {
namespace {

using test::SvgAttributes;

/// A hand-made run: M targets on circles, each followed by a team of n robots driving behind it,
/// estimates converging on the truth with shrinking, rotated covariances; one idle robot, and one
/// that fails at step `fail_step`.
SimulationResult circling(int targets, int team_size, int steps, int fail_step = 40) {
  SimulationResult result;
  Scenario& scenario = result.scenario;
  scenario.name = "circles";
  scenario.dt = 0.5;
  scenario.steps = steps;
  scenario.tracker.team_size = team_size;
  const int robots = targets * team_size + 2;
  scenario.fleet.robots.resize(static_cast<std::size_t>(robots));
  scenario.world.targets.resize(static_cast<std::size_t>(targets));
  for (int k = 0; k <= steps; ++k) {
    StepRecord step{.step = k, .time = scenario.dt * k};
    const double t = step.time;
    for (int j = 0; j < targets; ++j) {
      const Eigen::Vector2d centre(4.0 + 6.0 * (j % 3), 5.0 + 7.0 * (j / 3));
      const double phase = 0.12 * t + j;
      TargetRecord target;
      target.truth = centre + 2.5 * Eigen::Vector2d(std::cos(phase), std::sin(phase));
      target.estimate.mean = target.truth + 0.6 * std::exp(-t / 8.0) * Eigen::Vector2d(1.0, -0.5);
      const double angle = 0.3 * j + 0.01 * k;
      Eigen::Matrix2d rotation;
      rotation << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
      const Eigen::Vector2d variances(2.0 * std::exp(-t / 3.0) + 0.004, 0.8 * std::exp(-t / 3.0) + 0.001);
      target.estimate.covariance = rotation * variances.asDiagonal() * rotation.transpose();
      step.targets.push_back(target);
    }
    for (int i = 0; i < robots; ++i) {
      RobotRecord robot;
      const int j = i / team_size;
      if (j < targets) {
        // Behind its target on the circle, side by side when it is a pair.
        const Eigen::Vector2d centre(4.0 + 6.0 * (j % 3), 5.0 + 7.0 * (j / 3));
        const double phase = 0.12 * t + j - 0.6, radius = 2.5 + 0.8 * (i % team_size);
        robot.pose = {centre.x() + radius * std::cos(phase), centre.y() + radius * std::sin(phase),
                      phase + std::numbers::pi / 2};
        robot.status = RobotStatus::assigned;
        robot.target = j;
        step.targets[static_cast<std::size_t>(j)].robots.push_back(i);
      } else {
        // Idle robots drift; the failed one stops where it failed.
        const bool failed = i == robots - 1 && k >= fail_step;
        const double moving = failed ? scenario.dt * fail_step : t;
        robot.pose = {18.0 - 0.05 * moving, 1.0 + (i - robots + 2) * 2.0, std::numbers::pi};
        if (failed) robot.status = RobotStatus::failed;
      }
      step.robots.push_back(robot);
    }
    result.steps.push_back(step);
  }
  return result;
}

using test::count;

/// The contents of every `<g class="panel"...>...</g>`, the groups inside it included.
std::vector<std::string> panels(const std::string& svg) {
  std::vector<std::string> found;
  for (std::size_t i = svg.find("<g class=\"panel\""); i != std::string::npos; i = svg.find("<g class=\"panel\"", i + 1)) {
    std::size_t end = i, open = 1;
    while (open > 0) {
      const std::size_t inner = svg.find("<g ", end + 1), close = svg.find("</g>", end + 1);
      if (inner < close) ++open, end = inner;
      else --open, end = close;
    }
    found.push_back(svg.substr(i, end - i));
  }
  return found;
}

using test::svg_tags;
using test::svg_texts;

/// Pixel position as a linear function of data value along one axis, from its tick labels.
struct AxisMap {
  double offset = 0.0, scale = 0.0;  ///< pixel = offset + scale · value
  double pixel(double value) const { return offset + scale * value; }
  double value(double pixel) const { return (pixel - offset) / scale; }
};

AxisMap axis_map(const std::string& svg, const std::string& cls, const std::string& coordinate) {
  const auto ticks = svg_texts(svg, cls);
  EXPECT_GE(ticks.size(), 2U) << cls;
  if (ticks.size() < 2) return {};
  const double v0 = std::stod(ticks.front().second), v1 = std::stod(ticks.back().second);
  const double p0 = std::stod(ticks.front().first.at(coordinate)), p1 = std::stod(ticks.back().first.at(coordinate));
  const double scale = (p1 - p0) / (v1 - v0);
  return {p0 - scale * v0, scale};
}

std::vector<std::pair<double, double>> polyline_points(const std::string& points) {
  std::vector<std::pair<double, double>> parsed;
  std::istringstream in(points);
  for (std::string pair; in >> pair;) {
    const std::size_t comma = pair.find(',');
    parsed.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return parsed;
}

/// The numbers of an SVG path's d attribute (M/L/l/m/h/Z commands only in these figures).
std::vector<double> path_numbers(const std::string& d) {
  std::vector<double> values;
  static const std::regex number(R"(-?[0-9]+(\.[0-9]+)?)");
  for (std::sregex_iterator m(d.begin(), d.end(), number), end; m != end; ++m) values.push_back(std::stod(m->str()));
  return values;
}

/// Eigenvalues of a symmetric 2x2 matrix, larger first, by the closed form.
std::pair<double, double> eigenvalues(const Eigen::Matrix2d& p) {
  const double mean = 0.5 * (p(0, 0) + p(1, 1));
  const double radius = std::hypot(0.5 * (p(0, 0) - p(1, 1)), p(0, 1));
  return {mean + radius, mean - radius};
}

TEST(SnapshotsSvg, OnePanelPerDistinctSnapshotStep) {
  FigureSettings figures;
  SimulationResult result = circling(3, 1, 150);  // t = 0 .. 75 s
  // 30.1 s is nearest to the 30 s step again, -5 s clamps to 0, 1000 s to the last step.
  figures.snapshot_times = {0.0, 30.0, 30.1, 60.0, 1000.0, -5.0};
  const std::string svg = render_snapshots_svg(result, figures);
  const auto found = svg_tags(svg, "<g class=\"panel\"");
  ASSERT_EQ(found.size(), 4U);
  EXPECT_EQ(found[0].at("data-step"), "0");
  EXPECT_EQ(found[1].at("data-step"), "60");
  EXPECT_EQ(found[2].at("data-step"), "120");
  EXPECT_EQ(found[3].at("data-step"), "150");
  std::vector<std::string> titles;
  for (const auto& [attributes, text] : svg_texts(svg, "panel-title")) titles.push_back(text);
  EXPECT_EQ(titles, (std::vector<std::string>{"t = 0 s", "t = 30 s", "t = 60 s", "t = 75 s"}));

  figures.snapshot_times.clear();  // no times: the final state
  EXPECT_EQ(svg_tags(render_snapshots_svg(result, figures), "<g class=\"panel\"")[0].at("data-step"), "150");
}

TEST(SnapshotsSvg, PanelsDrawEveryRobotTargetEllipseAndTeamMember) {
  FigureSettings figures;
  for (const int team_size : {1, 2}) {
    SimulationResult result = circling(4, team_size, 150);
    figures.snapshot_times = {0.0, 30.0, 60.0};
    const std::string svg = render_snapshots_svg(result, figures);
    const std::vector<std::string> shown = panels(svg);
    ASSERT_EQ(shown.size(), 3U);
    const int steps[] = {0, 60, 120};
    for (std::size_t p = 0; p < shown.size(); ++p) {
      const StepRecord& step = result.steps[static_cast<std::size_t>(steps[p])];
      const std::string& panel = shown[p];
      std::map<std::string, std::size_t> status;
      for (const RobotRecord& robot : step.robots)
        ++status[robot.status == RobotStatus::assigned ? "assigned" : robot.status == RobotStatus::idle ? "idle" : "failed"];
      std::size_t members = 0;
      for (const TargetRecord& target : step.targets) members += target.robots.size();
      SCOPED_TRACE("team size " + std::to_string(team_size) + ", panel " + std::to_string(p));
      EXPECT_EQ(count(panel, "<path class=\"robot "), step.robots.size());
      for (const char* kind : {"assigned", "idle", "failed"})
        EXPECT_EQ(count(panel, std::string("<path class=\"robot ") + kind + "\""), status[kind]) << kind;
      EXPECT_EQ(count(panel, "<path class=\"failed-cross\""), status["failed"]);
      EXPECT_EQ(count(panel, "<circle class=\"target\""), step.targets.size());
      EXPECT_EQ(count(panel, "<ellipse class=\"ellipse\""), step.targets.size());
      EXPECT_EQ(count(panel, "<path class=\"estimate\""), step.targets.size());
      EXPECT_EQ(count(panel, "<path class=\"team-line\""), members);
      EXPECT_EQ(members, static_cast<std::size_t>(4 * team_size));
    }
    EXPECT_EQ(count(shown[0], "failed"), 0U);  // robot 9 fails at step 40
    EXPECT_GT(count(shown[1], "failed"), 0U);
  }
}

TEST(SnapshotsSvg, TeamsShareTheirTargetsColourAndTargetsDiffer) {
  FigureSettings figures;
  SimulationResult result = circling(5, 2, 60);
  figures.snapshot_times = {20.0};
  const std::string panel = panels(render_snapshots_svg(result, figures)).at(0);
  const auto dots = svg_tags(panel, "<circle class=\"target\"");
  const auto robots = svg_tags(panel, "<path class=\"robot ");
  const StepRecord& step = result.steps.back();
  ASSERT_EQ(dots.size(), 5U);
  ASSERT_EQ(robots.size(), step.robots.size());
  for (std::size_t j = 0; j < dots.size(); ++j)
    for (std::size_t other = 0; other < j; ++other) EXPECT_NE(dots[j].at("fill"), dots[other].at("fill"));
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotRecord& robot = step.robots[i];
    if (robot.status == RobotStatus::assigned)
      EXPECT_EQ(robots[i].at("fill"), dots[static_cast<std::size_t>(robot.target)].at("fill")) << "robot " << i;
    else
      EXPECT_TRUE(std::none_of(dots.begin(), dots.end(), [&](const SvgAttributes& d) { return d.at("fill") == robots[i].at("fill"); }))
          << "robot " << i << " is in no team";
  }
  const auto lines = svg_tags(panel, "<path class=\"team-line\"");
  ASSERT_EQ(lines.size(), 10U);
  for (std::size_t l = 0; l < lines.size(); ++l) EXPECT_EQ(lines[l].at("stroke"), dots[l / 2].at("fill"));
}

TEST(SnapshotsSvg, EllipseSemiAxesAreSqrtChiSquareTimesEigenvalues) {
  SimulationResult result = circling(2, 1, 0);
  Eigen::Matrix2d rotated;
  const double angle = std::numbers::pi / 6;  // 30°
  rotated << std::cos(angle), -std::sin(angle), std::sin(angle), std::cos(angle);
  rotated = rotated * Eigen::Vector2d(2.0, 0.5).asDiagonal() * rotated.transpose();
  result.steps[0].targets[0].estimate.covariance << 4.0, 0.0, 0.0, 1.0;
  result.steps[0].targets[1].estimate.covariance = rotated;
  const std::string svg = render_snapshots_svg(result);
  const AxisMap x = axis_map(svg, "tick-x", "x"), y = axis_map(svg, "tick-y", "y");
  ASSERT_GT(x.scale, 0.0);
  EXPECT_NEAR(y.scale, -x.scale, 1e-3 * x.scale) << "equal aspect ratio, y up";
  const auto ellipses = svg_tags(panels(svg).at(0), "<ellipse class=\"ellipse\"");
  ASSERT_EQ(ellipses.size(), 2U);
  const double tolerance = 0.02 / x.scale;  // pixel coordinates have two decimals
  for (std::size_t j = 0; j < 2; ++j) {
    const TargetRecord& target = result.steps[0].targets[j];
    const auto [major, minor] = eigenvalues(target.estimate.covariance);
    EXPECT_NEAR(std::stod(ellipses[j].at("rx")) / x.scale, std::sqrt(5.991 * major), tolerance) << j;
    EXPECT_NEAR(std::stod(ellipses[j].at("ry")) / x.scale, std::sqrt(5.991 * minor), tolerance) << j;
    EXPECT_NEAR(x.value(std::stod(ellipses[j].at("cx"))), target.estimate.mean.x(), tolerance);
    EXPECT_NEAR(y.value(std::stod(ellipses[j].at("cy"))), target.estimate.mean.y(), tolerance);
  }
  // On the page y points down: the major axis at +30° in the world is rotated by -30°.
  const std::string& transform = ellipses[1].at("transform");
  const double drawn = std::stod(transform.substr(transform.find('(') + 1));
  EXPECT_NEAR(std::remainder(drawn + 30.0, 180.0), 0.0, 1e-2) << transform;
  EXPECT_NEAR(std::remainder(std::stod(ellipses[0].at("transform").substr(7)), 180.0), 0.0, 1e-2);
}

TEST(SnapshotsSvg, RobotsPointAlongTheirHeadingAndSitAtTheirPosition) {
  FigureSettings figures;
  SimulationResult result = circling(3, 1, 10);
  const std::vector<double> headings = {0.0, 1.0, -2.5, std::numbers::pi};
  for (std::size_t i = 0; i < headings.size(); ++i) result.steps.back().robots[i].pose.theta = headings[i];
  figures.snapshot_times = {100.0};
  const std::string svg = render_snapshots_svg(result, figures);
  const AxisMap x = axis_map(svg, "tick-x", "x"), y = axis_map(svg, "tick-y", "y");
  const auto robots = svg_tags(panels(svg).at(0), "<path class=\"robot ");
  ASSERT_EQ(robots.size(), result.steps.back().robots.size());
  for (std::size_t i = 0; i < headings.size(); ++i) {
    const std::vector<double> v = path_numbers(robots[i].at("d"));  // tip, then the two back corners
    ASSERT_EQ(v.size(), 6U);
    const double forward_x = v[0] - 0.5 * (v[2] + v[4]), forward_y = v[1] - 0.5 * (v[3] + v[5]);
    EXPECT_NEAR(std::remainder(std::atan2(-forward_y, forward_x) - headings[i], 2 * std::numbers::pi), 0.0, 1e-2) << i;
    const Pose& pose = result.steps.back().robots[i].pose;
    EXPECT_NEAR(x.value((v[0] + v[2] + v[4]) / 3.0), pose.x, 4.0 / x.scale) << "centre, within a few pixels";
    EXPECT_NEAR(y.value((v[1] + v[3] + v[5]) / 3.0), pose.y, 4.0 / x.scale);
  }
}

TEST(SnapshotsSvg, SensingRegionsAreDiscsOrWedgesAboutTheHeadingOnlyWhereLimitsExist) {
  FigureSettings figures;
  SimulationResult result = circling(4, 1, 50);  // robot 5 fails at step 40
  figures.snapshot_times = {100.0};
  EXPECT_EQ(count(render_snapshots_svg(result, figures), "sensing-region"), 0U) << "no limits, no regions";

  const std::vector<double> headings = {0.0, 1.0, -2.5, 3.0};
  for (std::size_t i = 0; i < headings.size(); ++i) result.steps.back().robots[i].pose.theta = headings[i];
  result.scenario.fleet.sensing.max_range = 3.0;
  result.scenario.fleet.robots[0].fov = 1.2;
  result.scenario.fleet.robots[1].fov = 4.0;  // more than a half turn: the arc's large-arc flag
  result.scenario.fleet.robots[2].fov = 0.5;
  result.scenario.fleet.robots[3].max_range = std::numeric_limits<double>::infinity();  // with the shared fov: unlimited
  const std::string svg = render_snapshots_svg(result, figures);
  const AxisMap x = axis_map(svg, "tick-x", "x"), y = axis_map(svg, "tick-y", "y");
  const std::string panel = panels(svg).at(0);
  const auto wedges = svg_tags(panel, "<path class=\"sensing-region\"");
  const auto discs = svg_tags(panel, "<circle class=\"sensing-region\"");
  ASSERT_EQ(wedges.size(), 3U);
  // Robots 4 and 5 have the shared 3 m disc, but 5 has failed: it senses nothing.
  ASSERT_EQ(result.steps.back().robots[5].status, RobotStatus::failed);
  ASSERT_EQ(discs.size(), 1U);
  EXPECT_NEAR(std::stod(discs[0].at("r")), 3.0 * x.scale, 0.02);
  const std::vector<double> fovs = {1.2, 4.0, 0.5};
  for (std::size_t i = 0; i < wedges.size(); ++i) {
    const std::vector<double> v = path_numbers(wedges[i].at("d"));  // apex, first edge, rx ry 0 large 1, second edge
    ASSERT_EQ(v.size(), 11U);
    const Pose& pose = result.steps.back().robots[i].pose;
    EXPECT_NEAR(x.value(v[0]), pose.x, 0.01) << i;
    EXPECT_NEAR(y.value(v[1]), pose.y, 0.01) << i;
    const auto world_angle = [&](double px, double py) { return std::atan2(-(py - v[1]), px - v[0]); };
    const double first = world_angle(v[2], v[3]), second = world_angle(v[9], v[10]);
    EXPECT_NEAR(std::remainder(first - (headings[i] + fovs[i] / 2), 2 * std::numbers::pi), 0.0, 0.01) << i;
    EXPECT_NEAR(std::remainder(second - (headings[i] - fovs[i] / 2), 2 * std::numbers::pi), 0.0, 0.01) << i;
    EXPECT_NEAR(std::hypot(v[2] - v[0], v[3] - v[1]), 3.0 * x.scale, 0.02) << i;
    EXPECT_EQ(v[7], fovs[i] > std::numbers::pi ? 1.0 : 0.0) << "large-arc flag, robot " << i;
    EXPECT_EQ(v[8], 1.0) << "clockwise on the page";
  }
  EXPECT_NE(svg.find(">sensing region</text>"), std::string::npos) << "legend entry";
}

TEST(SnapshotsSvg, TrailsCoverTheLastTrailSeconds) {
  FigureSettings figures;
  SimulationResult result = circling(2, 1, 100);
  figures.snapshot_times = {0.0, 30.0};
  figures.trail_seconds = 10.0;  // 21 steps of 0.5 s
  std::vector<std::string> shown = panels(render_snapshots_svg(result, figures));
  ASSERT_EQ(shown.size(), 2U);
  EXPECT_EQ(count(shown[0], "-trail\""), 0U) << "nothing behind t = 0";
  const auto trails = svg_tags(shown[1], "<polyline class=\"target-trail\"");
  ASSERT_EQ(trails.size(), 2U);
  for (const auto& trail : trails) EXPECT_EQ(polyline_points(trail.at("points")).size(), 21U);
  EXPECT_EQ(count(shown[1], "<polyline class=\"robot-trail\""), result.steps[60].robots.size());
  // The last robot fails at step 40 (t = 20 s): its trail up to t = 22 s changes colour there,
  // in two pieces that meet.
  figures.snapshot_times = {22.0};
  const auto pieces = svg_tags(panels(render_snapshots_svg(result, figures)).at(0), "<polyline class=\"robot-trail\"");
  ASSERT_EQ(pieces.size(), result.steps[44].robots.size() + 1);
  const auto before = polyline_points(pieces[pieces.size() - 2].at("points")), after = polyline_points(pieces.back().at("points"));
  EXPECT_EQ(before.size() + after.size(), 21U + 1U);
  EXPECT_EQ(before.back(), after.front());
  EXPECT_NE(pieces[pieces.size() - 2].at("stroke"), pieces.back().at("stroke"));
  figures.trail_seconds = 0.0;
  shown = panels(render_snapshots_svg(result, figures));
  ASSERT_EQ(shown.size(), 1U);
  EXPECT_EQ(count(shown[0], "-trail\""), 0U) << "no trails when trail_seconds is 0";
}

TEST(SnapshotsSvg, ViewCoversTheWorldAndEverythingDrawn) {
  FigureSettings figures;
  SimulationResult result = circling(2, 1, 4);
  result.steps.back().robots[0].pose.x = -7.0;                     // outside the 20 m world
  result.steps.back().targets[1].estimate.covariance *= 40.0;      // a wide ellipse
  figures.snapshot_times = {0.0, 2.0};
  const std::string svg = render_snapshots_svg(result, figures);
  const auto frames = svg_tags(svg, "<rect class=\"plot-area\"");
  ASSERT_EQ(frames.size(), 2U);
  const auto worlds = svg_tags(svg, "<rect class=\"world\"");
  ASSERT_EQ(worlds.size(), 2U);
  EXPECT_EQ(frames[0].at("width"), frames[1].at("width"));
  const auto inside = [](const SvgAttributes& outer, double x, double y) {
    const double left = std::stod(outer.at("x")), top = std::stod(outer.at("y"));
    return x >= left && x <= left + std::stod(outer.at("width")) && y >= top && y <= top + std::stod(outer.at("height"));
  };
  const std::vector<std::string> shown = panels(svg);
  for (std::size_t p = 0; p < 2; ++p) {
    const SvgAttributes& world = worlds[p];
    EXPECT_TRUE(inside(frames[p], std::stod(world.at("x")), std::stod(world.at("y"))));
    EXPECT_TRUE(inside(frames[p], std::stod(world.at("x")) + std::stod(world.at("width")),
                       std::stod(world.at("y")) + std::stod(world.at("height"))));
    for (const auto& robot : svg_tags(shown[p], "<path class=\"robot ")) {
      const std::vector<double> v = path_numbers(robot.at("d"));
      for (std::size_t c = 0; c < v.size(); c += 2) EXPECT_TRUE(inside(frames[p], v[c], v[c + 1])) << robot.at("d");
    }
    for (const auto& ellipse : svg_tags(shown[p], "<ellipse class=\"ellipse\"")) {
      const double cx = std::stod(ellipse.at("cx")), cy = std::stod(ellipse.at("cy"));
      const double rx = std::stod(ellipse.at("rx")), ry = std::stod(ellipse.at("ry"));
      const std::string& transform = ellipse.at("transform");
      const double angle = std::stod(transform.substr(transform.find('(') + 1)) * std::numbers::pi / 180.0;
      for (int u = 0; u < 72; ++u) {  // the outline, rotated like SVG does
        const double a = rx * std::cos(u * std::numbers::pi / 36), b = ry * std::sin(u * std::numbers::pi / 36);
        const double x = cx + a * std::cos(angle) - b * std::sin(angle), y = cy + a * std::sin(angle) + b * std::cos(angle);
        EXPECT_TRUE(inside(frames[p], x, y) || inside(frames[p], x - 0.05, y - 0.05) || inside(frames[p], x + 0.05, y + 0.05))
            << "panel " << p << " ellipse point " << x << ", " << y;
      }
    }
  }
  const AxisMap x = axis_map(shown[0], "tick-x", "x");
  EXPECT_LE(x.value(std::stod(frames[0].at("x"))), -7.0);
}

TEST(TrackingSvg, OneLinePerTargetPlusTheMeanInEachPanel) {
  const SimulationResult result = circling(3, 2, 80);
  const std::string svg = render_tracking_svg(result);
  const std::vector<std::string> shown = panels(svg);
  ASSERT_EQ(shown.size(), 2U);
  for (const std::string& panel : shown) {
    EXPECT_EQ(count(panel, "<polyline class=\"target-line\""), 3U);
    EXPECT_EQ(count(panel, "<polyline class=\"mean-line\""), 1U);
    for (const auto& line : svg_tags(panel, "<polyline "))
      EXPECT_EQ(polyline_points(line.at("points")).size(), result.steps.size());
  }
  std::vector<std::string> labels;
  for (const auto& [attributes, text] : svg_texts(svg, "y-label")) labels.push_back(text);
  EXPECT_EQ(labels, (std::vector<std::string>{"tr(P) (m\u00B2)", "error (m)"}));
  ASSERT_EQ(svg_texts(svg, "x-label").size(), 1U);
  EXPECT_EQ(svg_texts(svg, "x-label")[0].second, "time (s)");
  EXPECT_EQ(svg_texts(svg, "title")[0].second, "circles \u2014 greedy, team size 2");
}

TEST(TrackingSvg, ErrorPanelPlotsTheEstimationErrorAndItsMean) {
  const SimulationResult result = circling(3, 1, 40);
  const std::string bottom = panels(render_tracking_svg(result)).at(1);
  const AxisMap t = axis_map(bottom, "tick-x", "x"), e = axis_map(bottom, "tick-y", "y");
  const auto lines = svg_tags(bottom, "<polyline ");
  ASSERT_EQ(lines.size(), 4U);
  const double tolerance = 0.02 / -e.scale;
  for (std::size_t s = 0; s < 4; ++s) {
    const auto drawn = polyline_points(lines[s].at("points"));
    for (std::size_t k = 0; k < result.steps.size(); k += 7) {
      double expected = 0.0;
      for (const TargetRecord& target : result.steps[k].targets) {
        const double error = (target.estimate.mean - target.truth).norm();
        expected += s == 3 ? error / 3.0 : 0.0;
      }
      if (s < 3) expected = (result.steps[k].targets[s].estimate.mean - result.steps[k].targets[s].truth).norm();
      EXPECT_NEAR(t.value(drawn[k].first), result.steps[k].time, 0.02 / t.scale);
      EXPECT_NEAR(e.value(drawn[k].second), expected, tolerance) << "series " << s << ", step " << k;
    }
  }
}

TEST(TrackingSvg, TraceUsesALogAxisWhenItFallsByDecades) {
  // circling's traces fall from 2.8 to 0.005: a log axis with equally spaced powers of ten.
  const std::string top = panels(render_tracking_svg(circling(2, 1, 60))).at(0);
  const auto ticks = svg_texts(top, "tick-y");
  ASSERT_GE(ticks.size(), 3U);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const double value = std::stod(ticks[i].second);
    EXPECT_NEAR(std::log10(value), std::round(std::log10(value)), 1e-9) << ticks[i].second;
    if (i >= 2) {
      EXPECT_NEAR(std::stod(ticks[i].first.at("y")) - std::stod(ticks[i - 1].first.at("y")),
                  std::stod(ticks[i - 1].first.at("y")) - std::stod(ticks[i - 2].first.at("y")), 0.02);
    }
  }
  EXPECT_EQ(ticks.front().second, "0.001");
  EXPECT_EQ(ticks.back().second, "10");
  // A trace that stays within a factor of 100 keeps the linear axis from 0.
  SimulationResult steady = circling(2, 1, 4);
  const std::string linear = panels(render_tracking_svg(steady)).at(0);
  EXPECT_EQ(svg_texts(linear, "tick-y").front().second, "0");
}

TEST(Figures, NonFiniteOrInconsistentInputIsRefusedNamingTheStep) {
  FigureSettings figures;
  using test::refusal_message;
  SimulationResult result = circling(3, 1, 20);
  result.steps[7].targets[1].estimate.covariance(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result, figures); }), "steps[7].targets[1].estimate.covariance: not finite");
  EXPECT_EQ(refusal_message([&] { render_tracking_svg(result); }), "steps[7].targets[1].estimate.covariance: not finite");
  result = circling(3, 1, 20);
  result.steps[3].robots[2].pose.x = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal_message([&] { render_tracking_svg(result); }), "steps[3].robots[2].pose.x: not finite (inf)");
  result = circling(3, 1, 20);
  result.steps[12].targets[0].truth.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result, figures); }), "steps[12].targets[0].truth.y: not finite (nan)");
  result = circling(3, 1, 20);
  result.steps[5].targets[2].robots.push_back(99);
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result, figures); }),
            "steps[5].targets[2].robots: robot 99 is not a robot of the step");
  // Targets may come and go (tracking from detections): a step without target 2 is a gap in its
  // lines, not a refusal.
  result = circling(3, 1, 20);
  const std::string whole = render_tracking_svg(result);
  result.steps[9].targets.pop_back();
  result.steps[9].robots[2].target = -1;
  EXPECT_EQ(refusal_message([&] { render_tracking_svg(result); }), "accepted");
  EXPECT_NE(render_tracking_svg(result), whole);
  result = circling(3, 1, 20);
  figures.snapshot_times = {0.0, std::numeric_limits<double>::quiet_NaN()};
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result, figures); }), "figures.snapshot_times[1]: not finite (nan)");
  result = circling(3, 1, 20);
  figures.trail_seconds = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result, figures); }), "figures.trail_seconds: not finite (inf)");
  EXPECT_EQ(refusal_message([&] { render_tracking_svg(SimulationResult{}); }), "steps: none; a figure needs at least step 0");
}

TEST(Figures, RecordsWithoutTargetsOrRobotsGiveEmptyFigures) {
  SimulationResult result = circling(0, 1, 20);  // two robots, no target: the mean was read but never filled
  for (const std::string& svg : {render_snapshots_svg(result), render_tracking_svg(result)}) {
    EXPECT_TRUE(svg.ends_with("</svg>\n"));
    EXPECT_EQ(svg.find("target-line"), std::string::npos);
    EXPECT_EQ(svg.find("mean-line"), std::string::npos);
  }
  for (StepRecord& step : result.steps) step.robots.clear();
  result.scenario.fleet.robots.clear();
  EXPECT_TRUE(render_snapshots_svg(result).ends_with("</svg>\n"));
  EXPECT_TRUE(render_tracking_svg(result).ends_with("</svg>\n"));
}

TEST(Figures, EscapeTheScenarioName) {
  SimulationResult result = circling(2, 1, 10);
  result.scenario.name = "a<b & \"c\">";
  for (const std::string& svg : {render_snapshots_svg(result), render_tracking_svg(result)}) {
    EXPECT_EQ(svg.find("a<b"), std::string::npos);
    EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;&gt; \u2014 greedy, team size 1</text>"), std::string::npos);
  }
}

TEST(Figures, DocumentsAreWellFormedSvg) {
  SimulationResult result = circling(4, 2, 150);
  result.scenario.name = "x < y & 'z'";
  SimulationResult limited = result;  // with sensing regions and their clip paths
  limited.scenario.fleet.sensing = {.max_range = 4.0, .fov = 1.5};
  const std::vector<std::pair<std::string, std::string>> documents = {{"snapshots", render_snapshots_svg(result)},
                                                                      {"tracking", render_tracking_svg(result)},
                                                                      {"limited", render_snapshots_svg(limited)}};
  for (const auto& [name, svg] : documents) {
    EXPECT_TRUE(svg.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\""));
    const SvgAttributes root = svg_tags(svg, "<svg ").at(0);
    EXPECT_EQ(root.at("viewBox"), "0 0 " + root.at("width") + " " + root.at("height"));
    EXPECT_TRUE(svg.ends_with("</svg>\n"));
  }
  EXPECT_EQ(render_snapshots_svg(result), documents[0].second) << "deterministic";
  EXPECT_EQ(render_tracking_svg(result), documents[1].second);
  for (const auto& [name, svg] : documents) {
    const auto path = std::filesystem::temp_directory_path() /
                      ("mrtt-figures-" + std::to_string(::getpid()) + "-" + name + ".svg");
    std::ofstream(path) << svg;
    EXPECT_EQ(std::system((std::string(MRTT_XMLLINT) + " --noout " + path.string()).c_str()), 0) << name;
    std::filesystem::remove(path);
  }
}

TEST(SnapshotsSvg, RadioLinksJoinTheirRobotsAndLostOnesAreDashed) {
  FigureSettings figures;
  SimulationResult result = circling(3, 2, 80);
  figures.snapshot_times = {100.0};
  EXPECT_EQ(count(render_snapshots_svg(result, figures), "radio-link"), 0U) << "centralized: no radio";
  result.scenario.fleet.communication = ScenarioCommunication{};
  result.steps.back().radio = RadioRecord{.links = {{0, 1, false}, {1, 2, true}}};
  const std::string svg = render_snapshots_svg(result, figures);
  const AxisMap x = axis_map(svg, "tick-x", "x"), y = axis_map(svg, "tick-y", "y");
  const std::string panel = panels(svg).at(0);
  const auto links = svg_tags(panel, "<path class=\"radio-link");
  ASSERT_EQ(links.size(), 2U);
  EXPECT_EQ(links[0].count("stroke-dasharray"), 0U);
  EXPECT_EQ(links[1].at("class"), "radio-link dropped");
  EXPECT_EQ(links[1].count("stroke-dasharray"), 1U) << "a lost message shows";
  const std::vector<std::pair<int, int>> ends = {{0, 1}, {1, 2}};
  for (std::size_t l = 0; l < links.size(); ++l) {
    const std::vector<double> v = path_numbers(links[l].at("d"));
    ASSERT_EQ(v.size(), 4U);
    const Pose &a = result.steps.back().robots[static_cast<std::size_t>(ends[l].first)].pose,
               &b = result.steps.back().robots[static_cast<std::size_t>(ends[l].second)].pose;
    EXPECT_NEAR(x.value(v[0]), a.x, 0.01);
    EXPECT_NEAR(y.value(v[1]), a.y, 0.01);
    EXPECT_NEAR(x.value(v[2]), b.x, 0.01);
    EXPECT_NEAR(y.value(v[3]), b.y, 0.01);
  }
  EXPECT_NE(svg.find(">link that lost a message</text>"), std::string::npos) << "legend entry";
}

TEST(TrackingSvg, TheDecentralizedLoopAddsABeliefSpreadPanel) {
  SimulationResult result = circling(3, 2, 80);
  result.scenario.fleet.communication = ScenarioCommunication{};
  for (StepRecord& step : result.steps) step.targets[1].spread = 0.01 * step.step;
  const std::string svg = render_tracking_svg(result);
  const std::vector<std::string> shown = panels(svg);
  ASSERT_EQ(shown.size(), 3U);
  std::vector<std::string> labels;
  for (const auto& [attributes, text] : svg_texts(svg, "y-label")) labels.push_back(text);
  EXPECT_EQ(labels, (std::vector<std::string>{"tr(P) (m\u00B2)", "error (m)", "belief spread (m)"}));
  const auto lines = svg_tags(shown[2], "<polyline ");
  ASSERT_EQ(lines.size(), 4U) << "each target and the worst";
  const AxisMap time = axis_map(svg, "tick-x", "x");
  const auto worst = polyline_points(lines[3].at("points"));
  ASSERT_EQ(worst.size(), result.steps.size());
  // The worst target's line rises with target 1's spread: its last point is the highest.
  EXPECT_LT(worst.back().second, worst.front().second);
  EXPECT_NEAR(time.value(worst.back().first), result.steps.back().time, 0.01);
  ASSERT_EQ(svg_texts(svg, "x-label").size(), 1U) << "the time axis under the last panel only";
}

// --- tracking from detections ------------------------------------------------------------------

/// Where an SVG circle's centre (`cx`, `cy`) is in the world.
Eigen::Vector2d circle_centre(const SvgAttributes& circle, const AxisMap& x, const AxisMap& y) {
  return {x.value(std::stod(circle.at("cx"))), y.value(std::stod(circle.at("cy")))};
}

/// Each detection where its robot's pose and its value put it (range and bearing a point, a
/// bearing a ray out to the range, a range an arc of that radius across the field of view), in
/// its target's colour or, clutter, grey; each live track in its style with its id when confirmed,
/// the false one ringed, the deleted one not drawn; a false track's team line ends at it.
TEST(SnapshotsSvg, DetectionsAndTracksAreDrawnWhereTheyAreInTheirStyle) {
  SimulationResult result = circling(3, 1, 20);
  test::add_detection_records(result, 6.0);
  FigureSettings figures;
  figures.snapshot_times = {100.0};
  const std::string svg = render_snapshots_svg(result, figures);
  const AxisMap x = axis_map(svg, "tick-x", "x"), y = axis_map(svg, "tick-y", "y");
  const double pixel = 1.0 / x.scale;  // metres
  const std::string panel = panels(svg).at(0);
  const StepRecord& now = result.steps.back();
  const auto at = [&](const Pose& pose, double bearing, double range) {
    return Eigen::Vector2d(pose.x + range * std::cos(pose.theta + bearing), pose.y + range * std::sin(pose.theta + bearing));
  };

  const auto dots = svg_tags(panel, "<circle class=\"detection\"");
  ASSERT_EQ(dots.size(), 1U) << "the one range-and-bearing detection of a target";
  const Detection& z0 = now.detection->reported[0].value;
  EXPECT_LE((circle_centre(dots[0], x, y) - at(now.robots[0].pose, z0(1), z0(0))).norm(), pixel);
  EXPECT_LE((circle_centre(dots[0], x, y) - now.targets[0].truth).norm(), pixel) << "no noise: on the target";
  EXPECT_EQ(dots[0].at("fill"), svg_tags(panel, "<circle class=\"target\"").at(0).at("fill")) << "its target's colour";
  const auto clutter = svg_tags(panel, "<path class=\"clutter\"");
  ASSERT_EQ(clutter.size(), 1U);
  const std::vector<double> plus = path_numbers(clutter[0].at("d"));  // M x-3 y h6 m-3 -3 v6
  const Eigen::Vector2d clutter_at(x.value(plus[0] + 3.0), y.value(plus[1]));
  EXPECT_LE((clutter_at - at(now.robots[0].pose, 0.4, 1.5)).norm(), pixel);
  EXPECT_EQ(clutter[0].at("stroke"), "#8c8c8c");

  const auto lines = svg_tags(panel, "<polyline class=\"detection\"");
  ASSERT_EQ(lines.size(), 2U) << "the bearing's ray and the range's arc";
  const auto world = [&](const std::pair<double, double>& p) { return Eigen::Vector2d(x.value(p.first), y.value(p.second)); };
  const auto ray = polyline_points(lines[0].at("points"));
  ASSERT_EQ(ray.size(), 2U);
  const Pose& bearing_robot = now.robots[1].pose;
  EXPECT_LE((world(ray[0]) - Eigen::Vector2d(bearing_robot.x, bearing_robot.y)).norm(), pixel);
  EXPECT_LE((world(ray[1]) - at(bearing_robot, now.detection->reported[2].value(0), 6.0)).norm(), pixel) << "out to the range";
  const auto arc = polyline_points(lines[1].at("points"));
  const Pose& range_robot = now.robots[2].pose;
  const double radius = now.detection->reported[3].value(0);
  ASSERT_GE(arc.size(), 73U) << "a full circle (no field of view) in pieces of at most 5 degrees";
  for (const auto& p : arc) EXPECT_NEAR((world(p) - Eigen::Vector2d(range_robot.x, range_robot.y)).norm(), radius, pixel);

  const auto tentative = svg_tags(panel, "<g class=\"track tentative\"");
  const auto confirmed = svg_tags(panel, "<g class=\"track confirmed\"");
  const auto false_tracks = svg_tags(panel, "<g class=\"track false\"");
  EXPECT_EQ(tentative.size() + confirmed.size() + false_tracks.size(), 3U) << "the deleted track is not drawn";
  EXPECT_EQ(false_tracks.size(), 1U);
  EXPECT_EQ(confirmed.size(), 1U);
  const auto ellipses = svg_tags(panel, "<ellipse class=\"ellipse\"");
  ASSERT_EQ(ellipses.size(), 3U) << "one per live track, none for the targets' own (they are the tracks)";
  EXPECT_EQ(ellipses[0].at("stroke-dasharray"), "3 2") << "tentative first, dashed";
  EXPECT_EQ(ellipses[1].count("stroke-dasharray") + ellipses[2].count("stroke-dasharray"), 0U) << "confirmed solid";
  EXPECT_LE((circle_centre(ellipses[0], x, y) - now.detection->tracks[2].track.estimate.mean).norm(), pixel);
  std::vector<std::string> ids;
  for (const auto& [attributes, text] : svg_texts(panel, "track-id")) ids.push_back(text);
  EXPECT_EQ(ids, (std::vector<std::string>{"0", "3"})) << "the confirmed tracks' ids, not the tentative one's";
  const auto rings = svg_tags(panel, "<circle class=\"false-ring\"");
  ASSERT_EQ(rings.size(), 1U);
  EXPECT_LE((circle_centre(rings[0], x, y) - now.detection->tracks[1].track.estimate.mean).norm(), pixel) << "track 3";
  EXPECT_EQ(svg_texts(panel, "track-id")[1].first.at("fill"), "#d62728") << "a false track's id is red";

  const auto team_lines = svg_tags(panel, "<path class=\"team-line\"");
  ASSERT_EQ(team_lines.size(), 2U) << "robots 0 and 1, planned for tracks 0 and 3";
  const std::vector<double> to_false = path_numbers(team_lines[1].at("d"));
  EXPECT_LE((Eigen::Vector2d(x.value(to_false[2]), y.value(to_false[3])) - now.detection->tracks[1].track.estimate.mean).norm(),
            pixel);
  for (const std::string label : {"confirmed track, its id, 95 % ellipse", "tentative track",
                                  "false track (confirmed, no target near)", "detection of a target",
                                  "clutter (false detection)", "bearing: ray, range: arc", "team member to its track"})
    EXPECT_NE(svg.find(">" + label + "</text>"), std::string::npos) << label;
  EXPECT_EQ(svg.find(">estimate, 95 % ellipse</text>"), std::string::npos) << "the tracks are the estimates";

  const std::string labelled = render_snapshots_svg(circling(3, 1, 20), figures);
  for (const std::string mark : {"class=\"detection\"", "class=\"clutter\"", "class=\"track ", "track-id", "false-ring"})
    EXPECT_EQ(count(labelled, mark), 0U) << "labelled measurements draw no " << mark;
}

/// Tracking from detections adds a panel of GOSPA² and its three parts, each line through every
/// step's recorded value.
TEST(TrackingSvg, TrackingFromDetectionsAddsAGospaPanel) {
  SimulationResult result = circling(3, 1, 40);
  EXPECT_EQ(panels(render_tracking_svg(result)).size(), 2U) << "labelled measurements: no GOSPA";
  test::add_detection_records(result);
  const std::string svg = render_tracking_svg(result);
  const std::vector<std::string> shown = panels(svg);
  ASSERT_EQ(shown.size(), 3U);
  std::vector<std::string> labels;
  for (const auto& [attributes, text] : svg_texts(svg, "y-label")) labels.push_back(text);
  EXPECT_EQ(labels.back(), "GOSPA\u00B2 (m\u00B2)");
  const AxisMap t = axis_map(shown[2], "tick-x", "x"), v = axis_map(shown[2], "tick-y", "y");
  const auto lines = svg_tags(shown[2], "<polyline ");
  ASSERT_EQ(lines.size(), 4U) << "the total and its three parts";
  for (std::size_t s = 0; s < lines.size(); ++s) {
    const auto drawn = polyline_points(lines[s].at("points"));
    ASSERT_EQ(drawn.size(), result.steps.size());
    for (std::size_t k = 0; k < result.steps.size(); ++k) {
      const DetectionRecord& d = *result.steps[k].detection;
      const double expected = std::array{d.gospa * d.gospa, d.gospa_localisation, d.gospa_missed, d.gospa_false}[s];
      EXPECT_NEAR(t.value(drawn[k].first), result.steps[k].time, 0.02 / t.scale);
      EXPECT_NEAR(v.value(drawn[k].second), expected, 0.02 / -v.scale) << "line " << s << ", step " << k;
    }
  }
  EXPECT_EQ(lines[0].at("class"), "gospa-line");
  for (const std::string key : {"total d\u00B2", "localisation", "missed targets", "false tracks"})
    EXPECT_NE(shown[2].find(">" + key + "</text>"), std::string::npos) << key;
}

/// A detection or track a figure cannot draw is refused naming it.
TEST(Figures, BadDetectionRecordsAreRefusedNamingThem) {
  using test::refusal_message;
  SimulationResult result = circling(3, 1, 10);
  test::add_detection_records(result);
  result.steps[4].detection->reported[1].robot = 99;
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result); }),
            "steps[4].detection.reported[1].robot: 99 is not a robot of the step");
  result = circling(3, 1, 10);
  test::add_detection_records(result);
  result.steps[2].detection->reported[2].value = Detection(Eigen::Vector2d(1.0, 0.5));
  EXPECT_EQ(refusal_message([&] { render_tracking_svg(result); }),
            "steps[2].detection.reported[2].value: 2 values for a bearing sensor");
  result.steps[2].detection->reported[2].value = Detection(Eigen::Matrix<double, 1, 1>(std::nan("")));
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result); }), "steps[2].detection.reported[2].value: not finite");
  result = circling(3, 1, 10);
  test::add_detection_records(result);
  result.steps[6].detection->tracks[1].track.estimate.mean.x() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result); }), "steps[6].detection.tracks[1].estimate.mean: not finite");
  result.steps[6].detection->tracks[1].track.estimate.mean.x() = 0.0;
  result.steps[6].detection->tracks[1].target = 3;
  EXPECT_EQ(refusal_message([&] { render_snapshots_svg(result); }), "steps[6].detection.tracks[1].target: 3 is not a target of the step");
}

}  // namespace
}  // namespace mrtt
