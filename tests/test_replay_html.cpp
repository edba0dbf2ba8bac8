#include "mrtt/report/replay_html.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <regex>
#include <string>

#include "mrtt/estimation/confidence_ellipse.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

using nlohmann::json;

/// A run without the simulator: targets on concentric circles about the world centre, teams of
/// two robots trailing their target, estimates converging and covariances shrinking over time,
/// the last robot failing halfway (its team's target is uncovered from then on).
SimulationResult synthetic_result(int robots = 6, int targets = 3, int steps = 40) {
  SimulationResult result;
  Scenario& scenario = result.scenario;
  scenario.name = "synthetic circles";
  scenario.dt = 0.5;
  scenario.steps = steps;
  scenario.tracker.team_size = 2;
  scenario.tracker.algorithm = Algorithm::greedy;
  scenario.fleet.robots.resize(static_cast<std::size_t>(robots));
  scenario.world.targets.resize(static_cast<std::size_t>(targets));
  const int failing = robots - 1, fail_step = std::max(1, steps / 2);
  for (int k = 0; k <= steps; ++k) {
    StepRecord record;
    record.step = k;
    record.time = k * scenario.dt;
    record.planned_value = k == 0 ? 0.0 : 3.0 * std::exp(-0.05 * k);
    record.planning_seconds = 1e-3;
    for (int j = 0; j < targets; ++j) {
      const double angle = 0.08 * k + 2.0 * std::numbers::pi * j / targets, radius = 3.0 + 2.0 * j;
      TargetRecord target;
      target.truth = Eigen::Vector2d(10.0 + radius * std::cos(angle), 10.0 + radius * std::sin(angle));
      const double shrink = std::exp(-0.08 * k);
      target.estimate.mean = target.truth + shrink * Eigen::Vector2d(1.2, -0.8);
      const double a = 2.0 * shrink + 0.01, b = 0.7 * shrink + 0.005, c = std::cos(angle), s = std::sin(angle);
      Eigen::Matrix2d rotation;
      rotation << c, -s, s, c;
      target.estimate.covariance = rotation * Eigen::Vector2d(a, b).asDiagonal() * rotation.transpose();
      record.targets.push_back(target);
    }
    for (int i = 0; i < robots; ++i) {
      RobotRecord robot;
      const int j = (i / 2) % targets;
      const Eigen::Vector2d& truth = record.targets[static_cast<std::size_t>(j)].truth;
      const double side = i % 2 == 0 ? 1.5 : -1.5;
      robot.pose = {truth.x() + side, truth.y() - 1.0, 0.08 * k + i};
      if (i == failing && k >= fail_step) {
        robot.status = RobotStatus::failed;
        if (k > fail_step) robot.pose = result.steps.back().robots[static_cast<std::size_t>(i)].pose;  // stopped
      } else if (k > 0 && i / 2 < targets) {
        robot.status = RobotStatus::assigned;
        robot.target = j;
        robot.action = 4;
        record.targets[static_cast<std::size_t>(j)].robots.push_back(i);
      }
      record.robots.push_back(robot);
    }
    result.steps.push_back(record);
  }
  return result;
}

/// The JSON literal of the page's data script, parsed.
json page_data(const std::string& page) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t begin = page.find(open);
  if (begin == std::string::npos) throw std::runtime_error("no data script");
  const std::size_t end = page.find("</script>", begin);
  return json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

using test::count;

TEST(ReplayHtml, DataHasOneFramePerStepWithEveryRobotAndTarget) {
  const SimulationResult result = synthetic_result();
  const json data = page_data(render_replay_html(result, {.trail_seconds = 5.0}));
  EXPECT_EQ(data["name"], "synthetic circles");
  EXPECT_EQ(data["algorithm"], "greedy");
  EXPECT_EQ(data["team_size"], 2);
  EXPECT_DOUBLE_EQ(data["dt"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(data["trail_seconds"].get<double>(), 5.0);
  EXPECT_EQ(data["ellipse_chi_square"].get<double>(), chi_square_95_2dof);  // the page draws what the figures do
  EXPECT_EQ(data["statuses"], json::parse(R"(["assigned", "idle", "failed"])"));
  ASSERT_EQ(data["steps"].size(), result.steps.size());
  ASSERT_EQ(data["trace"].size(), result.steps.size());
  ASSERT_EQ(data["error"].size(), result.steps.size());
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const StepRecord& step = result.steps[k];
    const json& frame = data["steps"][k];
    EXPECT_EQ(frame["step"], step.step);
    EXPECT_NEAR(frame["t"].get<double>(), step.time, 1e-9);
    ASSERT_EQ(frame["robots"].size(), step.robots.size());
    ASSERT_EQ(frame["targets"].size(), step.targets.size());
    for (std::size_t i = 0; i < step.robots.size(); ++i) {
      const json& r = frame["robots"][i];
      const RobotRecord& robot = step.robots[i];
      EXPECT_NEAR(r[0].get<double>(), robot.pose.x, 5e-4);
      EXPECT_NEAR(r[1].get<double>(), robot.pose.y, 5e-4);
      EXPECT_NEAR(r[2].get<double>(), robot.pose.theta, 5e-4);
      EXPECT_EQ(r[3], robot.status == RobotStatus::assigned ? 0 : robot.status == RobotStatus::idle ? 1 : 2);
      EXPECT_EQ(r[4], robot.target);
    }
    double trace = 0.0, error = 0.0;
    for (std::size_t j = 0; j < step.targets.size(); ++j) {
      const json& g = frame["targets"][j];
      const TargetRecord& target = step.targets[j];
      EXPECT_NEAR(g[0].get<double>(), target.truth.x(), 5e-4);
      EXPECT_NEAR(g[1].get<double>(), target.truth.y(), 5e-4);
      EXPECT_NEAR(g[2].get<double>(), target.estimate.mean.x(), 5e-4);
      EXPECT_NEAR(g[3].get<double>(), target.estimate.mean.y(), 5e-4);
      const Eigen::Matrix2d& p = target.estimate.covariance;
      EXPECT_NEAR(g[4].get<double>(), p(0, 0), 1e-3 * std::abs(p(0, 0)));  // four significant digits
      EXPECT_NEAR(g[5].get<double>(), p(0, 1), 1e-3 * std::abs(p(0, 1)) + 1e-300);
      EXPECT_NEAR(g[6].get<double>(), p(1, 1), 1e-3 * std::abs(p(1, 1)));
      trace += p.trace();
      error += (target.estimate.mean - target.truth).norm();
    }
    trace /= static_cast<double>(step.targets.size());
    error /= static_cast<double>(step.targets.size());
    EXPECT_NEAR(data["trace"][k].get<double>(), trace, 1e-3 * trace);
    EXPECT_NEAR(data["error"][k].get<double>(), error, 1e-3 * error);
  }
  // The failure shows up as status 2 with no target.
  EXPECT_EQ(data["steps"].back()["robots"].back()[3], 2);
  EXPECT_EQ(data["steps"].back()["robots"].back()[4], -1);
}

/// synthetic_result() with a 4 m range for every robot, robot 0 a 1.2 rad field of view and
/// robot 1 a 1.5 rad one with an explicitly unlimited range.
SimulationResult limited_result() {
  SimulationResult result = synthetic_result();
  result.scenario.fleet.sensing.max_range = 4.0;
  result.scenario.fleet.robots[0].fov = 1.2;
  result.scenario.fleet.robots[1].fov = 1.5;
  result.scenario.fleet.robots[1].max_range = std::numeric_limits<double>::infinity();
  return result;
}

TEST(ReplayHtml, SensingRegionsOnlyWhereLimitsExist) {
  const std::string unlimited = render_replay_html(synthetic_result()), limited = render_replay_html(limited_result());
  EXPECT_FALSE(page_data(unlimited).contains("sensing"));
  EXPECT_EQ(count(unlimited, "drawRegions"), 0U) << "the layer is not in the page";
  const json sensing = page_data(limited).at("sensing");
  ASSERT_EQ(sensing.size(), 6U);
  EXPECT_EQ(sensing[0], json::parse("[4.0, 1.2]"));
  EXPECT_TRUE(sensing[1][0].is_null()) << "unlimited range";
  EXPECT_EQ(sensing[1][1], 1.5);
  EXPECT_EQ(sensing[2], json::array({4.0, 2 * std::numbers::pi}));
  EXPECT_EQ(count(limited, "drawRegions(ctx, s);"), 1U) << "drawn once per frame";
  EXPECT_EQ(count(limited, "'sensing region'"), 1U) << "legend entry";
  for (const std::string& page : {unlimited, limited}) EXPECT_EQ(count(page, "{{"), 0U) << "every hole filled";
}

TEST(ReplayHtml, IsSelfContained) {
  const std::string page = render_replay_html(synthetic_result());
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0U);
  for (const char* external : {"http://", "https://", "src=", "<link", "@import", "url(", "//cdn"})
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  EXPECT_NE(page.find("<canvas id=\"world\""), std::string::npos);
  EXPECT_NE(page.find("id=\"play\""), std::string::npos);
  EXPECT_NE(page.find("id=\"slider\""), std::string::npos);
  EXPECT_NE(page.find("id=\"speed\""), std::string::npos);
  EXPECT_NE(page.find("#selfcheck"), std::string::npos);
}

TEST(ReplayHtml, TitleNamesScenarioAlgorithmAndTeamSize) {
  SimulationResult result = synthetic_result();
  result.scenario.name = "paper-limited";
  result.scenario.tracker.algorithm = Algorithm::optimal;
  const std::string page = render_replay_html(result);
  const std::size_t begin = page.find("<title>"), end = page.find("</title>");
  ASSERT_NE(begin, std::string::npos);
  const std::string title = page.substr(begin, end - begin);
  EXPECT_NE(title.find("paper-limited"), std::string::npos) << title;
  EXPECT_NE(title.find("optimal"), std::string::npos) << title;
  EXPECT_NE(title.find("team size 2"), std::string::npos) << title;
  EXPECT_NE(page.find("<h1>paper-limited"), std::string::npos);
}

TEST(ReplayHtml, NameCannotCloseTheScriptOrInjectMarkup) {
  SimulationResult result = synthetic_result(2, 1, 3);
  result.scenario.name = "a</script><script>alert(1)</script><!-- & \"b\"";
  const std::string page = render_replay_html(result);
  const std::size_t scripts = count(render_replay_html(synthetic_result(2, 1, 3)), "</script");
  EXPECT_EQ(count(page, "</script"), scripts);
  EXPECT_EQ(count(page, "<script"), scripts);
  EXPECT_EQ(page.find("<!--"), std::string::npos);
  EXPECT_NE(page.find("a&lt;/script&gt;&lt;script&gt;"), std::string::npos);  // title and heading
  EXPECT_EQ(page_data(page)["name"], result.scenario.name);                 // \u003c reads back as '<'
}

TEST(ReplayHtml, PlaceholdersInTheNameStayLiteral) {
  // The page is a template with {{key}} holes: a value that looks like one is not filled in again.
  SimulationResult result = synthetic_result(2, 1, 3);
  result.scenario.name = "{{script}} {{data}}";
  const std::string page = render_replay_html(result);
  EXPECT_NE(page.find("<h1>{{script}} {{data}} <span class=\"meta\">"), std::string::npos);
  EXPECT_EQ(count(page, "'use strict'"), 1U);
  EXPECT_EQ(page_data(page)["name"], result.scenario.name);
}

TEST(ReplayHtml, NumbersAreCompactAndLocaleFree) {
  SimulationResult result = synthetic_result(2, 1, 1);
  result.steps[1].robots[0].pose.x = 10.0 / 3.0;
  result.steps[1].targets[0].estimate.covariance << 2.0 / 3.0, 0.0, 0.0, 1e-5 / 3.0;
  const std::string page = render_replay_html(result);
  EXPECT_NE(page.find("[3.333,"), std::string::npos);
  EXPECT_EQ(page.find("3.3333"), std::string::npos);
  EXPECT_NE(page.find("0.6667"), std::string::npos);
  EXPECT_NE(page.find("3.333e-06"), std::string::npos);

  // 200 steps of 50 robots and 25 targets stay well under a megabyte.
  const std::string big = render_replay_html(synthetic_result(50, 25, 200));
  EXPECT_LT(big.size(), 1'000'000U);
  EXPECT_EQ(page_data(big)["steps"].size(), 201U);
}

TEST(ReplayHtml, DegenerateRunsStillRender) {
  EXPECT_EQ(page_data(render_replay_html(SimulationResult{}))["steps"].size(), 0U);

  SimulationResult result = synthetic_result(2, 1, 2);
  result.steps[1].targets[0].estimate.mean.x() = std::numeric_limits<double>::quiet_NaN();
  result.steps[2].targets.clear();
  result.scenario.name = "bad \xC3\x28 utf-8";
  const json data = page_data(render_replay_html(result));
  EXPECT_TRUE(data["steps"][1]["targets"][0][2].is_null());  // drawn as missing, not as garbage
  EXPECT_TRUE(data["trace"][2].is_null());                   // a gap in the chart
}

#ifdef MRTT_CHROMIUM

/// Loads `page` in headless Chromium with #selfcheck and returns the body's data-selfcheck, the
/// step shown, and what the layer of detections and tracks drew there ("ok at step 7 detections
/// 4 tracks 3").
/// `--virtual-time-budget` lets the page's timers run (fast-forwarded) before the DOM is dumped.
std::string self_check(const std::string& page, const std::string& label) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (std::string("mrtt-replay-") + label + "-" + std::to_string(std::random_device{}()));
  std::filesystem::create_directories(dir / "profile");
  const std::filesystem::path html = dir / "replay.html", dom = dir / "dom.html", log = dir / "chromium.log";
  std::ofstream(html) << page;
  const std::string command = std::string("timeout 120 '" MRTT_CHROMIUM "' --headless --no-sandbox --disable-gpu "
                                          "--user-data-dir='") + (dir / "profile").string() +
                              "' --virtual-time-budget=5000 --dump-dom 'file://" + html.string() + "#selfcheck' > '" +
                              dom.string() + "' 2> '" + log.string() + "'";
  const int status = std::system(command.c_str());
  const std::string dumped = test::slurp(dom);
  std::smatch match;
  std::string marker = std::regex_search(dumped, match, std::regex("data-selfcheck=\"([^\"]*)\""))
                           ? match[1].str()
                           : "no marker (exit status " + std::to_string(status) + "): " + test::slurp(log);
  if (std::regex_search(dumped, match, std::regex("data-step=\"([0-9]+)\""))) marker += " at step " + match[1].str();
  // The layer of detections and tracks reports what the frame shown drew.
  for (const char* layer : {"detections", "tracks"})
    if (std::regex_search(dumped, match, std::regex(std::string("data-") + layer + "=\"([0-9]+)\"")))
      marker += std::string(" ") + layer + " " + match[1].str();
  std::filesystem::remove_all(dir);
  return marker;
}

TEST(ReplayHtmlBrowser, SelfCheckPassesInHeadlessChromium) {
  SimulationResult result = synthetic_result();
  result.scenario.name = "quotes ' \" and </script> in the name";
  const std::string marker = self_check(render_replay_html(result), "run");
  EXPECT_EQ(marker.rfind("ok at step ", 0), 0U) << marker;
  EXPECT_NE(marker, "ok at step 0");
}

TEST(ReplayHtmlBrowser, SelfCheckPassesWithSensingRegions) {
  const std::string marker = self_check(render_replay_html(limited_result()), "regions");
  EXPECT_EQ(marker.rfind("ok at step ", 0), 0U) << marker;
  EXPECT_NE(marker, "ok at step 0");
}

/// The frame the self-check stops at drew every detection and live track of that step's record.
TEST(ReplayHtmlBrowser, SelfCheckCountsTheDetectionsAndTracksDrawn) {
  SimulationResult result = synthetic_result();
  test::add_detection_records(result);
  for (StepRecord& step : result.steps)  // a count of its own at every step
    for (int n = 0; n < step.step % 4; ++n) step.detection->reported.push_back({0, Detection(Eigen::Vector2d(1.0, 0.1 * n)), -1});
  const std::string marker = self_check(render_replay_html(result), "tracks");
  std::smatch match;
  ASSERT_TRUE(std::regex_match(marker, match, std::regex("ok at step ([0-9]+) detections ([0-9]+) tracks ([0-9]+)"))) << marker;
  const StepRecord& shown = result.steps.at(std::stoul(match[1].str()));
  EXPECT_NE(shown.step, 0) << "the step advanced";
  EXPECT_EQ(std::stoul(match[2].str()), shown.detection->reported.size()) << marker;
  EXPECT_EQ(std::stoul(match[3].str()), 3U) << "the live tracks, not the deleted one: " << marker;
}

TEST(ReplayHtmlBrowser, EmptyRunDrawsAxes) {
  const std::string marker = self_check(render_replay_html(SimulationResult{}), "empty");
  EXPECT_EQ(marker, "ok at step 0") << marker;
}

TEST(ReplayHtmlBrowser, ScriptErrorsReachTheMarker) {
  // Steps that are not an array break the page's script: the marker must say so.
  std::string page = render_replay_html(synthetic_result(2, 1, 2));
  const std::size_t at = page.find("\"steps\":[");
  ASSERT_NE(at, std::string::npos);
  page.replace(at, 9, "\"steps\":7,\"x\":[");
  const std::string marker = self_check(page, "broken");
  EXPECT_EQ(marker.rfind("error: ", 0), 0U) << marker;
}

#endif  // MRTT_CHROMIUM

/// Tracking from detections: each step's detections as [target, points...] (a point, a ray's two,
/// an arc's), its live tracks, each robot's track, and no estimate on a target (the tracks are the
/// estimates); the layer and its legend and self-check in the page. Labelled measurements: none.
TEST(ReplayHtml, DetectionsAndTracksOnlyWhenTracked) {
  SimulationResult result = synthetic_result();
  const std::string labelled = render_replay_html(result);
  EXPECT_EQ(count(labelled, "drawDetections"), 0U) << "the layer is not in the page";
  EXPECT_FALSE(page_data(labelled).at("steps")[3].contains("detections"));
  EXPECT_EQ(page_data(labelled).at("steps")[3].at("robots")[0].size(), 5U);
  test::add_detection_records(result);
  const std::string page = render_replay_html(result);
  const json data = page_data(page);
  const json& step = data.at("steps")[3];
  const StepRecord& record = result.steps[3];
  ASSERT_EQ(step.at("detections").size(), record.detection->reported.size());
  EXPECT_EQ(step.at("detections")[0].size(), 3U) << "range and bearing: a point";
  EXPECT_EQ(step.at("detections")[1][0], -1) << "clutter";
  EXPECT_EQ(step.at("detections")[2].size(), 5U) << "bearing: a ray";
  EXPECT_EQ(step.at("detections")[2][0], 1) << "target 1's";
  EXPECT_EQ(step.at("detections")[3].size() % 2, 1U) << "range: an arc";
  EXPECT_NEAR(step.at("detections")[0][1].get<double>(), record.targets[0].truth.x(), 1e-3) << "no noise: on target 0";
  EXPECT_NEAR(step.at("detections")[0][2].get<double>(), record.targets[0].truth.y(), 1e-3);
  ASSERT_EQ(step.at("tracks").size(), 3U) << "the deleted track is not drawn";
  EXPECT_EQ(step.at("tracks")[0][0], 0);
  EXPECT_EQ(step.at("tracks")[0][2], 0) << "paired with target 0";
  EXPECT_EQ(step.at("tracks")[1][0], 3);
  EXPECT_EQ(step.at("tracks")[1][1], 1) << "confirmed";
  EXPECT_EQ(step.at("tracks")[1][2], -1) << "no target: false";
  EXPECT_EQ(step.at("tracks")[2][1], 0) << "tentative";
  EXPECT_NEAR(step.at("tracks")[0][3].get<double>(), record.targets[0].estimate.mean.x(), 1e-3);
  EXPECT_EQ(step.at("robots")[1][5], 3) << "robot 1's team was planned for track 3";
  EXPECT_TRUE(step.at("targets")[0][2].is_null()) << "the estimates are the tracks";
  EXPECT_FALSE(step.at("targets")[0][0].is_null()) << "the truth stays";
  EXPECT_EQ(count(page, "drawDetections(ctx, s);"), 1U) << "drawn once per frame";
  EXPECT_EQ(count(page, "trackLegend(ctx, entry);"), 1U) << "legend entries";
  EXPECT_EQ(count(page, "checkTrackLayers(problems);"), 1U) << "in the self-check";
  EXPECT_EQ(count(page, "{{"), 0U) << "every hole filled";
}

/// A detection the page cannot draw is refused naming it, as the SVG figures refuse it.
TEST(ReplayHtml, BadDetectionRecordsAreRefusedNamingThem) {
  SimulationResult result = synthetic_result();
  test::add_detection_records(result);
  result.steps[5].detection->reported[0].robot = -2;
  EXPECT_EQ(test::refusal_message([&] { render_replay_html(result); }),
            "steps[5].detection.reported[0].robot: -2 is not a robot of the step");
}

TEST(ReplayHtml, RadioLinksOnlyInDecentralizedRuns) {
  SimulationResult result = synthetic_result();
  const std::string centralized = render_replay_html(result);
  EXPECT_EQ(count(centralized, "drawLinks"), 0U) << "the layer is not in the page";
  result.scenario.fleet.communication = ScenarioCommunication{};
  result.steps[1].radio = RadioRecord{.links = {{0, 1, false}, {2, 4, true}}};
  const std::string page = render_replay_html(result);
  const json data = page_data(page);
  EXPECT_FALSE(data.at("steps")[0].contains("links")) << "a step without a radio record";
  EXPECT_EQ(data.at("steps")[1].at("links"), json::parse("[[0, 1, 0], [2, 4, 1]]"));
  EXPECT_EQ(count(page, "drawLinks(ctx, s);"), 1U) << "drawn once per frame";
  EXPECT_EQ(count(page, "'link that lost a message'"), 1U) << "legend entry";
  EXPECT_EQ(count(page, "{{"), 0U) << "every hole filled";
}

}  // namespace
}  // namespace mrtt
