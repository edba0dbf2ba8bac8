#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/result_json.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include <nlohmann/json.hpp>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

using nlohmann::json;

json valid_instance() {
  return json::parse(R"({
    "team_size": 2, "dt": 0.5, "metric": "trace",
    "actions": [[0, 0], [1.5, 0.7]],
    "sensor_noise": {"range": {"base": 0.0001, "per_meter": 0.1}, "bearing": {"base": 0.0001, "per_meter": 0.1}},
    "robots": [{"pose": [1.0, 2.0, 0.3], "sensor": "range"},
               {"pose": [4.0, 0.5, -1.2], "sensor": "bearing", "actions": [[0, 0], [1, 0]]},
               {"pose": [0.0, 0.0, 0.0], "sensor": "range_bearing"}],
    "targets": [{"mean": [3.0, 3.0], "covariance": [[2.1, 0.0], [0.0, 2.1]]}]
  })");
}

std::string error_of(const std::string& text) {
  return test::refusal_message([&] { parse_instance_file(text, "in.json"); });
}

TEST(InstanceJson, ReadsEveryField) {
  const Instance instance = parse_instance_file(valid_instance().dump()).instance;
  EXPECT_EQ(instance.team_size, 2);
  EXPECT_EQ(instance.actions.size(), 2u);
  ASSERT_EQ(instance.robots.size(), 3u);
  EXPECT_EQ(instance.robots[1].sensor, SensorKind::bearing);
  EXPECT_EQ(instance.robots[1].actions[1].v, 1.0);
  EXPECT_EQ(robot_actions(instance, 0).size(), 2u);
  EXPECT_EQ(instance.robots[2].pose.theta, 0.0);
  EXPECT_EQ(instance.targets[0].covariance(1, 1), 2.1);
}

TEST(InstanceJson, DefaultsForOptionalFields) {
  const Instance instance = parse_instance_file(R"({"robots": [{"pose": [0, 0, 0]}], "targets": []})").instance;
  EXPECT_EQ(instance.team_size, 1);
  EXPECT_EQ(instance.dt, 0.5);
  EXPECT_EQ(instance.metric, Metric::trace);
  EXPECT_EQ(instance.actions.size(), 9u);
  EXPECT_EQ(instance.robots[0].sensor, SensorKind::range_bearing);
}

TEST(InstanceJson, RoundTripIsExact) {
  std::mt19937_64 rng(31);
  for (int k = 0; k < 20; ++k) {
    const Instance original = test::random_test_instance(rng, 6, 3, 1 + k % 3, static_cast<Metric>(k % 3));
    const std::string text = instance_to_json(original);
    const Instance back = parse_instance_file(text).instance;
    EXPECT_EQ(instance_to_json(back), text);
    EXPECT_EQ(back.targets[2].covariance, original.targets[2].covariance);
    EXPECT_EQ(back.robots[5].pose.theta, original.robots[5].pose.theta);
  }
}

struct BadCase {
  std::string pointer;  // JSON pointer to replace, or to remove when `value` is null-string "remove"
  json value;
  std::string message;  // expected substring
};

TEST(InstanceJson, EveryKindOfBadInputNamesItsPath) {
  const std::vector<BadCase> cases = {
      {"/team_size", 0, "in.json: team_size: must be >= 1, got 0"},
      {"/team_size", 1.5, "team_size: expected an integer"},
      {"/team_size", 4, "team_size: 4 is larger than the 3 robots"},
      {"/dt", "0.5", "dt: expected a number"},
      {"/dt", -1, "dt: must be > 0"},
      {"/metric", "volume", "metric: unknown metric \"volume\""},
      {"/actions/1", json::array({1}), "actions[1]: expected an array of 2 elements, got 1"},
      {"/actions/0/1", "fast", "actions[0][1]: expected a number"},
      {"/actions", json::array(), "robots[0]: empty action set"},
      {"/robots/1/actions", json::array(), "robots[1].actions: empty action set"},
      {"/robots/0/pose", json::array({1, 2}), "robots[0].pose: expected an array of 3 elements, got 2"},
      {"/robots/2/sensor", "lidar", "robots[2].sensor: unknown sensor \"lidar\""},
      {"/robots/2/colour", "red", "robots[2].colour: unknown key"},
      {"/robots/0", "robot", "robots[0]: expected an object"},
      {"/robots", json::object(), "robots: expected an array"},
      {"/sensor_noise/range/base", -0.1, "sensor_noise.range.base: must be >= 0"},
      {"/sensor_noise/bearing", json::parse(R"({"base": 0, "per_meter": 0})"), "sensor_noise.bearing: base and per_meter are both 0"},
      {"/sensor_noise/sonar", json::object(), "sensor_noise.sonar: unknown key"},
      {"/targets/0/covariance", json::parse("[[1, 0.5], [0.4, 1]]"), "targets[0].covariance: not symmetric"},
      {"/targets/0/covariance", json::parse("[[1, 2], [2, 1]]"), "targets[0].covariance: not positive definite"},
      {"/targets/0/covariance", json::parse("[[0, 0], [0, 0]]"), "targets[0].covariance: not positive definite"},
      {"/targets/0/covariance/1", json::parse("[0]"), "targets[0].covariance[1]: expected an array of 2 elements"},
      {"/targets/0/mean", json::parse("[1, null]"), "targets[0].mean[1]: expected a number"},
      {"/extra", 1, "extra: unknown key"},
  };
  for (const BadCase& c : cases) {
    json doc = valid_instance();
    doc[json::json_pointer(c.pointer)] = c.value;
    const std::string error = error_of(doc.dump());
    EXPECT_NE(error.find(c.message), std::string::npos) << c.pointer << " → " << error;
  }
}

TEST(InstanceJson, NumbersOutOfDoubleRangeAreRejected) {
  std::string text = valid_instance().dump();
  const std::string dt = "\"dt\":0.5";
  ASSERT_NE(text.find(dt), std::string::npos);
  EXPECT_NE(error_of(std::string(text).replace(text.find(dt), dt.size(), "\"dt\":1e999")).find("in.json: invalid JSON: number overflow parsing '1e999'"),
            std::string::npos);
  const std::string pose = "[1.0,2.0,0.3]";
  ASSERT_NE(text.find(pose), std::string::npos);
  EXPECT_NE(error_of(text.replace(text.find(pose), pose.size(), "[1.0,2.0,-1e400]")).find("number overflow"),
            std::string::npos);
}

TEST(InstanceJson, IntegersBeyondInt64AreOutOfRangeNotWrapped) {
  // JSON stores non-negative integers unsigned; read as signed, 2^64 - 1 would become team_size -1.
  for (const char* big : {"18446744073709551615", "9223372036854775808", "2147483648"}) {
    json doc = valid_instance();
    doc.erase("team_size");
    std::string text = doc.dump();
    text.insert(1, std::string("\"team_size\":") + big + ",");
    EXPECT_EQ(error_of(text), "in.json: team_size: integer out of range") << big;
  }
}

TEST(InstanceJson, MissingRequiredKeys) {
  for (const std::string pointer : {"/robots", "/targets", "/robots/0/pose", "/targets/0/mean", "/targets/0/covariance"}) {
    json doc = valid_instance();
    const json::json_pointer p(pointer);
    doc[p.parent_pointer()].erase(p.back());
    const std::string error = error_of(doc.dump());
    EXPECT_NE(error.find("missing required key \"" + p.back() + "\""), std::string::npos) << error;
  }
}

TEST(InstanceJson, SyntaxErrorsGiveLineAndColumn) {
  const std::string error = error_of("{\n  \"team_size\": 2,\n  \"robots\": [}\n");
  EXPECT_NE(error.find("in.json: invalid JSON at line 3"), std::string::npos) << error;
  EXPECT_NE(error_of("").find("invalid JSON"), std::string::npos);
  EXPECT_NE(error_of("[1, 2]").find("expected an object"), std::string::npos);
}

// Issue 30: 20 MB of nested arrays grew to 2.8 GB in the parser before the reader said
// anything. Nesting no field has is refused first; brackets inside strings are not nesting.
TEST(InstanceJson, NestingDeeperThanAnyFieldIsRefusedBeforeParsing) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(error_of(deep), "in.json: nested more than 16 levels deep, deeper than any field of the format");
  EXPECT_EQ(error_of("{\"robots\": " + std::string(17, '[') + std::string(17, ']') + "}"), error_of(deep));
  json with_brackets = valid_instance();
  with_brackets["robots"][0]["sensor"] = std::string(40, '[') + "\\\"" + std::string(40, '{');
  EXPECT_NE(error_of(with_brackets.dump()).find("in.json: robots[0].sensor: "), std::string::npos) << error_of(with_brackets.dump());
  EXPECT_EQ(error_of(valid_instance().dump()), "accepted");
}

TEST(InstanceJson, TextsAboveTheSizeLimitAreRefusedNamingTheSource) {
  const std::string text = valid_instance().dump();
  try {
    parse_instance_file(text, "<stdin>", {.max_file_bytes = 100});
    ADD_FAILURE() << "read above the limit";
  } catch (const LimitExceeded& refusal) {
    EXPECT_EQ(refusal.kind(), Limit::input_bytes);
    EXPECT_EQ(refusal.needed(), static_cast<double>(text.size()));
    EXPECT_NE(std::string(refusal.what()).find("<stdin>: "), std::string::npos);
    EXPECT_NE(std::string(refusal.what()).find(", above the limit of 100 B for an input file"), std::string::npos);
  }
  EXPECT_NO_THROW(parse_instance_file(text, "<stdin>", {.max_file_bytes = text.size()}));
}

TEST(InstanceJson, AStreamWithoutEndIsRefusedOnceItPassesTheLimit) {
  // A device (or a pipe, or a growing file) has no size to check first: it was read whole.
  try {
    read_instance_file("/dev/zero", {.max_file_bytes = std::size_t{1} << 20});
    ADD_FAILURE() << "read /dev/zero";
  } catch (const LimitExceeded& refusal) {
    EXPECT_EQ(refusal.kind(), Limit::input_bytes);
    EXPECT_GT(refusal.needed(), static_cast<double>(std::size_t{1} << 20));
    EXPECT_LE(refusal.needed(), static_cast<double>((std::size_t{1} << 20) + (std::size_t{1} << 16)));
    EXPECT_NE(std::string(refusal.what()).find("/dev/zero: "), std::string::npos) << refusal.what();
  }
  std::istringstream endless_enough(std::string(5000, ' '));
  EXPECT_THROW(read_bounded(endless_enough, "<stdin>", {.max_file_bytes = 4096}), LimitExceeded);
  std::istringstream small(valid_instance().dump());
  EXPECT_EQ(read_bounded(small, "<stdin>"), valid_instance().dump());
}

TEST(InstanceJson, MissingFileIsReported) {
  try {
    read_instance_json("/nonexistent/instance.json");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/instance.json: no such file");
    EXPECT_EQ(e.path(), "/nonexistent/instance.json");
    EXPECT_EQ(e.code(), std::errc::no_such_file_or_directory);
  }
}

TEST(InstanceJson, ErrorsKeepTheFileAndPathInWhereAndOnlyTheProblemInProblem) {
  json instance = valid_instance();
  instance["targets"][0]["covariance"] = {{1.0, 0.0}, {0.0, -1.0}};
  try {
    parse_instance_file(instance.dump(), "in.json");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where(), "in.json: targets[0].covariance");
    EXPECT_EQ(e.problem(), "not positive definite");
    EXPECT_EQ(std::string(e.what()), "in.json: targets[0].covariance: not positive definite");
  }
  try {
    parse_instance_file(instance.dump());
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_EQ(e.where(), "targets[0].covariance");
  }
}

TEST(InstanceJson, AssignmentJsonHasTheDesignedFields) {
  SolveResult r;
  Assignment& a = r.assignment;
  a.algorithm = Algorithm::greedy;
  a.team_size = 2;
  a.value = 1.5;
  a.teams = {{0, {1, 4}, {3, 0}, 1.5}};
  a.idle_robots = {2};
  a.uncovered_targets = {1};
  const json out = json::parse(result_to_json(r));
  EXPECT_EQ(out["algorithm"], "greedy");
  EXPECT_EQ(out["assignments"][0]["robots"], json::array({1, 4}));
  EXPECT_EQ(out["assignments"][0]["actions"], json::array({3, 0}));
  EXPECT_EQ(out["idle_robots"], json::array({2}));
  EXPECT_EQ(out["uncovered_targets"], json::array({1}));
  EXPECT_FALSE(out.contains("relaxed"));
  EXPECT_FALSE(out.contains("proven_optimal"));
  a.status = AssignmentStatus::upper_bound;
  EXPECT_EQ(json::parse(result_to_json(r))["relaxed"], true);
  a.status = AssignmentStatus::time_limited;
  a.gap = 0.25;
  const json limited = json::parse(result_to_json(r));
  EXPECT_FALSE(limited.contains("relaxed"));
  EXPECT_EQ(limited["proven_optimal"], false);
  EXPECT_EQ(limited["gap"], 0.25);
  a.status = AssignmentStatus::proven_optimal;
  a.gap = 0.0;
  EXPECT_EQ(json::parse(result_to_json(r))["proven_optimal"], true);
  a.uncovered_reasons[1] = UncoveredReason::nothing_in_reach;
  EXPECT_EQ(json::parse(result_to_json(r))["uncovered_reasons"], json::parse(R"({"1": "nothing in reach"})"));
}

TEST(InstanceJson, CommunicationIsOptionalAndEveryFieldDefaults) {
  EXPECT_FALSE(parse_instance_file(valid_instance().dump()).communication);
  json doc = valid_instance();
  doc["communication"] = json::object();
  const InstanceFile empty = parse_instance_file(doc.dump());
  ASSERT_TRUE(empty.communication);
  const Communication defaults;
  EXPECT_EQ(empty.communication->comm_range, defaults.comm_range);
  EXPECT_EQ(empty.communication->drop_probability, defaults.drop_probability);
  EXPECT_EQ(empty.communication->hops, defaults.hops);
  EXPECT_EQ(empty.communication->max_rounds, defaults.max_rounds);
  EXPECT_EQ(empty.communication->links, defaults.links);
  EXPECT_EQ(empty.communication->seed, defaults.seed);
  // An empty object changes nothing else: the instance is the file's without it.
  EXPECT_EQ(instance_to_json(empty.instance), instance_to_json(parse_instance_file(valid_instance().dump()).instance));
}

TEST(InstanceJson, CommunicationReadsEveryFieldAndRoundTrips) {
  json doc = valid_instance();
  doc["communication"] = json::parse(
      R"({"comm_range": 8.5, "drop_probability": 0.1, "hops": 3, "max_rounds": 100, "links": [[0, 1], [2, 1]], "seed": 7})");
  const InstanceFile file = parse_instance_file(doc.dump());
  ASSERT_TRUE(file.communication);
  const Communication& c = *file.communication;
  EXPECT_EQ(c.comm_range, 8.5);
  EXPECT_EQ(c.drop_probability, 0.1);
  EXPECT_EQ(c.hops, 3);
  EXPECT_EQ(c.max_rounds, 100);
  ASSERT_TRUE(c.links);
  EXPECT_EQ(*c.links, (std::vector<std::array<int, 2>>{{0, 1}, {2, 1}}));
  EXPECT_EQ(c.seed, 7u);
  const std::string text = instance_to_json(file.instance, file.communication);
  const InstanceFile back = parse_instance_file(text);
  EXPECT_EQ(instance_to_json(back.instance, back.communication), text);

  // Unlimited range, hops and rounds are written as null and read back as unlimited.
  doc["communication"] = json::parse(R"({"comm_range": null, "hops": null, "max_rounds": null})");
  const InstanceFile unlimited = parse_instance_file(doc.dump());
  EXPECT_EQ(unlimited.communication->comm_range, std::numeric_limits<double>::infinity());
  EXPECT_FALSE(unlimited.communication->hops);
  const json written = json::parse(instance_to_json(unlimited.instance, unlimited.communication));
  EXPECT_TRUE(written["communication"]["comm_range"].is_null());
  EXPECT_TRUE(written["communication"]["hops"].is_null());
  EXPECT_FALSE(written["communication"].contains("links"));
  EXPECT_EQ(parse_instance_file(written.dump()).communication->comm_range, std::numeric_limits<double>::infinity());
}

TEST(InstanceJson, BadCommunicationValuesNameTheirField) {
  const std::vector<BadCase> cases = {
      {"/communication", json::array(), "in.json: communication: expected an object"},
      {"/communication/range", 3, "communication.range: unknown key"},
      {"/communication/comm_range", -1, "communication.comm_range: must be >= 0"},
      {"/communication/comm_range", "far", "communication.comm_range: expected a number"},
      {"/communication/comm_range", "inf", "communication.comm_range: expected a number"},
      {"/communication/drop_probability", 1.5, "communication.drop_probability: must be in [0, 1]"},
      {"/communication/drop_probability", -0.1, "communication.drop_probability: must be in [0, 1]"},
      {"/communication/hops", 0, "communication.hops: must be >= 1"},
      {"/communication/hops", 1.5, "communication.hops: expected an integer"},
      {"/communication/max_rounds", 0, "communication.max_rounds: must be >= 1"},
      {"/communication/links", json::object(), "communication.links: expected an array"},
      {"/communication/links", json::parse("[[0, 1, 2]]"), "communication.links[0]: expected an array of 2 elements, got 3"},
      {"/communication/links", json::parse("[[0, 1], [1, 3]]"), "communication.links[1][1]: no robot 3 (there are 3)"},
      {"/communication/links", json::parse("[[-1, 1]]"), "communication.links[0][0]: no robot -1"},
      {"/communication/links", json::parse("[[2, 2]]"), "communication.links[0]: a robot linked to itself"},
      {"/communication/seed", -1, "communication.seed: integer out of range"},
  };
  for (const BadCase& c : cases) {
    json doc = valid_instance();
    doc[json::json_pointer(c.pointer)] = c.value;
    const std::string error = error_of(doc.dump());
    EXPECT_NE(error.find(c.message), std::string::npos) << c.pointer << " → " << error;
  }
}

TEST(InstanceJson, NetworkReportIsWrittenOnlyForDecentralizedResults) {
  SolveResult a;
  a.assignment.algorithm = Algorithm::distributed_greedy;
  EXPECT_FALSE(json::parse(result_to_json(a)).contains("network"));
  a.network = NetworkReport{{.rounds = 7, .diameter = 3, .broadcasts = 40, .deliveries = 90, .bytes = 1234,
                             .evaluations_max = 50, .evaluations_total = 300},
                            {4, 5},
                            {6},
                            {7}};
  const json network = json::parse(result_to_json(a))["network"];
  EXPECT_EQ(network, json::parse(R"({"rounds": 7, "diameter": 3, "broadcasts": 40, "deliveries": 90, "bytes": 1234,
      "evaluations_max": 50, "evaluations_total": 300, "duplicated_robots": [4, 5], "undecided_robots": [6],
      "unmatched_robots": [7]})"));
  a.network->diameter = -1;  // disconnected
  EXPECT_TRUE(json::parse(result_to_json(a))["network"]["diameter"].is_null());
}

TEST(InstanceJson, SensingLimitsConventionsAndBearingNoiseReadAndRoundTrip) {
  json j = valid_instance();
  j["sensing"] = {{"max_range", 6.0}, {"fov", nullptr}};
  j["unicycle"] = "turn_then_move";
  j["sensor_noise"]["bearing"]["per_radian"] = 0.02;
  j["robots"][0]["fov"] = 1.2;
  j["robots"][1]["max_range"] = nullptr;
  const Instance instance = parse_instance_file(j.dump()).instance;
  EXPECT_EQ(instance.sensing.max_range, 6.0);
  EXPECT_EQ(instance.sensing.fov, SensingRegion{}.fov);
  EXPECT_EQ(instance.unicycle, UnicycleOrder::turn_then_move);
  EXPECT_EQ(instance.sensor_noise.bearing.per_radian, 0.02);
  EXPECT_EQ(instance.sensor_noise.range.per_radian, 0.0);
  EXPECT_EQ(sensing_region(instance, 0).max_range, 6.0);  // the shared range, its own fov
  EXPECT_EQ(sensing_region(instance, 0).fov, 1.2);
  EXPECT_TRUE(sensing_region(instance, 1).unlimited());  // null: explicitly unlimited
  const std::string written = instance_to_json(instance);
  EXPECT_EQ(instance_to_json(parse_instance_file(written).instance), written);
  const json back = json::parse(written);
  EXPECT_EQ(back["sensing"]["max_range"], 6.0);
  EXPECT_TRUE(back["robots"][1]["max_range"].is_null());
  EXPECT_EQ(back["unicycle"], "turn_then_move");
  // Without limits nothing new is written: files write as before.
  const json plain = json::parse(instance_to_json(parse_instance_file(valid_instance().dump()).instance));
  for (const char* key : {"sensing", "unicycle"}) EXPECT_FALSE(plain.contains(key)) << key;
  EXPECT_FALSE(plain["sensor_noise"]["bearing"].contains("per_radian"));
  EXPECT_FALSE(plain["robots"][0].contains("max_range"));
}

TEST(InstanceJson, DetectionProbabilitiesReadAndRoundTripAndAreLeftOutAtOne) {
  json j = valid_instance();
  j["sensing"] = {{"max_range", 6.0}, {"detection_probability", 0.9}, {"p_edge", 0.5}};
  j["robots"][0]["detection_probability"] = 0.7;
  j["robots"][1]["p_edge"] = 0.2;
  const Instance instance = parse_instance_file(j.dump()).instance;
  EXPECT_EQ(instance.sensing.detection.probability, 0.9);
  EXPECT_EQ(instance.sensing.detection.edge_probability, 0.5);
  EXPECT_EQ(sensing_region(instance, 0).detection.probability, 0.7);  // its own p0, the shared edge
  EXPECT_EQ(sensing_region(instance, 0).detection.edge_probability, 0.5);
  EXPECT_EQ(sensing_region(instance, 1).detection.probability, 0.9);
  EXPECT_EQ(sensing_region(instance, 1).detection.edge_probability, 0.2);
  const std::string written = instance_to_json(instance);
  EXPECT_EQ(instance_to_json(parse_instance_file(written).instance), written);
  const json back = json::parse(written);
  EXPECT_EQ(back["sensing"]["detection_probability"], 0.9);
  EXPECT_EQ(back["sensing"]["p_edge"], 0.5);
  EXPECT_EQ(back["robots"][0]["detection_probability"], 0.7);
  EXPECT_FALSE(back["robots"][0].contains("p_edge"));
  EXPECT_EQ(back["robots"][1]["p_edge"], 0.2);
  // p_D = 1 (the default, or given) is not written: such files write as before.
  j = valid_instance();
  j["sensing"] = {{"detection_probability", 1.0}};
  const json plain = json::parse(instance_to_json(parse_instance_file(j.dump()).instance));
  EXPECT_FALSE(plain.contains("sensing"));
  // Without sensing limits a p_D below 1 still writes the sensing object.
  j["sensing"]["detection_probability"] = 0.8;
  EXPECT_EQ(json::parse(instance_to_json(parse_instance_file(j.dump()).instance))["sensing"]["detection_probability"], 0.8);
}

TEST(InstanceJson, BadDetectionProbabilitiesNameTheirField) {
  const auto message = [](const json& j) {
    return test::refusal_message([&] { parse_instance_file(j.dump(), "step.json"); });
  };
  for (double p : {0.0, 1.5}) {
    json j = valid_instance();
    j["sensing"] = {{"detection_probability", p}};
    EXPECT_NE(message(j).find("step.json: sensing.detection_probability: must be in (0, 1]"), std::string::npos) << message(j);
    j = valid_instance();
    j["robots"][1]["max_range"] = 4.0;
    j["robots"][1]["p_edge"] = p;
    EXPECT_NE(message(j).find("step.json: robots[1].p_edge: must be in (0, 1]"), std::string::npos) << message(j);
  }
  json j = valid_instance();
  j["sensing"] = {{"p_edge", 0.5}};
  EXPECT_NE(message(j).find("step.json: sensing.p_edge: needs a finite max_range"), std::string::npos) << message(j);
  j = valid_instance();
  j["robots"][0]["detection_probability"] = "high";
  EXPECT_NE(message(j).find("step.json: robots[0].detection_probability: expected a number"), std::string::npos) << message(j);
}

TEST(InstanceJson, BadSensingLimitsNameTheirField) {
  const auto message = [](const json& j) {
    return test::refusal_message([&] { parse_instance_file(j.dump(), "step.json"); });
  };
  json j = valid_instance();
  j["sensing"] = {{"fov", 7.0}};
  EXPECT_NE(message(j).find("step.json: sensing.fov: must be at most 2π"), std::string::npos) << message(j);
  j = valid_instance();
  j["sensing"] = {{"range", 7.0}};
  EXPECT_NE(message(j).find("step.json: sensing.range: unknown key"), std::string::npos) << message(j);
  j = valid_instance();
  j["robots"][1]["max_range"] = 0;
  EXPECT_NE(message(j).find("step.json: robots[1].max_range: must be > 0"), std::string::npos) << message(j);
  j = valid_instance();
  j["robots"][0]["fov"] = "wide";
  EXPECT_NE(message(j).find("step.json: robots[0].fov: expected a number"), std::string::npos) << message(j);
  j = valid_instance();
  j["unicycle"] = "turn_first";
  EXPECT_NE(message(j).find("step.json: unicycle: unknown unicycle \"turn_first\""), std::string::npos) << message(j);
  j = valid_instance();
  j["sensor_noise"]["range"]["per_radian"] = -1;
  EXPECT_NE(message(j).find("step.json: sensor_noise.range.per_radian: must be >= 0"), std::string::npos) << message(j);
}

}  // namespace
}  // namespace mrtt
