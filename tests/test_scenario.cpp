// Scenario files: defaults, placement, the shipped scenarios, round trips, and every kind of error.
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/scenario.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

constexpr const char* kMinimal = R"(robots:
  - {pose: [1, 2, 0.5]}
targets:
  - {motion: random_walk, position: [5, 5]}
)";

std::string error_of(const std::string& yaml) {
  return test::refusal_message([&] { parse_scenario(yaml, "test.yaml"); });
}

TEST(Scenario, MinimalFileGetsTheDocumentedDefaults) {
  const Scenario s = parse_scenario(kMinimal, "test.yaml");
  const Scenario defaults;
  EXPECT_EQ(s.dt, defaults.dt);
  EXPECT_EQ(s.steps, 200);
  EXPECT_EQ(s.world.width, 20.0);
  EXPECT_EQ(s.fleet.actions.size(), 9u);
  EXPECT_EQ(s.tracker.algorithm, Algorithm::greedy);
  EXPECT_EQ(s.tracker.team_size, 1);
  ASSERT_EQ(s.fleet.robots.size(), 1u);
  EXPECT_EQ(s.fleet.robots[0].sensor, SensorKind::range_bearing);
  EXPECT_EQ(s.fleet.robots[0].pose.theta, 0.5);
  ASSERT_EQ(s.world.targets.size(), 1u);
  EXPECT_TRUE(s.world.targets[0].position.isApprox(Eigen::Vector2d(5, 5)));
  EXPECT_FALSE(s.tracker.priors[0].error.has_value());
  EXPECT_EQ(parse_scenario_file(kMinimal, "test.yaml").figures.snapshot_times, (std::vector<double>{0, 30, 60}));
}

TEST(Scenario, CircularTargetStartsOnItsCircleAtThePhase) {
  const Scenario s = parse_scenario(R"(robots: [{pose: [0, 0, 0]}]
targets:
  - {motion: circular, center: [10, 10], turn_rate: -0.3, speed: 1.2, phase: 1.0}
)",
                                    "test.yaml");
  const auto& circle = std::get<CircularMotion>(s.world.targets[0].motion);
  EXPECT_EQ(circle.turn_rate, -0.3);
  const Eigen::Vector2d expected = Eigen::Vector2d(10, 10) + 4.0 * Eigen::Vector2d(std::cos(1.0), std::sin(1.0));
  EXPECT_TRUE(s.world.targets[0].position.isApprox(expected, 1e-12));
}

TEST(Scenario, RobotCountIsPlacedInTheWorldDeterministicallyWithCycledSensors) {
  const std::string yaml = R"(world: {width: 30, height: 10}
seed: 7
robots: {count: 5, sensor: [range, bearing]}
targets: [{motion: random_walk, position: [1, 1]}]
)";
  const Scenario a = parse_scenario(yaml, "a.yaml"), b = parse_scenario(yaml, "b.yaml");
  const Scenario c = parse_scenario(yaml, "c.yaml", {.seed = 8});
  ASSERT_EQ(a.fleet.robots.size(), 5u);
  for (std::size_t i = 0; i < a.fleet.robots.size(); ++i) {
    const Pose& p = a.fleet.robots[i].pose;
    EXPECT_TRUE(p.x >= 0 && p.x <= 30 && p.y >= 0 && p.y <= 10) << i;
    EXPECT_EQ(a.fleet.robots[i].sensor, i % 2 ? SensorKind::bearing : SensorKind::range);
    EXPECT_EQ(p.x, b.fleet.robots[i].pose.x);
    EXPECT_NE(p.x, c.fleet.robots[i].pose.x);
  }
  EXPECT_EQ(c.seed, 8u);
}

TEST(Scenario, SensingLimitsAreSharedPerTeamOrPerRobotAndReadBack) {
  const Scenario listed = parse_scenario(R"(
sensing: {max_range: 6, fov: 1.5}
unicycle: turn_then_move
robots:
  - {pose: [0, 0, 0]}
  - {pose: [1, 0, 0], max_range: ~, fov: 0.5}
targets: [{motion: random_walk, position: [5, 5]}]
)", "limits.yaml");
  EXPECT_EQ(listed.fleet.sensing.max_range, 6.0);
  EXPECT_EQ(listed.fleet.unicycle, UnicycleOrder::turn_then_move);
  EXPECT_EQ(sensing_region(listed, 0).fov, 1.5) << "the shared limits";
  EXPECT_TRUE(std::isinf(sensing_region(listed, 1).max_range)) << "null: unlimited, whatever is shared";
  EXPECT_EQ(sensing_region(listed, 1).fov, 0.5);
  EXPECT_EQ(to_json(parse_scenario(to_json(listed), "resolved.json")), to_json(listed));

  const Scenario team =
      parse_scenario("robots: {count: 3, max_range: 4}\ntargets: [{motion: random_walk, position: [5, 5]}]\n", "t.yaml");
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sensing_region(team, i).max_range, 4.0) << i;
  EXPECT_TRUE(any_sensing_limit(team));

  const Scenario unlimited = parse_scenario("robots: {count: 2}\ntargets: [{motion: random_walk, position: [5, 5]}]\n", "u.yaml");
  EXPECT_FALSE(any_sensing_limit(unlimited));
  const std::string json = to_json(unlimited);
  EXPECT_EQ(json.find("sensing"), std::string::npos) << "defaults are not written: runs document as before";
  EXPECT_EQ(json.find("unicycle"), std::string::npos);
  EXPECT_EQ(json.find("max_range"), std::string::npos);
}

TEST(Scenario, OverridesReplaceFileValues) {
  const Scenario s = parse_scenario(kMinimal, "t.yaml", {.seed = 3, .steps = 12, .algorithm = Algorithm::random});
  EXPECT_EQ(s.seed, 3u);
  EXPECT_EQ(s.steps, 12);
  EXPECT_EQ(s.tracker.algorithm, Algorithm::random);
}

TEST(Scenario, ShippedScenariosParseAndRoundTripThroughJson) {
  const std::vector<std::string_view> names = builtin_scenario_names();
  for (const char* expected : {"paper-sufficient", "paper-limited", "bearing-pairs", "mixed-sensors", "large", "failures",
                              "limited-range", "cameras", "attack"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const std::string_view name : names) {
    const Scenario s = parse_scenario(*builtin_scenario(name), std::string(name));
    EXPECT_EQ(s.name, name);
    const std::string json = to_json(s);
    EXPECT_EQ(to_json(parse_scenario(json, "resolved.json")), json) << name;
  }
  EXPECT_FALSE(builtin_scenario("no-such-scenario"));
}

TEST(Scenario, EveryFeatureRoundTripsThroughJson) {
  const std::string yaml = R"(name: everything
world: {width: 12.5, height: 8}
dt: 0.25
steps: 17
seed: 99
actions: [[0, 0], [1, 0.1]]
sensor_noise: {range: {base: 0.01, per_meter: 0.02}, bearing: {base: 0.003}}
robots:
  - {pose: [1, 2, 0.5], sensor: range, actions: {speeds: [0, 2], turn_rates: [0.3]}}
  - {pose: [3, 4, -1], sensor: bearing}
targets:
  - {motion: waypoints, points: [[0, 0], [4, 0], [4, 4]], speed: 0.7, loop: false, initial_error: [0.1, -0.2]}
  - {motion: constant_velocity, position: [1, 1], velocity: [0.2, 0], process_noise: [[0.02, 0.001], [0.001, 0.03]]}
  - {motion: circular, position: [3, 0], center: [0, 0], turn_rate: 0.1, initial_covariance: 2.5}
tracker: {metric: logdet, team_size: 2, algorithm: optimal, motion: random_walk, process_noise: 0.05}
failures: [{robot: 1, step: 3, recover: 9}, {adversarial: 2, step: 4}, {robot: 0, step: 5}]
outputs: {snapshot_times: [0, 2.5], trail_seconds: 3}
)";
  const Scenario s = parse_scenario(yaml, "everything.yaml");
  EXPECT_EQ(s.fleet.robots[0].actions.size(), 2u);
  EXPECT_EQ(s.fleet.sensor_noise.bearing.per_meter, SensorNoise{}.bearing.per_meter);  // default kept
  EXPECT_TRUE(s.world.targets[0].position.isApprox(Eigen::Vector2d(0, 0)));           // the route's start
  EXPECT_EQ(s.world.targets[1].process_noise(0, 1), 0.001);
  EXPECT_EQ(s.tracker.priors[2].covariance(1, 1), 2.5);
  EXPECT_EQ(s.tracker.motion, TrackerMotion::random_walk);
  ASSERT_EQ(s.world.failures.size(), 2u);
  EXPECT_EQ(s.world.failures[0].recover_step, 9);
  EXPECT_FALSE(s.world.failures[1].recover_step);
  ASSERT_EQ(s.world.adversarial_failures.size(), 1u);
  EXPECT_EQ(s.world.adversarial_failures[0].attacks, 2);
  EXPECT_EQ(s.world.adversarial_failures[0].step, 4);
  EXPECT_EQ(planner_settings(s).attacks, 2) << "a resilient tracker plans for the attack";
  const std::string json = to_json(s);
  EXPECT_EQ(to_json(parse_scenario(json, "resolved.json")), json);
}

TEST(Scenario, ErrorsNameFileLineFieldAndProblem) {
  const std::string robots = "robots: [{pose: [0, 0, 0]}]\n";
  const std::string targets = "targets: [{motion: random_walk, position: [1, 1]}]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {robots + targets + "colour: red\n", "test.yaml:3: colour: unknown field"},
      {"dt: fast\n" + robots + targets, "test.yaml:1: dt: expected a number, got \"fast\""},
      {"steps: 2.5\n" + robots + targets, "test.yaml:1: steps: expected an integer, got \"2.5\""},
      {"steps: -1\n" + robots + targets, "test.yaml:1: steps: must be >= 0"},
      {"seed: -1\n" + robots + targets, "test.yaml:1: seed: must be >= 0, got -1"},  // issue 30: "expected an integer"
      {"dt: .nan\n" + robots + targets, "test.yaml:1: dt: expected a number"},
      {"dt: 0\n" + robots + targets, "test.yaml:1: dt: must be > 0"},
      {robots, "test.yaml:1: missing required field \"targets\""},
      {"robots: {count: 0}\n" + targets, "test.yaml:1: robots.count: must be in [1, 100000]"},
      {"robots: [{pose: [0, 0]}]\n" + targets, "test.yaml:1: robots[0].pose: expected a list of 3 numbers, got 2"},
      {"robots: [{pose: [0, 0, 0], sensor: sonar}]\n" + targets, "robots[0].sensor: unknown value \"sonar\""},
      {robots + "targets: [{motion: teleport, position: [1, 1]}]\n", "targets[0].motion: unknown motion model \"teleport\""},
      {robots + "targets:\n  - {motion: random_walk, position: [1, 1]}\n  - {motion: random_walk, position: [1, 1],\n     process_noise: [[1, 2], [2, 1]]}\n",
       "test.yaml:5: targets[1].process_noise: not positive definite"},
      {robots + "targets: [{motion: circular, center: [0, 0], turn_rate: 1, speed: 1, position: [1, 1]}]\n",
       "targets[0]: a circular target needs either \"position\" or \"speed\""},
      {robots + "targets: [{motion: waypoints, points: [[0, 0], [1, 1]], speed: 1}]\n",
       "targets[0].points: a looping route needs at least 3 points, got 2"},
      {robots + targets + "tracker: {team_size: 2}\n", "test.yaml:3: tracker.team_size: 2 is larger than the 1 robot"},
      {robots + targets + "tracker: {algorithm: lp-bound}\n", "test.yaml:3: tracker.algorithm: lp-bound is an upper bound"},
      {robots + targets + "failures: [{robot: 4, step: 3}]\n", "test.yaml:3: failures[0].robot: no robot 4 (there are 1)"},
      {robots + targets + "failures: [{robot: 0, step: 3, recover: 2}]\n", "failures[0].recover: must be after the failure step 3"},
      {robots + targets + "failures: [{adversarial: 0, step: 3}]\n", "test.yaml:3: failures[0].adversarial: must be >= 1 robots"},
      {robots + targets + "failures: [{adversarial: 1, step: 0}]\n", "test.yaml:3: failures[0].step: must be >= 1"},
      {robots + targets + "failures: [{adversarial: 1, step: 2, recover: 4}]\n", "failures[0].recover: unknown field"},
      {robots + targets + "failures:\n  - {adversarial: 1, step: 2}\n  - {robot: 9, step: 3}\n",  // the file's entry and line
       "test.yaml:5: failures[1].robot: no robot 9 (there are 1)"},
      {robots + targets + "sensor_noise: {range: {base: -1}}\n", "test.yaml:3: sensor_noise.range.base: must be >= 0"},
      {robots + targets + "tracker: {team_size: 99999999999}\n", "tracker.team_size: integer out of range"},
      {robots + "targets: [{motion: random_walk, position: [1, 1]\n", "test.yaml:3:1: YAML syntax error"},  // unclosed flow mapping
      {"- just\n- a list\n", "test.yaml:1: expected a mapping"},
      {robots + targets + "communication: {comm_range: 5}\n",
       "tracker.algorithm: greedy plans for the whole team; with a communication section each robot plans"},
      {robots + targets + "tracker: {algorithm: auction}\ncommunication: {drop_probability: 2}\n",
       "test.yaml:4: communication.drop_probability: must be in [0, 1]"},
      {robots + targets + "tracker: {algorithm: auction}\ncommunication: {range: 5}\n", "test.yaml:4: communication.range: unknown field"},
      {robots + targets + "tracker: {algorithm: auction}\ncommunication:\n  partitions: [{from_step: 5, to_step: 5, groups: []}]\n",
       "test.yaml:5: communication.partitions[0].to_step: must be after from_step 5, got 5"},
      {robots + targets + "tracker: {algorithm: auction}\ncommunication:\n  partitions: [{from_step: 1, to_step: 5, groups: [[0], [3]]}]\n",
       "communication.partitions[0].groups[1][0]: no robot 3 (there are 1)"},
      {robots + targets + "tracker: {algorithm: auction}\ncommunication:\n  partitions: [{from_step: 1, to_step: 5, groups: [[0], [0]]}]\n",
       "communication.partitions[0].groups[1][0]: robot 0 is in two groups"},
  };
  for (const auto& [yaml, expected] : cases) {
    const std::string message = error_of(yaml);
    EXPECT_NE(message.find(expected), std::string::npos) << "got: " << message << "\nexpected: " << expected << "\nfor:\n" << yaml;
  }
}

TEST(Scenario, SearchSectionIsReadAndBadValuesAreRefusedWithTheirLine) {
  const std::string base = std::string(kMinimal) + "tracker: {association: gnn}\n";
  const Scenario s = parse_scenario(base + "search: {cell: 0.5, expected_targets: 3, birth_rate: 0.1, find_value: 2, horizon: 6}\n", "test.yaml");
  ASSERT_TRUE(s.search);
  EXPECT_EQ(s.search->cell, 0.5);
  EXPECT_EQ(s.search->expected_targets, 3.0);
  EXPECT_EQ(s.search->birth_rate, 0.1);
  EXPECT_EQ(s.search->find_value, 2.0);
  EXPECT_EQ(s.search->horizon, 6);
  EXPECT_FALSE(parse_scenario(base, "test.yaml").search);
  EXPECT_EQ(error_of(base + "search: {cell: 0}\n"), "test.yaml:6: search.cell: must be finite and > 0, got 0");
  EXPECT_EQ(error_of(base + "search:\n  cell: 1\n  expected_targets: .nan\n"),
            "test.yaml:8: search.expected_targets: expected a number, got \".nan\"");
  EXPECT_EQ(error_of(base + "search:\n  cell: 1\n  expected_targets: -2\n"),
            "test.yaml:8: search.expected_targets: must be finite and >= 0, got -2");
  EXPECT_EQ(error_of(base + "search: {cells: 1}\n"), "test.yaml:6: search.cells: unknown field");
  EXPECT_EQ(error_of(base + "search:\n  birth_rate: -1\n"), "test.yaml:7: search.birth_rate: must be finite and >= 0, got -1");
  EXPECT_EQ(error_of(base + "search:\n  find_value: .inf\n"), "test.yaml:7: search.find_value: expected a number, got \".inf\"");
  EXPECT_EQ(error_of(base + "search:\n  horizon: 0\n"), "test.yaml:7: search.horizon: must be 1 to 1000 steps, got 0");
  EXPECT_EQ(error_of(base + "search:\n  horizon: 2.5\n").find("test.yaml:7: search.horizon"), 0u);
  EXPECT_EQ(test::refusal_message<LimitExceeded>([&] { parse_scenario(base + "search: {cell: 0.001}\n", "test.yaml"); }),
            "the search map of a 20 × 20 m world in cells of 0.001 m has 4e+08 cells, above the limit of 1000000 (search.max_cells)");
  // A target given a birth, even at 0, is not known at the start; without a tracker of detections it is refused.
  EXPECT_NE(error_of(std::string(kMinimal) + "  - {motion: random_walk, position: [1, 1], birth: 0}\n").find("tracker.association"),
            std::string::npos);
}

TEST(Scenario, CommunicationSectionMakesTheLoopDecentralizedWithPartitions) {
  const Scenario s = parse_scenario(R"(robots: {count: 4}
targets: [{motion: random_walk, position: [5, 5]}]
tracker: {algorithm: distributed-greedy}
communication:
  comm_range: inf
  drop_probability: 0.1
  hops: 3
  max_rounds: 50
  partitions: [{from_step: 10, to_step: 20, groups: [[0, 1], [2]]}]
)",
                                    "test.yaml");
  ASSERT_TRUE(s.fleet.communication);
  EXPECT_TRUE(std::isinf(s.fleet.communication->radio.comm_range));
  EXPECT_EQ(s.fleet.communication->radio.drop_probability, 0.1);
  EXPECT_EQ(s.fleet.communication->radio.hops, 3);
  EXPECT_EQ(s.fleet.communication->radio.max_rounds, 50);
  ASSERT_EQ(s.fleet.communication->partitions.size(), 1u);
  const ScenarioCommunication& c = *s.fleet.communication;
  EXPECT_TRUE(partitioned(c.partitions, 0, 2, 10)) << "across the groups while in force";
  EXPECT_TRUE(partitioned(c.partitions, 2, 1, 19));
  EXPECT_FALSE(partitioned(c.partitions, 0, 2, 9)) << "before";
  EXPECT_FALSE(partitioned(c.partitions, 0, 2, 20)) << "to_step is the first step healed";
  EXPECT_FALSE(partitioned(c.partitions, 0, 1, 15)) << "within a group";
  EXPECT_FALSE(partitioned(c.partitions, 0, 3, 15)) << "robot 3 is in no group and keeps its links";
  const std::string json = to_json(s);
  EXPECT_NE(json.find("\"partitions\""), std::string::npos);
  EXPECT_EQ(to_json(parse_scenario(json, "resolved.json")), json);
  EXPECT_FALSE(parse_scenario(kMinimal, "t.yaml").fleet.communication) << "no section: one tracker for the team";
}

TEST(Scenario, ValidateRejectsProgrammaticMistakes) {
  Scenario s = parse_scenario(kMinimal, "t.yaml");
  s.tracker.priors[0].covariance(0, 1) = 5.0;
  EXPECT_THROW(validate(s), InvalidInput);
  s = parse_scenario(kMinimal, "t.yaml");
  s.world.targets.clear();
  EXPECT_THROW(validate(s), InvalidInput);
  s = parse_scenario(kMinimal, "t.yaml");
  s.world.targets.push_back(s.world.targets[0]);  // two targets, one prior
  EXPECT_EQ(test::where_refused([&] { validate(s); }), "tracker.priors");
  s.tracker.priors.clear();  // none given: every target the default prior
  validate(s);
  EXPECT_EQ(prior(s, 1).covariance, TargetPrior{}.covariance);
}

/// `robots` robots, each with a list of `actions` actions: shared through one YAML alias, or
/// written out in full.
std::string robots_with_actions(int robots, int actions, bool aliased) {
  std::string list = "[";
  for (int a = 0; a < actions; ++a) list += std::string(a ? ", " : "") + "[0." + std::to_string(a % 10) + ", 0]";
  list += "]";
  std::string yaml = "targets: [{motion: random_walk, position: [5, 5]}]\nrobots:\n";
  for (int r = 0; r < robots; ++r)
    yaml += "  - {pose: [1, 1, 0], actions: " + (!aliased ? list : r == 0 ? "&A " + list : std::string("*A")) + "}\n";
  return yaml;
}

/// The refusal of parse_scenario(yaml) under `limits`; fails the test when it is accepted.
LimitExceeded refusal_of(const std::string& yaml, const InputLimits& limits) {
  const std::optional<LimitExceeded> refusal = test::thrown<LimitExceeded>([&] { parse_scenario(yaml, "a.yaml", {}, limits); });
  if (!refusal) ADD_FAILURE() << "accepted";
  return refusal.value_or(LimitExceeded(Limit::memory_bytes, 0, 0, ""));
}

// Issue 30: 10⁴ robots sharing one 10⁴-action list through an alias (630 KB) exhausted memory
// while it was expanded. The expanded size is measured from the parser's events first: aliased
// or written out, the scenario costs the same, and a small file is refused like a large one.
TEST(Scenario, YamlAliasesAreMeasuredExpandedAndRefusedAboveTheMemoryLimit) {
  const std::string aliased = robots_with_actions(300, 300, true), expanded = robots_with_actions(300, 300, false);
  ASSERT_LT(aliased.size() * 50, expanded.size());
  const InputLimits tight{.max_memory_bytes = std::size_t{16} << 20};
  const LimitExceeded from_alias = refusal_of(aliased, tight), written_out = refusal_of(expanded, tight);
  EXPECT_EQ(from_alias.kind(), Limit::memory_bytes);
  EXPECT_EQ(from_alias.limit(), static_cast<double>(tight.max_memory_bytes));
  EXPECT_EQ(from_alias.needed(), written_out.needed());
  // 300 robots of 908 nodes each (a mapping, two keys, the pose's 4, the list's 1 + 300 × 3), and 9 more.
  EXPECT_NE(std::string(from_alias.what()).find("a.yaml: the scenario, its YAML aliases expanded, has 2.72e+05 nodes"),
            std::string::npos)
      << from_alias.what();
  // Under a limit it fits, every robot gets the whole list.
  const Scenario s = parse_scenario(aliased, "a.yaml", {}, {.max_memory_bytes = std::size_t{1} << 30});
  ASSERT_EQ(s.fleet.robots.size(), 300U);
  EXPECT_EQ(s.fleet.robots[299].actions.size(), 300U);
  EXPECT_EQ(s.fleet.robots[299].actions.back().v, 0.9);
}

// Aliases of aliases multiply: eight levels of ten from a few hundred bytes, refused at once.
TEST(Scenario, NestedAliasesAreRefusedWithoutBeingExpanded) {
  std::string yaml = "targets: [{motion: random_walk, position: [5, 5]}]\nlists:\n  - &l0 [[0, 0], [1, 0]]\n";
  for (int level = 1; level <= 8; ++level) {
    const std::string below = "*l" + std::to_string(level - 1);
    yaml += "  - &l" + std::to_string(level) + " [" + below;
    for (int k = 1; k < 10; ++k) yaml += ", " + below;
    yaml += "]\n";
  }
  yaml += "robots: [{pose: [1, 1, 0], actions: *l8}]\n";
  ASSERT_LT(yaml.size(), 1000U);
  const LimitExceeded refusal = refusal_of(yaml, {});  // the default limit: half the physical memory
  EXPECT_GT(refusal.needed(), 7e8 * 2);  // 7.1·10⁸ nodes, at well over 2 bytes each
}

TEST(Scenario, NestingDeeperThanAnyFieldIsRefusedWithItsLine) {
  const std::string deep = std::string(kMinimal) + "outputs: " + std::string(40, '[') + std::string(40, ']') + "\n";
  EXPECT_EQ(error_of(deep), "test.yaml:5: nested more than 16 levels deep, deeper than any field of the format");
  std::string block = std::string(kMinimal) + "outputs:\n";
  for (int level = 1; level <= 20; ++level) block += std::string(2 * level, ' ') + "k" + std::to_string(level) + ":\n";
  EXPECT_NE(error_of(block).find("nested more than 16 levels deep"), std::string::npos) << error_of(block);
  // yaml-cpp scans a flow collection whole before its first node: the text is checked first.
  EXPECT_EQ(error_of("{\"robots\":" + std::string(1000000, '[')),
            "test.yaml:1: nested more than 16 levels deep, deeper than any field of the format");
  EXPECT_EQ(error_of("name: &n !!str\n  " + std::string(20, '[')).substr(0, 12), "test.yaml:2:");
  // Brackets in scalars and comments are not nesting.
  const std::string brackets(20, '[');
  for (const std::string& name : {"\"" + brackets + "\"", "'it''s " + brackets + "'", "a" + brackets, "|\n  " + brackets + "\n  x"})
    EXPECT_EQ(error_of("name: " + name + "  # " + brackets + "\n" + kMinimal), "accepted") << name;
}

TEST(Scenario, TextThatIsNotUtf8IsRefusedWithItsLine) {
  // The fuzzer's find: a name with byte 0xAA was read, and writing it to JSON threw nlohmann's
  // type_error, which no caller catches.
  EXPECT_EQ(error_of(std::string(kMinimal) + "name: caf\xAA\n"), "test.yaml:5: not UTF-8 text (byte 0xAA)");
  for (const char* bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82"})
    EXPECT_NE(error_of("name: \"" + std::string(bad) + "\"\n" + kMinimal).find("test.yaml:1: not UTF-8 text"), std::string::npos) << bad;
  EXPECT_EQ(error_of("name: \"caf\xC3\xA9 \xC2\xB1 \xE2\x82\xAC \xF0\x9F\xA4\x96\"\n" + std::string(kMinimal)), "accepted");
}

TEST(Scenario, InputAboveTheSizeLimitIsRefusedNamingTheFile) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / ("mrtt-size-" + std::to_string(::getpid()) + ".yaml");
  {
    std::ofstream file(path);
    file << kMinimal << std::string(4096, '#') << "\n";
  }
  try {
    load_scenario(path, {}, {.max_file_bytes = 4096});
    ADD_FAILURE() << "read above the limit";
  } catch (const LimitExceeded& refusal) {
    EXPECT_EQ(refusal.kind(), Limit::input_bytes);
    EXPECT_EQ(refusal.limit(), 4096.0);
    const std::string message = refusal.what();
    EXPECT_EQ(message.rfind(path.string() + ": 4.08 KiB, above the limit of 4 KiB for an input file", 0), 0U) << message;
  }
  EXPECT_NO_THROW(load_scenario(path, {}, {.max_file_bytes = 8192}));
  std::filesystem::remove(path);
  EXPECT_THROW(parse_scenario(kMinimal, "t.yaml", {}, {.max_file_bytes = 10}), LimitExceeded);
}

TEST(Scenario, LoadScenarioReportsAMissingFile) {
  try {
    load_scenario("/nonexistent/scenario.yaml");
    FAIL();
  } catch (const IoError& error) {
    EXPECT_EQ(std::string(error.what()), "/nonexistent/scenario.yaml: no such file");
    EXPECT_EQ(error.code(), std::errc::no_such_file_or_directory);
  }
}

TEST(ScenarioDetections, WithExpectedInformationThePlannerIsGivenTheWorldsDetectionProbability) {
  const std::string robots = "robots:\n  - {pose: [1, 2, 0.5]}\n  - {pose: [3, 2, 0], max_range: ~}\n"
                             "  - {pose: [5, 2, 0], max_range: 4}\n";
  const std::string rest = "targets:\n  - {motion: random_walk, position: [5, 5]}\ntracker: {association: gnn";
  const std::string world = "world: {detection_probability: 0.95, p_edge: 0.5}\n";
  for (const char* shared : {"sensing: {max_range: 10}\n", ""}) {
    const Scenario s = parse_scenario(world + shared + robots + rest + ", expected_information: true}\n", "p.yaml");
    const Instance instance = planning_instance(s);
    EXPECT_EQ(to_json(parse_scenario(to_json(s), "resolved.json")), to_json(s));
    // Each robot's p_D where the world detects: the planner's equals the world's at every point.
    std::mt19937_64 rng(3);
    for (int i = 0; i < 3; ++i) {
      const SensingRegion region = sensing_region(instance, i);
      EXPECT_FALSE(region.detection.certain()) << shared << i;
      for (int k = 0; k < 200; ++k) {
        const Pose pose{test::uniform(rng, 0, 20), test::uniform(rng, 0, 20), test::uniform(rng, -3, 3)};
        const Eigen::Vector2d point(test::uniform(rng, 0, 20), test::uniform(rng, 0, 20));
        EXPECT_EQ(region.detection.at(pose, region, point), s.world.detection.at(pose, sensing_region(s, i), point))
            << shared << "robot " << i;
      }
    }
    EXPECT_NO_THROW(validate(instance));
    // Without it, the planner plans as if every target in a region were detected.
    const Scenario plain = parse_scenario(world + shared + robots + rest + "}\n", "p.yaml");
    for (int i = 0; i < 3; ++i) EXPECT_TRUE(sensing_region(planning_instance(plain), i).detection.certain());
    EXPECT_EQ(to_json(plain).find("expected_information"), std::string::npos) << "absent: false, not written";
  }
  const std::string bad = error_of("world: {detection_probability: 1.5}\n" + robots + rest + ", expected_information: true}\n");
  EXPECT_NE(bad.find("world.detection_probability: must be in (0, 1]"), std::string::npos) << bad;
}

}  // namespace
}  // namespace mrtt

namespace mrtt {
namespace {

TEST(ScenarioDetections, BadDetectionSettingsNameTheirFileLineAndField) {
  const auto with = [](const std::string& extra) {
    return std::string("world: {width: 20, height: 20") + extra + "}\nrobots:\n  - {pose: [1, 2, 0.5]}\ntargets:\n"
           "  - {motion: random_walk, position: [5, 5]}\ntracker: {association: gnn}\n";
  };
  EXPECT_NE(error_of(with(", detection_probability: 1.5")).find("test.yaml:1: world.detection_probability"), std::string::npos);
  EXPECT_NE(error_of(with(", detection_probability: 0")).find("world.detection_probability"), std::string::npos);
  EXPECT_NE(error_of(with(", clutter_rate: -1")).find("test.yaml:1: world.clutter_rate"), std::string::npos);
  const std::string confirm = error_of(std::string(kMinimal) + "tracker: {association: gnn, confirm: [3, 2]}\n");
  EXPECT_NE(confirm.find("test.yaml:5: tracker.confirm"), std::string::npos) << confirm;
  const std::string death = error_of(
      "robots:\n  - {pose: [1, 2, 0.5]}\ntargets:\n  - {motion: random_walk, position: [5, 5], birth: 3, death: 2}\n"
      "tracker: {association: gnn}\n");
  EXPECT_NE(death.find("test.yaml:4: targets[0].death"), std::string::npos) << death;
  const std::string known = error_of(
      "robots:\n  - {pose: [1, 2, 0.5]}\ntargets:\n  - {motion: random_walk, position: [5, 5], birth: 3}\n");
  EXPECT_NE(known.find("tracker.association"), std::string::npos) << known;
  EXPECT_NE(error_of(std::string(kMinimal) + "tracker: {association: labels}\n").find("association"), std::string::npos);
}

}  // namespace
}  // namespace mrtt
