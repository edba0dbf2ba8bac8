// scans.jsonl and the tracker settings file: round trips, and every bad input named by line and field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/format/scan_json.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// The InvalidInput that parsing `text` as scans.jsonl, or as a tracker file, throws ("accepted"
/// when it does not).
std::string scans_error(const std::string& text) {
  return test::refusal_message([&] { parse_scans_jsonl(text, "s.jsonl"); });
}

std::string tracker_error(const std::string& text) {
  return test::refusal_message([&] { parse_tracker_json(text, "t.json"); });
}

const std::string good = R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range_bearing"}, "detections": [[3, 0.5]]})";

TEST(ScanJson, RoundTripsRecordedScansBitForBit) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<ScanStep> steps = test::random_recorded_scans(rng, 6, 4, 5, test::uniform(rng, 0.1, 1.0));
    const std::vector<ScanStep> read = parse_scans_jsonl(scans_to_jsonl(steps), "s.jsonl");
    ASSERT_EQ(read.size(), steps.size());
    for (std::size_t k = 0; k < steps.size(); ++k) {
      EXPECT_EQ(read[k].stamp, steps[k].stamp);
      ASSERT_EQ(read[k].scans.size(), steps[k].scans.size());
      for (std::size_t i = 0; i < steps[k].scans.size(); ++i) {
        const Scan &a = steps[k].scans[i], &b = read[k].scans[i];
        EXPECT_EQ(a.robot, b.robot);
        EXPECT_EQ(a.sensor, b.sensor);
        EXPECT_EQ(a.pose.x, b.pose.x);
        EXPECT_EQ(a.pose.y, b.pose.y);
        EXPECT_EQ(a.pose.theta, b.pose.theta);
        EXPECT_EQ(a.region.max_range, b.region.max_range);  // inf written as null
        EXPECT_EQ(a.region.fov, b.region.fov);
        ASSERT_EQ(a.detections.size(), b.detections.size());
        for (std::size_t d = 0; d < a.detections.size(); ++d) EXPECT_EQ(a.detections[d], b.detections[d]);
      }
    }
  }
}

TEST(ScanJson, LinesOfOneStampAreOneStepAndBlankLinesAreSkipped) {
  const std::string line0 = R"({"stamp": 0, "robot": 0, "pose": [0, 0, 0], "sensor": {"kind": "bearing"}, "detections": [[0.1]]})";
  const std::string line1 = R"({"stamp": 0, "robot": 1, "pose": [5, 0, 3], "sensor": {"kind": "range", "max_range": null, "fov": 1}, "detections": []})";
  const std::string line2 = R"({"stamp": 0.5, "robot": 0, "pose": [0, 0, 0], "sensor": {"kind": "bearing", "max_range": 9}, "detections": [[0.2], [0.3]]})";
  const std::vector<ScanStep> steps = parse_scans_jsonl(line0 + "\n" + line1 + "\n\n  \r\n" + line2, "s.jsonl");
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].stamp, 0.0);
  ASSERT_EQ(steps[0].scans.size(), 2u);
  EXPECT_EQ(steps[0].scans[1].robot, 1);
  EXPECT_EQ(steps[0].scans[1].sensor, SensorKind::range);
  EXPECT_TRUE(std::isinf(steps[0].scans[1].region.max_range));
  EXPECT_EQ(steps[0].scans[1].region.fov, 1.0);
  EXPECT_EQ(steps[0].scans[0].region.fov, 2 * std::numbers::pi);  // the defaults: unlimited
  EXPECT_EQ(steps[1].stamp, 0.5);
  EXPECT_EQ(steps[1].scans[0].region.max_range, 9.0);
  ASSERT_EQ(steps[1].scans[0].detections.size(), 2u);
  EXPECT_EQ(steps[1].scans[0].detections[1][0], 0.3);
  // A blank line still counts: the next error names the file's own line.
  EXPECT_EQ(scans_error(line0 + "\n\n{}"), "s.jsonl:3: missing required key \"stamp\"");
}

TEST(ScanJson, EveryBadLineIsNamedByFileLineAndField) {
  const struct {
    std::string line, error;
  } cases[] = {
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "bearing"}, "detections": [[3, 0.5]]})",
       "s.jsonl:2: detections[0]: a bearing sensor measures 1 values, got 2"},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range_bearing"}, "detections": [[3]]})",
       "s.jsonl:2: detections[0]: a range_bearing sensor measures 2 values, got 1"},
      {R"({"stamp": 0.5, "pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": []})",
       "s.jsonl:2: stamp: before the previous line's 1, got 0.5"},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": [], "colour": 1})",
       "s.jsonl:2: colour: unknown key"},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range", "range": 3}, "detections": []})",
       "s.jsonl:2: sensor.range: unknown key"},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "sonar"}, "detections": []})",
       "s.jsonl:2: sensor.kind: unknown sensor \"sonar\" (expected range, bearing or range_bearing)"},
      {R"({"stamp": 1, "pose": [0, 0], "sensor": {"kind": "range"}, "detections": []})",
       "s.jsonl:2: pose: expected an array of 3 elements, got 2"},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range"}})", "s.jsonl:2: missing required key \"detections\""},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range", "max_range": 0}, "detections": []})",
       "s.jsonl:2: sensor.max_range: must be > 0, got 0.000000"},
      {R"({"stamp": 1, "pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": [["3"]]})",
       "s.jsonl:2: detections[0][0]: expected a number"},
      {R"({"stamp": "1", "pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": []})", "s.jsonl:2: stamp: expected a number"},
      {R"({"stamp": 1, "robot": 1.5, "pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": []})",
       "s.jsonl:2: robot: expected an integer"},
      {R"([1, 2])", "s.jsonl:2: expected an object"},
      // JSON has no NaN: a NaN written by a careless writer is invalid JSON at its column.
      {R"({"stamp": 1, "pose": [0, NaN, 0], "sensor": {"kind": "range"}, "detections": []})",
       "s.jsonl:2: invalid JSON at column 26: syntax error while parsing value - invalid literal; last read: '0, N'"},
      {R"({"stamp": 1e999, "pose": [0, 0, 0], "sensor": {"kind": "range"}, "detections": []})",
       "s.jsonl:2: invalid JSON: number overflow parsing '1e999'"},
  };
  for (const auto& c : cases) EXPECT_EQ(scans_error(good + "\n" + c.line + "\n"), c.error) << c.line;
}

TEST(ScanJson, TheFileIsHeldToItsLimitsAndToUtf8) {
  const std::string text = good + "\n" + good + "\n";
  EXPECT_THROW(parse_scans_jsonl(text, "s.jsonl", {.max_file_bytes = text.size() - 1}), LimitExceeded);
  EXPECT_NO_THROW(parse_scans_jsonl(text, "s.jsonl", {.max_file_bytes = text.size()}));
  const std::string latin1 = good + "\n{\"stamp\": 2, \"x\xe9\": 1}\n";
  EXPECT_NE(scans_error(latin1).find("s.jsonl:2"), std::string::npos) << scans_error(latin1);
  std::string deep = good + "\n";
  for (int k = 0; k < 40; ++k) deep += "[";
  EXPECT_NE(scans_error(deep).find("s.jsonl:2"), std::string::npos) << scans_error(deep);
  EXPECT_TRUE(parse_scans_jsonl("\n\n", "s.jsonl").empty());
}

TEST(ScanJson, TheTrackerFileSetsEveryFieldAndDefaultsTheRest) {
  const TrackerSetup setup = parse_tracker_json(R"({
    "association": "jpda", "detection_probability": 0.8, "p_edge": 0.5, "clutter_rate": 2, "clutter_range": 40,
    "gate_probability": 0.95, "sensor_noise": {"range": {"base": 0.02}}, "dt": 0.5,
    "birth_model": {"motion": "constant_velocity", "velocity": [1, -1], "process_noise": [[0.1, 0], [0, 0.2]]},
    "birth_covariance": [[2, 0.5], [0.5, 3]], "min_crossing_angle": 0.3, "confirm": [3, 4], "miss_limit": 7,
    "max_trace": null, "max_joint_events": 500, "max_tracks": 70, "start_time": 2,
    "targets": [{"mean": [1, 2], "covariance": [[1, 0], [0, 1]]},
                {"mean": [3, 4], "covariance": [[2, 0], [0, 2]], "motion": "constant_velocity", "velocity": [0.5, 0]}]})",
                                                "t.json");
  const AssociationSettings& s = setup.settings;
  const AssociationSettings defaults;
  EXPECT_EQ(s.association, Association::jpda);
  EXPECT_EQ(s.detection.probability, 0.8);
  EXPECT_EQ(s.detection.edge_probability, 0.5);
  EXPECT_EQ(s.clutter_rate, 2.0);
  EXPECT_EQ(s.clutter_range, 40.0);
  EXPECT_EQ(s.gate_probability, 0.95);
  EXPECT_EQ(s.noise.range.base, 0.02);
  EXPECT_EQ(s.noise.range.per_meter, defaults.noise.range.per_meter);
  EXPECT_EQ(s.noise.bearing.base, defaults.noise.bearing.base);
  EXPECT_EQ(s.dt, 0.5);
  ASSERT_TRUE(std::holds_alternative<ConstantVelocity>(s.birth_model.motion));
  EXPECT_EQ(std::get<ConstantVelocity>(s.birth_model.motion).velocity, Eigen::Vector2d(1, -1));
  EXPECT_EQ(s.birth_model.process_noise(1, 1), 0.2);
  EXPECT_EQ(s.birth_covariance(0, 1), 0.5);
  EXPECT_EQ(s.min_crossing_angle, 0.3);
  EXPECT_EQ(s.confirm_hits, 3);
  EXPECT_EQ(s.confirm_steps, 4);
  EXPECT_EQ(s.miss_limit, 7);
  EXPECT_TRUE(std::isinf(s.max_trace));
  EXPECT_EQ(s.max_joint_events, 500);
  EXPECT_EQ(s.max_tracks, 70);
  EXPECT_EQ(setup.start_time, 2.0);
  ASSERT_EQ(setup.known.size(), 2u);
  EXPECT_EQ(setup.known[1].estimate.mean, Eigen::Vector2d(3, 4));
  EXPECT_TRUE(std::holds_alternative<RandomWalk>(setup.known[0].model.motion));
  ASSERT_TRUE(std::holds_alternative<ConstantVelocity>(setup.known[1].model.motion));

  const TrackerSetup empty = parse_tracker_json("{}", "t.json");
  EXPECT_EQ(empty.settings.association, defaults.association);
  EXPECT_EQ(empty.settings.confirm_hits, defaults.confirm_hits);
  EXPECT_EQ(empty.settings.max_trace, defaults.max_trace);
  EXPECT_TRUE(empty.known.empty());
}

TEST(ScanJson, EveryBadTrackerSettingIsNamed) {
  const struct {
    std::string text, error;
  } cases[] = {
      {R"({"detection_probability": 0})", "t.json: detection_probability: must be in (0, 1], got 0.000000"},
      {R"({"detection_probability": 1.5})", "t.json: detection_probability: must be in (0, 1], got 1.500000"},
      {R"({"clutter_rate": -1})", "t.json: clutter_rate: must be finite and >= 0, got -1.000000"},
      {R"({"confirm": [3, 2]})", "t.json: confirm: must be [M, N] with 1 <= M <= N, got [3, 2]"},
      {R"({"confirm": [3]})", "t.json: confirm: expected an array of 2 elements, got 1"},
      {R"({"association": "known"})", "t.json: association: unknown association \"known\" (expected gnn or jpda)"},
      {R"({"gate": 0.9})", "t.json: gate: unknown key"},
      {R"({"birth_model": {"motion": "circular"}})",
       "t.json: birth_model.motion: unknown motion model \"circular\" (expected random_walk or constant_velocity)"},
      {R"({"birth_model": {"velocity": [1, 0]}})", "t.json: birth_model.velocity: only a constant_velocity motion has a velocity"},
      {R"({"birth_model": {"motion": "constant_velocity"}})", "t.json: birth_model: missing required key \"velocity\""},
      {R"({"miss_limit": 0})", "t.json: miss_limit: must be >= 1, got 0"},
      {R"({"targets": [{"mean": [0, 0], "covariance": [[1, 2], [2, 1]]}]})",
       "t.json: targets[0].covariance: not positive definite"},
      {R"({"targets": [{"mean": [0, 0]}]})", "t.json: targets[0]: missing required key \"covariance\""},
  };
  for (const auto& c : cases) {
    const std::string error = tracker_error(c.text);
    // The covariance check words its own reason: only its start is fixed here.
    EXPECT_EQ(error.substr(0, c.error.size()), c.error) << c.text << " -> " << error;
  }
}

}  // namespace
}  // namespace mrtt
