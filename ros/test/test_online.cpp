// The planner node's state and the robot node's rounds without ROS, and the ROS planner path
// against the simulator.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/tracker.hpp"
#include "online/scan_queue.hpp"
#include "online/team_claims.hpp"
#include "online/team_planner.hpp"
#include "online/radio_inbox.hpp"
#include "online/robot_rounds.hpp"
#include "online/scan_rounds.hpp"
#include "mrtt/tracking/planning_envelope.hpp"
#include "mrtt/tracking/robot_scan_agent.hpp"
#include "mrtt/sim/radio_plan.hpp"

namespace mrtt::online {
namespace {

Scenario shipped(const char* name) { return parse_scenario(*builtin_scenario(name), name); }

/// Shipped scenario `name` with a lossless all-to-all radio, its first `steps` steps, planned by
/// `algorithm`.
Scenario all_to_all(const char* name, int steps, Algorithm algorithm = Algorithm::gather) {
  Scenario scenario = shipped(name);
  scenario.fleet.communication = ScenarioCommunication{};
  scenario.steps = steps;
  scenario.tracker.algorithm = algorithm;
  return scenario;
}

TargetObservation range_of(const World& world, int robot, int target, double stamp) {
  const Pose pose = world.robots()[static_cast<std::size_t>(robot)];
  Measurement range(1);
  range << (world.targets()[static_cast<std::size_t>(target)] - Eigen::Vector2d(pose.x, pose.y)).norm();
  return {.stamp = stamp, .target = target, .robot = robot, .observation = {SensorKind::range, pose, range}};
}

TEST(RobotRoster, RobotsAreUpWhileTheirPosesAreFresh) {
  RobotRoster roster(3, 1.0);
  EXPECT_TRUE(roster.up_robots(0.0).empty());
  EXPECT_TRUE(roster.report(0, {1, 2, 0}, 10.0));
  EXPECT_TRUE(roster.report(2, {3, 4, 0}, 10.5));
  EXPECT_EQ(roster.up_robots(11.0), (std::vector<int>{0, 2}));
  EXPECT_EQ(roster.up_robots(11.2), (std::vector<int>{2}));
  EXPECT_TRUE(roster.report(0, {1, 2, 0}, 11.3));  // rejoins
  EXPECT_EQ(roster.up_robots(11.4), (std::vector<int>{0, 2}));
  EXPECT_FALSE(roster.report(0, {std::nan(""), 0, 0}, 12.0));
  EXPECT_FALSE(roster.report(3, {0, 0, 0}, 12.0));
  EXPECT_DOUBLE_EQ(roster.pose(0)->x, 1.0);
}

TEST(TeamPlanner, DropsMalformedAndOutOfOrderMeasurements) {
  const Scenario scenario = shipped("paper-limited");
  TeamPlanner planner(scenario, 1.0, std::nullopt);
  const World world(scenario);
  EXPECT_FALSE(planner.has_priors());
  EXPECT_THROW(planner.plan(0.0), InvalidInput) << "no bank without the priors";
  std::vector<Estimate> priors = world.initial_estimates();
  priors.pop_back();
  EXPECT_THROW(planner.set_priors(priors), InvalidInput) << "one per target";
  priors = world.initial_estimates();
  priors[1].covariance(0, 1) = 5.0;
  EXPECT_THROW(planner.set_priors(priors), InvalidInput) << "not symmetric";
  planner.set_priors(world.initial_estimates());
  EXPECT_TRUE(planner.has_priors());
  EXPECT_EQ(planner.receive(range_of(world, 0, 0, 0.0)), FuseResult::out_of_order);  // clock not started
  planner.plan(0.0);
  EXPECT_EQ(planner.receive(range_of(world, 0, 0, 1.0)), FuseResult::fused);
  EXPECT_EQ(planner.receive(range_of(world, 1, 0, 1.0)), FuseResult::fused);  // same stamp: one stacked update
  EXPECT_EQ(planner.receive(range_of(world, 0, 1, 0.5)), FuseResult::fused);
  planner.plan(1.0);
  EXPECT_DOUBLE_EQ(planner.targets()->time(0), 1.0);
  EXPECT_DOUBLE_EQ(planner.targets()->time(1), 0.5);  // every target keeps its own time
  EXPECT_DOUBLE_EQ(planner.targets()->time(2), 0.0);
  EXPECT_EQ(planner.receive(range_of(world, 0, 0, 0.5)), FuseResult::out_of_order);

  TargetObservation bad = range_of(world, 0, 2, 2.0);
  bad.observation.value(0) = std::numeric_limits<double>::infinity();
  EXPECT_EQ(planner.receive(bad), FuseResult::malformed);
  bad = range_of(world, 0, 3, 2.0);  // no target 3
  EXPECT_EQ(planner.receive(bad), FuseResult::malformed);
  bad = range_of(world, 0, 2, 2.0);
  bad.observation.sensor = SensorKind::range_bearing;  // one value for two rows
  EXPECT_EQ(planner.receive(bad), FuseResult::malformed);
  bad = range_of(world, 0, 2, 2.0);
  bad.observation.pose.theta = std::nan("");
  EXPECT_EQ(planner.receive(bad), FuseResult::malformed);
}

TEST(TeamPlanner, PlansOnlyForRobotsUpAndGivesTheRestTheIdlePolicy) {
  const Scenario scenario = shipped("paper-limited");
  TeamPlanner planner(scenario, 1.0, std::nullopt);
  planner.set_priors(initial_estimates(scenario));
  const World world(scenario);
  for (int i = 0; i < 6; ++i) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], 0.0);

  const TeamPlan all = planner.plan(0.5);
  EXPECT_EQ(all.assignment.teams.size(), 3U);
  EXPECT_TRUE(all.failed_robots.empty());
  for (const TeamAssignment& team : all.assignment.teams) EXPECT_EQ(team.robots.size(), 2U);

  for (int i = 0; i < 6; ++i)
    if (i != 4) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], 1.0);
  const TeamPlan five = planner.plan(1.5);
  EXPECT_EQ(five.failed_robots, std::vector<int>{4});
  EXPECT_EQ(five.assignment.teams.size(), 2U);
  EXPECT_EQ(five.assignment.uncovered_targets.size(), 1U);
  for (const TeamAssignment& team : five.assignment.teams)
    for (int robot : team.robots) EXPECT_NE(robot, 4);
  EXPECT_EQ(five.commands[4].v, 0.0);  // down: stays
  EXPECT_EQ(five.commands[4].omega, 0.0);
  ASSERT_EQ(five.assignment.idle_robots.size(), 1U);

  // The idle robot takes the idle policy (PlannerAndWorld checks it is the simulator's): it moves.
  const Action idle = five.commands[static_cast<std::size_t>(five.assignment.idle_robots[0])];
  EXPECT_TRUE(idle.v != 0.0 || idle.omega != 0.0);
}

TEST(TeamPlanner, NoTeamWhenTooFewRobotsAreUp) {
  TeamPlanner planner(shipped("paper-limited"), 1.0, std::nullopt);
  planner.set_priors(initial_estimates(shipped("paper-limited")));
  planner.roster().report(0, {1, 1, 0}, 0.0);
  const TeamPlan plan = planner.plan(0.1);
  EXPECT_TRUE(plan.assignment.teams.empty());
  EXPECT_EQ(plan.assignment.idle_robots, std::vector<int>{0});
  EXPECT_EQ(plan.assignment.uncovered_targets.size(), 3U);
}

TEST(TeamPlanner, OptimalStopsAtTheTimeLimit) {
  Scenario scenario = shipped("large");  // 50 robots in pairs over 25 targets: CBC needs far longer than 1 µs
  scenario.tracker.algorithm = Algorithm::optimal;
  TeamPlanner planner(scenario, 1.0, 1e-6);
  planner.set_priors(initial_estimates(scenario));
  const World world(scenario);
  for (int i = 0; i < 50; ++i) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], 0.0);
  const TeamPlan plan = planner.plan(0.0);
  EXPECT_EQ(plan.assignment.status, AssignmentStatus::time_limited);
  EXPECT_EQ(plan.assignment.teams.size(), 25U);  // still a whole assignment: the best found
}

// The ROS planner path (odometry into the roster, measurements received one at a time, one plan
// per tick) and the simulator, fed the same world, plan the same teams and actions and hold the
// same estimates, bit for bit, step after step; failures included.
void expect_same_as_simulator(const char* name) {
  SCOPED_TRACE(name);
  const Scenario scenario = shipped(name);
  Simulator simulator(scenario);
  TeamPlanner planner(scenario, 0.25 * scenario.dt, std::nullopt);
  planner.set_priors(initial_estimates(scenario));
  World world(scenario);
  const Instance fleet = planning_instance(scenario);
  const auto robots = static_cast<int>(scenario.fleet.robots.size());
  for (int k = 1; k <= 80; ++k) {
    const double now = world.time();
    for (int i = 0; i < robots; ++i)  // a robot down for the step to come sends no odometry
      if (!is_down(scenario, i, k)) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], now);
    const TeamPlan plan = planner.plan(now);
    if (k > 1)
      for (int j = 0; j < planner.targets()->size(); ++j) {
        const Estimate ros = planner.targets()->predicted(j, now);
        const Estimate& sim = simulator.current().targets[static_cast<std::size_t>(j)].estimate;
        ASSERT_EQ(ros.mean, sim.mean) << "step " << k - 1 << ", target " << j;
        ASSERT_EQ(ros.covariance, sim.covariance) << "step " << k - 1 << ", target " << j;
      }

    const StepRecord& record = simulator.step();
    for (const TargetRecord& target : record.targets) {
      const auto j = static_cast<int>(&target - record.targets.data());
      const auto team = std::find_if(plan.assignment.teams.begin(), plan.assignment.teams.end(),
                                     [&](const TeamAssignment& t) { return t.target == j; });
      ASSERT_EQ(team == plan.assignment.teams.end() ? std::vector<int>{} : team->robots, target.robots)
          << "step " << k << ", target " << j;
    }
    for (int i = 0; i < robots; ++i) {
      const RobotRecord& robot = record.robots[static_cast<std::size_t>(i)];
      const Action executed = robot.action < 0 ? Action{} : robot_actions(fleet, i)[static_cast<std::size_t>(robot.action)];
      ASSERT_EQ(plan.commands[static_cast<std::size_t>(i)].v, executed.v) << "step " << k << ", robot " << i;
      ASSERT_EQ(plan.commands[static_cast<std::size_t>(i)].omega, executed.omega) << "step " << k << ", robot " << i;
    }

    world.advance(plan.commands);
    for (const TargetObservation& measurement : world.observe(plan.assignment.teams))
      ASSERT_EQ(planner.receive(measurement), FuseResult::fused);
  }
}

TEST(PlannerAndWorld, PlanAndTrackAsTheSimulatorDoes) {
  expect_same_as_simulator("paper-limited");
  expect_same_as_simulator("failures");
  expect_same_as_simulator("mixed-sensors");
  expect_same_as_simulator("cameras");  // sensing limits: measured only inside the regions
}

// The ROS planner path with detections (scans received one robot at a time, in reverse robot
// order, fused at the next tick; plan_tracks over the tracks) and the simulator, fed the same
// world, hold the same tracks (ids, status, estimates) and command the same actions, bit for bit.
void expect_same_tracks_as_simulator(const char* name, int steps) {
  SCOPED_TRACE(name);
  const Scenario scenario = shipped(name);
  Simulator simulator(scenario);
  TeamPlanner planner(scenario, 0.25 * scenario.dt, std::nullopt);
  planner.set_priors(initial_estimates(scenario));
  World world(scenario);
  const Instance fleet = planning_instance(scenario);
  const auto robots = static_cast<int>(scenario.fleet.robots.size());
  int received = 0, last = 0;  // scans; of the last step, which no plan fuses
  for (int k = 1; k <= steps; ++k) {
    const double now = world.time();
    for (int i = 0; i < robots; ++i)
      if (!is_down(scenario, i, k)) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], now);
    const TeamPlan plan = planner.plan(now);
    ASSERT_EQ(plan.fused.size(), k > 1 ? 1U : 0U) << "step " << k;
    const std::vector<TrackRecord>& sim = simulator.current().detection->tracks;
    const std::vector<Track>& ros = planner.tracker()->tracks();
    ASSERT_LE(ros.size(), sim.size()) << "step " << k - 1;  // the simulator's lists the deleted after the live
    for (std::size_t t = 0; t < ros.size(); ++t) {
      ASSERT_EQ(ros[t].id, sim[t].track.id) << "step " << k - 1;
      ASSERT_EQ(ros[t].status, sim[t].track.status) << "step " << k - 1 << ", track " << ros[t].id;
      ASSERT_EQ(ros[t].estimate.mean, sim[t].track.estimate.mean) << "step " << k - 1 << ", track " << ros[t].id;
      ASSERT_EQ(ros[t].estimate.covariance, sim[t].track.estimate.covariance) << "step " << k - 1 << ", track " << ros[t].id;
    }
    ASSERT_TRUE(ros.size() == sim.size() || sim[ros.size()].track.status == TrackStatus::deleted) << "step " << k - 1;

    const StepRecord& record = simulator.step();
    for (int i = 0; i < robots; ++i) {
      const RobotRecord& robot = record.robots[static_cast<std::size_t>(i)];
      const Action executed = robot.action < 0 ? Action{} : robot_actions(fleet, i)[static_cast<std::size_t>(robot.action)];
      ASSERT_EQ(plan.commands[static_cast<std::size_t>(i)].v, executed.v) << "step " << k << ", robot " << i;
      ASSERT_EQ(plan.commands[static_cast<std::size_t>(i)].omega, executed.omega) << "step " << k << ", robot " << i;
    }

    world.advance(plan.commands);
    std::vector<Scan> scans = world.detect({}).scans;  // measure: region: every robot up scans its region
    for (auto scan = scans.rbegin(); scan != scans.rend(); ++scan)
      ASSERT_EQ(planner.receive(world.time(), *scan), ScanResult::kept);
    last = static_cast<int>(scans.size());
    received += last;
  }
  EXPECT_EQ(planner.scan_counts().late, 0);
  EXPECT_EQ(planner.scan_counts().steps, steps - 1);
  EXPECT_EQ(planner.scan_counts().scans, received - last);
}

TEST(PlannerAndWorld, TrackDetectionsAsTheSimulatorDoes) {
  expect_same_tracks_as_simulator("clutter", 60);
  expect_same_tracks_as_simulator("births", 60);
}

Scan scan_of(int robot, std::vector<double> ranges) {
  Scan scan{.robot = robot, .pose = {2.0 * robot, 0.0, 0.0}, .sensor = SensorKind::range, .region = {}, .detections = {}};
  for (const double r : ranges) scan.detections.push_back(Detection::Constant(1, r));
  return scan;
}

TEST(ScanQueue, AStepIsReadyWhenEveryRobotUpReportedOrOnceOverdue) {
  ScanQueue queue(0.5);
  queue.start_at(10.0);
  EXPECT_EQ(queue.receive(10.52, scan_of(2, {3.0})), ScanResult::kept);  // stamps a little apart: one step
  EXPECT_EQ(queue.receive(10.49, scan_of(0, {1.0, 2.0})), ScanResult::kept);
  EXPECT_EQ(queue.receive(10.5, scan_of(0, {4.0})), ScanResult::duplicate);
  const std::vector<int> up{0, 1, 2};
  EXPECT_TRUE(queue.take_ready(up, 10.6).empty()) << "robot 1 has not reported";
  EXPECT_EQ(queue.receive(11.0, scan_of(0, {})), ScanResult::kept);
  EXPECT_EQ(queue.receive(11.0, scan_of(1, {})), ScanResult::kept);
  EXPECT_EQ(queue.receive(11.0, scan_of(2, {})), ScanResult::kept);
  // The next step is complete: it is fused, and the one before it with it, in stamp order.
  const std::vector<ScanStep> ready = queue.take_ready(up, 11.1);
  ASSERT_EQ(ready.size(), 2U);
  EXPECT_DOUBLE_EQ(ready[0].stamp, 10.52);  // the latest of the step's stamps
  ASSERT_EQ(ready[0].scans.size(), 2U);
  EXPECT_EQ(ready[0].scans[0].robot, 0);  // by robot, whatever the order of arrival
  EXPECT_EQ(ready[0].scans[1].robot, 2);
  EXPECT_EQ(ready[1].scans.size(), 3U);
  // Robot 1's scan of the first step comes after it was fused: late, dropped and counted.
  EXPECT_EQ(queue.receive(10.5, scan_of(1, {5.0})), ScanResult::late);
  EXPECT_EQ(queue.late(), 1);
  // A step that never completes is fused dt after its stamp.
  EXPECT_EQ(queue.receive(11.5, scan_of(0, {1.0})), ScanResult::kept);
  EXPECT_TRUE(queue.take_ready(up, 11.99).empty());
  EXPECT_EQ(queue.take_ready(up, 12.0).size(), 1U);
  // The tracker's start drops what came before it.
  ScanQueue early(0.5);
  EXPECT_EQ(early.receive(1.0, scan_of(0, {1.0})), ScanResult::kept);
  EXPECT_EQ(early.receive(1.5, scan_of(0, {1.0})), ScanResult::kept);
  early.start_at(1.0);
  EXPECT_EQ(early.late(), 1);
  EXPECT_EQ(early.take_ready(std::vector<int>{0}, 1.5).size(), 1U);
  EXPECT_THROW(ScanQueue(0.0), InvalidInput);
}

void expect_same_tracks(const std::vector<Track>& ros, const std::vector<Track>& library) {
  ASSERT_EQ(ros.size(), library.size());
  for (std::size_t t = 0; t < ros.size(); ++t) {
    EXPECT_EQ(ros[t].id, library[t].id);
    EXPECT_EQ(ros[t].status, library[t].status);
    EXPECT_EQ(ros[t].estimate.mean, library[t].estimate.mean) << "track " << ros[t].id;
    EXPECT_EQ(ros[t].estimate.covariance, library[t].estimate.covariance) << "track " << ros[t].id;
  }
}

// In sequence the planner's tracker is the library's Tracker stepped on the same scans; a scan of
// a step fused already is dropped and counted, and the tracks stay what they were.
TEST(TeamPlanner, FusesScansInSequenceAndDropsALateOne) {
  const Scenario scenario = shipped("clutter");
  TeamPlanner planner(scenario, 100.0, std::nullopt);
  planner.set_priors(initial_estimates(scenario));
  World world(scenario);
  Tracker library(association_settings(scenario), known_tracks(scenario, initial_estimates(scenario)));
  for (int i = 0; i < 8; ++i) planner.roster().report(i, world.robots()[static_cast<std::size_t>(i)], 0.0);
  planner.plan(0.0);

  world.advance({});  // step 1: every scan in time
  std::vector<Scan> scans = world.detect({}).scans;
  for (const Scan& scan : scans) ASSERT_EQ(planner.receive(world.time(), scan), ScanResult::kept);
  library.step(world.time(), scans);
  EXPECT_EQ(planner.plan(world.time()).fused.size(), 1U);
  expect_same_tracks(planner.tracker()->tracks(), library.tracks());

  world.advance({});  // step 2: robot 7's scan comes after the step was fused without it
  scans = world.detect({}).scans;
  const Scan late = scans.back();
  scans.pop_back();
  for (const Scan& scan : scans) ASSERT_EQ(planner.receive(world.time(), scan), ScanResult::kept);
  EXPECT_TRUE(planner.plan(world.time()).fused.empty()) << "robot 7 is up and has not reported";
  EXPECT_EQ(planner.plan(world.time() + scenario.dt).fused.size(), 1U) << "overdue";
  library.step(world.time(), scans);
  EXPECT_EQ(planner.receive(world.time(), late), ScanResult::late);
  expect_same_tracks(planner.tracker()->tracks(), library.tracks());
  EXPECT_EQ(planner.scan_counts().late, 1);
  EXPECT_EQ(planner.scan_counts().steps, 2);
  EXPECT_EQ(planner.scan_counts().scans, 15);

  Scan bad = late;
  bad.detections.front()(0) = std::nan("");
  EXPECT_THROW(planner.receive(world.time() + scenario.dt, bad), InvalidInput);
  bad.robot = 8;
  EXPECT_THROW(planner.receive(world.time() + scenario.dt, bad), InvalidInput);
}

TEST(TeamPlanner, RefusesDetectionsTheNodesDoNotCarry) {
  Scenario aimed = shipped("clutter");
  aimed.fleet.measure = Measure::team;  // a scan would need the track its sensor is pointed at
  EXPECT_THROW(TeamPlanner(aimed, 1.0, std::nullopt), InvalidInput);
  EXPECT_THROW(require_supported_detections(aimed), InvalidInput);
  Scenario known = aimed;
  known.tracker.association.reset();  // labelled measurements: any measure
  EXPECT_NO_THROW(require_supported_detections(known));
  EXPECT_NO_THROW(require_supported_detections(shipped("clutter")));
  const Scenario decentralized = all_to_all("clutter", 1);  // the robot nodes track its detections
  EXPECT_NO_THROW(require_supported_detections(decentralized));
  try {
    TeamPlanner(decentralized, 1.0, std::nullopt);
    ADD_FAILURE() << "the planner node took detections with a communication section";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()).rfind("communication", 0), 0u) << error.what();
  }
}

TEST(TeamClaims, FormedTeamsMeasureFirstAndStaleClaimsNotAtAll) {
  TeamClaims claims(4, 2, 1.0);
  claims.claim(3, 1, {}, false, 0.0);           // undecided on target 1
  claims.claim(0, 0, {0, 1}, true, 0.0);        // robots 0 and 1 agree on target 0
  claims.claim(1, 0, {0, 1}, true, 0.5);
  claims.claim(2, 5, {2}, true, 0.5);           // no target 5: no claim
  std::vector<TeamAssignment> teams = claims.measuring(0.9);
  ASSERT_EQ(teams.size(), 2U);
  EXPECT_EQ(teams[0].target, 0) << "the formed team first";
  EXPECT_EQ(teams[0].robots, (std::vector<int>{0, 1}));
  EXPECT_EQ(teams[1].target, 1);
  EXPECT_EQ(teams[1].robots, std::vector<int>{3});
  teams = claims.measuring(1.2);  // robots 0 and 3 fell silent
  ASSERT_EQ(teams.size(), 1U);
  EXPECT_EQ(teams[0].robots, std::vector<int>{1});
}

TEST(RadioInbox, DeliversEachPacketInItsRoundOrLaterAndDropsStaleOnes) {
  RadioInbox inbox;
  const auto packet = [](std::int64_t step, RadioTraffic traffic, int round, int sender) {
    return RadioPacket{{step, traffic, round}, sender, {static_cast<std::uint8_t>(sender)}};
  };
  using Arrival = RadioInbox::Arrival;
  EXPECT_TRUE(inbox.enter({7, RadioTraffic::measurements, 1}).empty());
  EXPECT_EQ(inbox.arrive(packet(7, RadioTraffic::measurements, 1, 0)), Arrival::now);
  EXPECT_EQ(inbox.arrive(packet(7, RadioTraffic::planning, 1, 1)), Arrival::held) << "planning comes after the exchange";
  EXPECT_EQ(inbox.arrive(packet(7, RadioTraffic::planning, 2, 2)), Arrival::held);
  EXPECT_EQ(inbox.arrive(packet(7, RadioTraffic::planning, 3, 3)), Arrival::held);
  EXPECT_EQ(inbox.arrive(packet(8, RadioTraffic::measurements, 1, 4)), Arrival::held) << "the next step";
  EXPECT_EQ(inbox.arrive(packet(6, RadioTraffic::planning, 9, 5)), Arrival::stale) << "the last step";
  // Entering planning round 2 at once (this robot's clock jumped a round) hands over rounds 1 and 2.
  const std::vector<RadioPacket> first = inbox.enter({7, RadioTraffic::planning, 2});
  ASSERT_EQ(first.size(), 2u);
  EXPECT_EQ(first[0].sender, 1);
  EXPECT_EQ(first[1].sender, 2);
  EXPECT_EQ(inbox.arrive(packet(7, RadioTraffic::planning, 1, 6)), Arrival::late) << "still this phase: delivered";
  EXPECT_EQ(inbox.arrive(packet(7, RadioTraffic::measurements, 1, 7)), Arrival::stale) << "the exchange is over";
  EXPECT_EQ(inbox.take_late(), 3);
  EXPECT_EQ(inbox.take_late(), 0);
  // The next step: what was held for this one's later rounds is stale.
  const std::vector<RadioPacket> next = inbox.enter({8, RadioTraffic::measurements, 1});
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].sender, 4);
  EXPECT_EQ(inbox.take_late(), 1) << "planning round 3 of step 7 was never entered";
}

/// What a robot's rounds asked of its node, in order.
template <class Rounds>
struct RecordingSink final : PacedRounds::Sink {
  std::vector<std::string> events{};
  std::vector<RadioPacket> sent{};  ///< since the test last took them
  std::vector<RobotCommand> commands{};
  std::vector<StepDiagnostics> finished{};
  const Rounds* rounds = nullptr;
  void began() override { events.push_back("began"); }
  void broadcast(const RadioPacket& packet) override { sent.push_back(packet); }
  void act() override { events.push_back("act"), commands.push_back(rounds->agent()->command()); }
  void finish(const StepDiagnostics& diagnostics) override { events.push_back("finish"), finished.push_back(diagnostics); }
  void refused(int, const std::string& why) override { events.push_back("refused: " + why); }
};

/// The shipped decentralized scenario cut to its first `robots` robots, all hearing each other.
Scenario small_decentralized(int robots) {
  Scenario scenario = shipped("decentralized");
  scenario.fleet.robots.resize(static_cast<std::size_t>(robots));
  scenario.world.failures.clear();
  scenario.fleet.communication->partitions.clear();
  scenario.fleet.communication->radio.comm_range = std::numeric_limits<double>::infinity();
  scenario.fleet.communication->radio.drop_probability = 0.0;
  return scenario;
}

TEST(RobotRounds, OverALosslessRadioTheRobotsActOnWhatTheSimulatorsPlannerPlans) {
  const Scenario scenario = small_decentralized(4);
  const RoundTiming timing{.round_period = 0.01, .step_deadline = 0.4, .exchange_rounds = 1};
  const RobotAgentSettings settings{.algorithm = scenario.tracker.algorithm};
  const int N = static_cast<int>(scenario.fleet.robots.size());
  std::vector<RecordingSink<RobotRounds>> sinks(static_cast<std::size_t>(N));
  std::vector<std::unique_ptr<RobotRounds>> robots;
  for (int i = 0; i < N; ++i) {
    robots.push_back(std::make_unique<RobotRounds>(scenario, i, settings, timing, sinks[static_cast<std::size_t>(i)]));
    robots.back()->set_priors(initial_estimates(scenario));
    sinks[static_cast<std::size_t>(i)].rounds = robots.back().get();
  }
  // Step 2: odometry arrives 3 ms late; every tick the broadcasts reach every other robot.
  std::vector<std::optional<double>> acted_at(static_cast<std::size_t>(N));
  const double stamp = 2 * scenario.dt;
  for (int i = 0; i < N; ++i) robots[static_cast<std::size_t>(i)]->odometry(stamp, scenario.fleet.robots[static_cast<std::size_t>(i)].pose, stamp + 0.003);
  for (double now = stamp + 0.003; now < stamp + 0.003 + timing.step_deadline + 0.02; now += timing.round_period / 4) {
    std::vector<RadioPacket> air;
    for (RecordingSink<RobotRounds>& sink : sinks) air.insert(air.end(), sink.sent.begin(), sink.sent.end()), sink.sent.clear();
    for (const RadioPacket& packet : air)
      for (auto& robot : robots) robot->arrive(packet);
    for (int i = 0; i < N; ++i) {
      robots[static_cast<std::size_t>(i)]->tick(now);
      if (sinks[static_cast<std::size_t>(i)].commands.size() == 1 && !acted_at[static_cast<std::size_t>(i)])
        acted_at[static_cast<std::size_t>(i)] = now - stamp;
    }
  }
  // What the simulator's decentralized step plans on the same beliefs (the priors, predicted a step).
  const Planner planner(planning_instance(scenario), {.algorithm = scenario.tracker.algorithm});
  std::vector<std::optional<Pose>> poses;
  for (const RobotSpec& robot : scenario.fleet.robots) poses.emplace_back(robot.pose);
  TargetBank bank(tracker_models(scenario), initial_estimates(scenario), scenario.fleet.sensor_noise, scenario.dt, stamp);
  bank.predict_to(stamp + scenario.dt);
  const std::vector<std::vector<Estimate>> beliefs(static_cast<std::size_t>(N), bank.estimates());
  const Plan plan = plan_over_radio(planner, 1, poses, beliefs, scenario.fleet.communication->radio).plan;
  for (int i = 0; i < N; ++i) {
    const RecordingSink<RobotRounds>& sink = sinks[static_cast<std::size_t>(i)];
    SCOPED_TRACE("robot " + std::to_string(i));
    EXPECT_EQ(sink.events, (std::vector<std::string>{"began", "act", "finish"})) << "acts once, then finishes at the deadline";
    ASSERT_EQ(sink.commands.size(), 1u);
    ASSERT_TRUE(acted_at[static_cast<std::size_t>(i)]);
    EXPECT_LT(*acted_at[static_cast<std::size_t>(i)], timing.step_deadline) << "acted once decided, before the deadline";
    EXPECT_EQ(sink.commands[0].status, plan.robots[static_cast<std::size_t>(i)].status);
    EXPECT_EQ(sink.commands[0].action, plan.robots[static_cast<std::size_t>(i)].action);
    EXPECT_EQ(sink.commands[0].target, plan.robots[static_cast<std::size_t>(i)].target);
    ASSERT_EQ(sink.finished.size(), 1u);
    const StepDiagnostics& d = sink.finished[0];
    EXPECT_TRUE(d.decided);
    EXPECT_EQ(d.exchange_rounds, 1);
    EXPECT_GT(d.planning_rounds, 0);
    EXPECT_GT(d.bytes_sent, 0u);
    EXPECT_EQ(d.late_messages, 0);
    for (int j = 0; j < N; ++j) EXPECT_EQ(d.heard_planning[static_cast<std::size_t>(j)] > 0, j != i) << "heard robot " << j;
  }
}

TEST(RobotRounds, ActsAtTheDeadlineUndecidedAndFinishesAStepALaterOneCutsShort) {
  const Scenario scenario = small_decentralized(4);
  const RoundTiming timing{.round_period = 0.01, .step_deadline = 0.035, .exchange_rounds = 1};
  RecordingSink<RobotRounds> sink;
  RobotRounds rounds(scenario, 0, {.algorithm = scenario.tracker.algorithm}, timing, sink);
  sink.rounds = &rounds;
  EXPECT_THROW(RobotRounds(scenario, 0, {}, {.exchange_rounds = 0}, sink), InvalidInput);
  rounds.odometry(0.0, scenario.fleet.robots[0].pose, 0.0);
  EXPECT_TRUE(sink.events.empty()) << "no step before the priors";
  EXPECT_THROW(rounds.set_priors({}), InvalidInput);
  rounds.set_priors(initial_estimates(scenario));
  rounds.odometry(0.0, scenario.fleet.robots[0].pose, 0.0);
  rounds.tick(0.02);
  EXPECT_EQ(sink.events, (std::vector<std::string>{"began"})) << "alone, a team of 2 cannot be decided in 3 rounds";
  rounds.tick(0.036);  // the deadline: the idle policy on its own estimates
  EXPECT_EQ(sink.events, (std::vector<std::string>{"began", "act", "finish"}));
  ASSERT_EQ(sink.finished.size(), 1u);
  EXPECT_FALSE(sink.finished[0].decided);
  EXPECT_EQ(sink.commands[0].status, RobotStatus::idle);
  EXPECT_GE(sink.commands[0].action, 0);
  rounds.tick(0.05);
  EXPECT_EQ(sink.events.size(), 3u) << "nothing between two steps";
  // The next step's odometry before its deadline, then the one after: the second cuts the first short.
  rounds.odometry(scenario.dt, scenario.fleet.robots[0].pose, scenario.dt);
  rounds.odometry(scenario.dt, scenario.fleet.robots[0].pose, scenario.dt + 0.001);  // the same step again: ignored
  rounds.odometry(2 * scenario.dt, scenario.fleet.robots[0].pose, 2 * scenario.dt);
  EXPECT_EQ(sink.events, (std::vector<std::string>{"began", "act", "finish", "began", "act", "finish", "began"}));
  EXPECT_EQ(rounds.step(), 2);
  // A neighbour's garbled broadcast of the current round is refused, named, and the rounds go on.
  rounds.arrive({{2, RadioTraffic::measurements, 1}, 3, {1, 2, 3}});
  ASSERT_EQ(sink.events.size(), 8u);
  EXPECT_EQ(sink.events.back().rfind("refused: ", 0), 0u) << sink.events.back();
}

/// Per step and robot: its command and its tracks after the step's scans.
struct ScanStepOutcome {
  std::vector<std::vector<RobotCommand>> commands{};
  std::vector<std::vector<std::vector<Track>>> tracks{};
  std::vector<StepDiagnostics> diagnostics{};  ///< paced robots only, step after step
};

/// What the robots' agents do in lockstep rounds (tests/test_robot_scan_agent.cpp's oracle of
/// the simulator), step `stamp` ordered as ScanRounds orders it: the scans of `stamp` exchanged
/// until no robot has news and tracked, then each phase's rounds until every robot decided.
void lockstep_scan_step(std::vector<RobotScanAgent>& agents, const std::vector<Scan>& scans, double stamp, double dt) {
  const auto rounds = [&](auto outbox, auto receive, auto done) {
    for (int round = 0; round < 1000; ++round) {
      std::vector<std::optional<std::vector<std::uint8_t>>> sent;
      for (RobotScanAgent& agent : agents) sent.push_back(outbox(agent));
      if (done(sent)) return;
      for (RobotScanAgent& receiver : agents)
        for (const auto& bytes : sent)
          if (bytes) receive(receiver, *bytes);
    }
    ADD_FAILURE() << "the lockstep rounds did not end";
  };
  const auto all_decided = [&](const auto&) { return std::ranges::all_of(agents, [](const RobotScanAgent& a) { return a.decided(); }); };
  const auto plan = [&] {
    rounds([](RobotScanAgent& a) { return a.planning_outbox(); }, [](RobotScanAgent& a, const auto& b) { (void)a.receive_planning(b); },
           all_decided);
  };
  for (RobotScanAgent& agent : agents) agent.begin_exchange(stamp, scans[static_cast<std::size_t>(agent.robot())]);
  rounds([](RobotScanAgent& a) { return a.exchange_outbox(); }, [](RobotScanAgent& a, const auto& b) { a.receive_exchange(b); },
         [](const auto& sent) { return std::ranges::none_of(sent, [](const auto& s) { return s.has_value(); }); });
  for (RobotScanAgent& agent : agents) {
    agent.track();
    agent.begin_planning(scans[static_cast<std::size_t>(agent.robot())].pose, stamp + dt);
  }
  plan();
  for (RobotScanAgent& agent : agents) (void)agent.begin_second_phase();
  plan();
}

/// Runs `scenario`'s world for its steps, the robots' commands moving it, either with lockstep
/// agents or with one ScanRounds per robot in simulated time, every broadcast reaching every
/// other robot on the next tick. With `intruder`, robot 0 also gets at step 2 a broadcast of
/// step 1 and a copy of robot 1's first planning broadcast under another digest.
ScanStepOutcome run_scans(const Scenario& scenario, bool paced, bool intruder = false) {
  World world(scenario);
  const int N = static_cast<int>(scenario.fleet.robots.size());
  const Instance fleet = planning_instance(scenario);
  const RobotAgentSettings settings{.algorithm = scenario.tracker.algorithm, .hops = scenario.fleet.communication->radio.hops};
  const RoundTiming timing{.round_period = 0.01, .step_deadline = 0.4, .exchange_rounds = 1};
  std::vector<RobotScanAgent> agents;
  std::vector<RecordingSink<ScanRounds>> sinks(static_cast<std::size_t>(N));
  std::vector<std::unique_ptr<ScanRounds>> robots;
  for (int i = 0; i < N; ++i) {
    if (!paced) {
      agents.emplace_back(fleet, i, Tracker(association_settings(scenario), known_tracks(scenario, world.initial_estimates())), settings);
      continue;
    }
    robots.push_back(std::make_unique<ScanRounds>(scenario, i, settings, timing, sinks[static_cast<std::size_t>(i)]));
    robots.back()->set_priors(world.initial_estimates());
    sinks[static_cast<std::size_t>(i)].rounds = robots.back().get();
  }
  ScanStepOutcome outcome;
  std::optional<RadioPacket> last_step_packet;
  for (int step = 0; step < scenario.steps; ++step) {
    const double stamp = step * scenario.dt;
    const std::vector<Scan> scans = world.detect({}).scans;
    if (!paced) lockstep_scan_step(agents, scans, stamp, scenario.dt);
    for (int i = 0; paced && i < N; ++i) robots[static_cast<std::size_t>(i)]->scanned(stamp, scans[static_cast<std::size_t>(i)], stamp + 0.003);
    if (paced && intruder && step == 2) robots[0]->arrive(*last_step_packet);
    bool forged = !(intruder && step == 2);
    for (double now = stamp + 0.003; paced && now < stamp + 0.003 + timing.step_deadline + 0.02; now += timing.round_period / 4) {
      std::vector<RadioPacket> air;
      for (RecordingSink<ScanRounds>& sink : sinks) air.insert(air.end(), sink.sent.begin(), sink.sent.end()), sink.sent.clear();
      for (const RadioPacket& packet : air) {
        for (auto& robot : robots) robot->arrive(packet);
        if (packet.sender != 0) last_step_packet = packet;
        if (forged || packet.sender != 1 || packet.round.traffic != RadioTraffic::planning) continue;
        PlanningEnvelope other = decode_envelope(packet.data);
        other.digest ^= 1;
        robots[0]->arrive({packet.round, 1, encode(other)});
        forged = true;
      }
      for (auto& robot : robots) robot->tick(now);
    }
    std::vector<Action> actions;
    outcome.commands.emplace_back();
    outcome.tracks.emplace_back();
    for (int i = 0; i < N; ++i) {
      const RobotScanAgent& agent = paced ? *robots[static_cast<std::size_t>(i)]->agent() : agents[static_cast<std::size_t>(i)];
      const RobotCommand command = agent.command();
      if (paced) {
        const RecordingSink<ScanRounds>& sink = sinks[static_cast<std::size_t>(i)];
        EXPECT_EQ(sink.commands.size(), static_cast<std::size_t>(step + 1)) << "robot " << i << " acts once a step";
        EXPECT_EQ(sink.finished.size(), static_cast<std::size_t>(step + 1)) << "robot " << i << " finishes every step";
        if (sink.commands.empty() || sink.finished.empty()) return outcome;
        EXPECT_EQ(sink.commands.back().action, command.action) << "robot " << i << " acted on its final command";
        outcome.diagnostics.push_back(sink.finished.back());
      }
      outcome.commands.back().push_back(command);
      outcome.tracks.back().push_back(agent.tracker().tracks());
      actions.push_back(robot_actions(fleet, i)[static_cast<std::size_t>(command.action)]);
    }
    world.advance(actions);
  }
  return outcome;
}

/// `phase_two`: some teams form over tentative tracks.
void expect_paced_as_lockstep(const Scenario& scenario, bool phase_two) {
  SCOPED_TRACE(scenario.name + ", " + std::string(to_string(scenario.tracker.algorithm)));
  const ScanStepOutcome lockstep = run_scans(scenario, false);
  const ScanStepOutcome paced = run_scans(scenario, true);
  ASSERT_EQ(paced.commands.size(), lockstep.commands.size());
  const int N = static_cast<int>(scenario.fleet.robots.size());
  int assigned = 0, confirmed_tracks = 0, tentative_targets = 0;
  for (std::size_t step = 0; step < lockstep.commands.size(); ++step)
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      SCOPED_TRACE("step " + std::to_string(step) + ", robot " + std::to_string(i));
      const RobotCommand& want = lockstep.commands[step][i];
      const RobotCommand& got = paced.commands[step][i];
      EXPECT_EQ(got.status, want.status);
      EXPECT_EQ(got.action, want.action);
      EXPECT_EQ(got.target, want.target);
      assigned += want.status == RobotStatus::assigned ? 1 : 0;
      if (want.status == RobotStatus::assigned)
        tentative_targets += lockstep.tracks[step][i][static_cast<std::size_t>(want.target)].status == TrackStatus::tentative ? 1 : 0;
      expect_same_tracks(paced.tracks[step][i], lockstep.tracks[step][i]);
      confirmed_tracks += static_cast<int>(std::ranges::count(lockstep.tracks[step][i], TrackStatus::confirmed, &Track::status));
      const StepDiagnostics& d = paced.diagnostics[step * static_cast<std::size_t>(N) + i];
      EXPECT_EQ(d.exchange_rounds, 1);
      EXPECT_EQ(d.late_messages, 0);
      EXPECT_EQ(d.unfused, 0);
      EXPECT_TRUE(d.decided);
      for (int j = 0; j < N; ++j) EXPECT_EQ(d.heard_exchange[static_cast<std::size_t>(j)], j == static_cast<int>(i) ? 0u : 1u) << "scan of robot " << j;
    }
  EXPECT_GT(assigned, 0) << "teams form";
  EXPECT_GT(confirmed_tracks, 0);
  EXPECT_EQ(tentative_targets > 0, phase_two) << tentative_targets << " teams formed in phase 2";
}

TEST(ScanRounds, OverALosslessRadioTheRobotsActAsTheLockstepAgentsDo) {
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
    for (const char* name : {"clutter", "births"})
      expect_paced_as_lockstep(all_to_all(name, 40, algorithm), std::string_view(name) == "births");
}

TEST(ScanRounds, DropsAndCountsALateOrForeignBroadcast) {
  const Scenario scenario = all_to_all("clutter", 4);
  const ScanStepOutcome clean = run_scans(scenario, true);
  const ScanStepOutcome intruded = run_scans(scenario, true, true);
  const int N = static_cast<int>(scenario.fleet.robots.size());
  ASSERT_EQ(intruded.diagnostics.size(), clean.diagnostics.size());
  for (std::size_t step = 0; step < clean.commands.size(); ++step)
    for (std::size_t i = 0; i < static_cast<std::size_t>(N); ++i) {
      SCOPED_TRACE("step " + std::to_string(step) + ", robot " + std::to_string(i));
      EXPECT_EQ(intruded.commands[step][i].action, clean.commands[step][i].action) << "what was dropped changed nothing";
      expect_same_tracks(intruded.tracks[step][i], clean.tracks[step][i]);
      const StepDiagnostics& got = intruded.diagnostics[step * static_cast<std::size_t>(N) + i];
      const StepDiagnostics& want = clean.diagnostics[step * static_cast<std::size_t>(N) + i];
      const int extra = step == 2 && i == 0 ? 1 : 0;
      EXPECT_EQ(got.late_messages, want.late_messages + extra) << "the last step's broadcast is stale";
      EXPECT_EQ(got.ignored_messages, want.ignored_messages + extra) << "another belief's envelope is not taken";
    }
}

TEST(ScanRounds, TheSecondPhaseBeginsHalfwayAndWhatIsNotItsOwnStepIsRefusedOrCounted) {
  EXPECT_EQ(second_phase_round({.round_period = 0.01, .step_deadline = 0.405, .exchange_rounds = 2}), 20);  // 38 planning rounds
  EXPECT_EQ(second_phase_round({.round_period = 0.01, .step_deadline = 0.025, .exchange_rounds = 1}), 2) << "at least one round of phase 1";
  Scenario known = shipped("decentralized");
  RecordingSink<ScanRounds> sink;
  EXPECT_THROW(ScanRounds(known, 0, {.algorithm = known.tracker.algorithm}, {}, sink), InvalidInput);
  const Scenario scenario = all_to_all("clutter", 1);
  ScanRounds rounds(scenario, 0, {.algorithm = scenario.tracker.algorithm}, {}, sink);
  const World world(scenario);
  Scan foreign{.robot = 1, .pose = world.robots()[1]};
  EXPECT_THROW(rounds.scanned(0.0, foreign, 0.0), InvalidInput);
  rounds.scanned(0.0, {.robot = 0, .pose = world.robots()[0]}, 0.0);
  EXPECT_TRUE(sink.events.empty()) << "no step before the priors";
  rounds.set_priors(world.initial_estimates());
  sink.rounds = &rounds;
  rounds.scanned(scenario.dt, {.robot = 0, .pose = world.robots()[0]}, scenario.dt);
  rounds.scanned(scenario.dt, {.robot = 0, .pose = world.robots()[0]}, scenario.dt + 0.001);  // its step began already
  EXPECT_EQ(sink.events, (std::vector<std::string>{"began"}));
  EXPECT_EQ(rounds.late_scans(), 1);
}

}  // namespace
}  // namespace mrtt::online
