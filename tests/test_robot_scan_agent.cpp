// One robot's agent of the decentralized loop of detections, against what the simulator does for
// all of them at once: in lockstep lossless rounds the agents hold the simulator's tracks and
// give its commands, step by step; and the planning envelope's encoding and the digest.

#include "mrtt/tracking/robot_scan_agent.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "mrtt/decentralized/communication.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/scenario.hpp"
#include "mrtt/sim/simulator.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/planning_envelope.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

using Bytes = std::vector<std::uint8_t>;
using Graph = std::vector<std::vector<int>>;

/// Rounds of the current phase, every broadcast delivered to the neighbours, until every agent
/// decided (as the simulator's rounds end); returns the rounds run.
int plan_in_rounds(std::vector<RobotScanAgent>& agents, const Graph& graph) {
  for (int round = 1; round <= 100000; ++round) {
    std::vector<std::optional<Bytes>> sent;
    for (RobotScanAgent& agent : agents) sent.push_back(agent.planning_outbox());
    if (std::ranges::all_of(agents, [](const RobotScanAgent& a) { return a.decided(); })) return round - 1;
    for (std::size_t receiver = 0; receiver < agents.size(); ++receiver)
      for (const int sender : graph[receiver])
        if (const auto& bytes = sent[static_cast<std::size_t>(sender)]) agents[receiver].receive_planning(*bytes);
  }
  ADD_FAILURE() << "the agents did not decide";
  return 0;
}


void expect_same_tracks(const std::vector<Track>& a, const std::vector<Track>& b, const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t t = 0; t < a.size(); ++t) {
    EXPECT_EQ(a[t].id, b[t].id) << where;
    EXPECT_EQ(a[t].status, b[t].status) << where;
    EXPECT_EQ(a[t].hits, b[t].hits) << where;
    EXPECT_EQ(a[t].misses, b[t].misses) << where;
    EXPECT_EQ(a[t].age, b[t].age) << where;
    EXPECT_EQ(a[t].estimate.mean, b[t].estimate.mean) << where;
    EXPECT_EQ(a[t].estimate.covariance, b[t].estimate.covariance) << where;
  }
}

struct Counts {
  int steps = 0, second_phases = 0, assigned = 0, idle = 0;
  int rounds[2] = {0, 0};  ///< lockstep planning rounds of each phase, over the steps
};

/// Runs `s` (measure: region, no robot down) with one agent per robot in lockstep rounds beside
/// its own World, and checks every step against the simulator's run of `s`: every robot's command
/// (status, action, the id of the track it planned on) and its tracks after the step, bit for bit.
Counts expect_agents_reproduce_the_simulator(const Scenario& s) {
  const SimulationResult simulated = simulate(s);
  World world(s);
  const Instance fleet = planning_instance(s);
  const ScenarioCommunication& communication = *s.fleet.communication;
  const Tracker tracker(association_settings(s), known_tracks(s, world.initial_estimates()));
  const int N = static_cast<int>(fleet.robots.size());
  std::vector<RobotScanAgent> agents;
  for (int i = 0; i < N; ++i)
    agents.emplace_back(fleet, i, tracker, RobotAgentSettings{.algorithm = s.tracker.algorithm, .hops = communication.radio.hops});
  Counts counts;
  for (int step = 1; step <= s.steps; ++step) {
    const StepRecord& record = simulated.steps[static_cast<std::size_t>(step)];
    const double end = step * s.dt;
    std::vector<std::optional<Pose>> poses(world.robots().begin(), world.robots().end());
    const Graph graph = neighbours_over(links_at(communication, poses, step), N);
    for (int i = 0; i < N; ++i) agents[static_cast<std::size_t>(i)].begin_planning(world.robots()[static_cast<std::size_t>(i)], end);
    counts.rounds[0] += plan_in_rounds(agents, graph);
    for (RobotScanAgent& agent : agents) counts.second_phases += agent.begin_second_phase() ? 1 : 0;
    counts.rounds[1] += plan_in_rounds(agents, graph);

    std::vector<Action> actions;
    for (int i = 0; i < N; ++i) {
      const RobotScanAgent& agent = agents[static_cast<std::size_t>(i)];
      const RobotCommand command = agent.command();
      const RobotRecord& expected = record.robots[static_cast<std::size_t>(i)];
      const std::string where = s.name + " " + std::string(to_string(s.tracker.algorithm)) + ", step " + std::to_string(step) +
                                ", robot " + std::to_string(i);
      EXPECT_EQ(command.status, expected.status) << where;
      EXPECT_EQ(command.action, expected.action) << where;
      const int track = command.target >= 0 ? agent.tracker().tracks()[static_cast<std::size_t>(command.target)].id : -1;
      EXPECT_EQ(track, expected.track) << where;
      (command.status == RobotStatus::assigned ? counts.assigned : counts.idle) += 1;
      actions.push_back(robot_actions(fleet, i)[static_cast<std::size_t>(command.action)]);
    }
    world.advance(actions);
    const WorldDetections detections = world.detect({});
    for (const Scan& scan : detections.scans) agents[static_cast<std::size_t>(scan.robot)].begin_exchange(end, scan);
    test::exchange_in_rounds(agents, graph);
    for (int i = 0; i < N; ++i) {
      RobotScanAgent& agent = agents[static_cast<std::size_t>(i)];
      agent.track();
      expect_same_tracks(agent.tracker().tracks(), record.detection->robot_tracks[static_cast<std::size_t>(i)],
                         s.name + ", step " + std::to_string(step) + ", robot " + std::to_string(i));
    }
    if (::testing::Test::HasFailure()) return counts;
    ++counts.steps;
  }
  return counts;
}

Scenario shipped(std::string_view name) { return parse_scenario(*builtin_scenario(name), std::string(name)); }

TEST(RobotScanAgent, AgentsInLockstepRoundsReproduceTheSimulatorStepByStep) {
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction}) {
    int second_phases = 0;
    // partition-clutter with teams of one leaves three of its six robots to the second phase,
    // across the partition too.
    for (const std::string name : {"clutter", "births", "partition-clutter", "partition-clutter n = 1"}) {
      Scenario s = shipped(name.substr(0, name.find(' ')));
      if (!s.fleet.communication) s.fleet.communication = ScenarioCommunication{};  // all-to-all, lossless
      if (name.ends_with("n = 1")) s.tracker.team_size = 1, s.name = name;
      s.tracker.algorithm = algorithm;
      const Counts counts = expect_agents_reproduce_the_simulator(s);
      ASSERT_EQ(counts.steps, s.steps) << name << ", " << to_string(algorithm);
      EXPECT_GT(counts.assigned, 0);
      second_phases += counts.second_phases;
      std::cout << name << ", " << to_string(algorithm) << ": " << counts.steps << " steps, " << counts.second_phases
                << " robot steps in phase 2, " << counts.assigned << " assigned, " << counts.idle << " idle; planning rounds per step "
                << double(counts.rounds[0]) / counts.steps << " (phase 1), " << double(counts.rounds[1]) / counts.steps << " (phase 2)\n";
    }
    EXPECT_GT(second_phases, 0) << to_string(algorithm) << ": robots plan tentative tracks";
  }
}

TEST(RobotScanAgent, RefusesOrIgnoresWhatIsNotItsStep) {
  Scenario s = shipped("clutter");
  const World world(s);
  const Instance fleet = planning_instance(s);
  const Tracker tracker(association_settings(s), known_tracks(s, world.initial_estimates()));
  const auto where = [](auto call) { return test::where_refused(call); };
  EXPECT_EQ(where([&] { RobotScanAgent(fleet, 8, tracker); }), "robot");
  EXPECT_EQ(where([&] { RobotScanAgent(fleet, 0, tracker, {.algorithm = Algorithm::greedy}); }), "algorithm");
  EXPECT_EQ(where([&] { RobotScanAgent(fleet, 0, tracker, {.hops = 0}); }), "hops");
  EXPECT_EQ(where([&] { RobotScanAgent(fleet, 0, tracker, {.drop_probability = std::numeric_limits<double>::quiet_NaN()}); }),
            "drop_probability");

  std::vector<RobotScanAgent> agents;
  for (int i = 0; i < 3; ++i) agents.emplace_back(fleet, i, tracker);
  RobotScanAgent& a = agents[0];
  EXPECT_EQ(a.command().status, RobotStatus::failed) << "no command before the first plan";
  EXPECT_EQ(where([&] { a.receive_planning(Bytes{1, 2, 3}); }), "envelope") << "before its planning began";
  EXPECT_EQ(where([&] { a.begin_second_phase(); }), "phase");
  for (RobotScanAgent& agent : agents) agent.begin_planning(world.robots()[static_cast<std::size_t>(agent.robot())], s.dt);
  EXPECT_EQ(a.digest(), agents[1].digest()) << "the same priors";
  EXPECT_EQ(a.digest(), track_digest(a.tracker().tracks()));
  const std::optional<Bytes> said = agents[1].planning_outbox();
  ASSERT_TRUE(said);
  EXPECT_EQ(where([&] { a.receive_planning(Bytes(said->begin(), said->begin() + 5)); }), "envelope.digest");
  Bytes bad_phase = *said;
  bad_phase[8] = 7;
  EXPECT_EQ(where([&] { a.receive_planning(bad_phase); }), "envelope.phase");
  Bytes bad_message = *said;
  bad_message.resize(13);
  EXPECT_EQ(where([&] { a.receive_planning(bad_message); }).rfind("message", 0), 0u);
  PlanningEnvelope other = decode_envelope(*said);
  other.digest ^= 1;
  EXPECT_FALSE(a.receive_planning(encode(other))) << "another belief's message is ignored";
  other = decode_envelope(*said);
  other.phase = 2;
  EXPECT_FALSE(a.receive_planning(encode(other))) << "another phase's message is ignored";
  EXPECT_TRUE(a.receive_planning(*said));
  EXPECT_FALSE(a.receive_planning(*a.planning_outbox())) << "its own";
  (void)a.begin_second_phase();
  EXPECT_EQ(where([&] { a.begin_second_phase(); }), "phase") << "the second phase began already";

  // The next step: a scan of another step is refused; the last step's planning bytes carry the
  // last step's digest (every track aged) and are ignored.
  Scan own{.robot = 0, .pose = world.robots()[0], .sensor = SensorKind::range_bearing, .region = {}, .detections = {}};
  Scan late = own;
  late.robot = 1;
  a.begin_exchange(s.dt, own);
  EXPECT_EQ(where([&] { a.receive_exchange(encode(ScanBroadcast{1, {{late, 2 * s.dt, 0}}})); }), "broadcast[0].stamp");
  EXPECT_EQ(where([&] { a.receive_exchange(Bytes{1, 0, 0}); }), "broadcast.sender");
  a.track();
  a.begin_planning(world.robots()[0], 2 * s.dt);
  EXPECT_NE(a.digest(), decode_envelope(*said).digest);
  EXPECT_FALSE(a.receive_planning(*said)) << "a message of the step before";
}

}  // namespace
}  // namespace mrtt
