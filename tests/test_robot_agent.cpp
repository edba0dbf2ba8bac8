// One robot's agent of the decentralized closed loop, against what the simulator does for all of
// them at once: over a lossless synchronous radio, the agents plan exactly what
// plan_over_radio plans, and with full delivery their banks stay the central one.

#include "mrtt/tracking/robot_agent.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <map>
#include <set>
#include <random>

#include "mrtt/decentralized/network.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/sim/radio_plan.hpp"
#include "mrtt/sim/scenario.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/planner.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

using Bytes = std::vector<std::uint8_t>;

/// The simulator's planning rounds of step `step` (simulate_network), with the agents as the
/// robots: `radio` loses the deliveries its keyed drop stream loses.
void plan_in_rounds(std::vector<RobotAgent>& agents, const std::vector<std::vector<int>>& graph, int max_rounds,
                    const Communication& radio = {}, std::uint64_t step = 0) {
  for (int round = 1; round <= max_rounds; ++round) {
    std::vector<std::optional<Bytes>> sent;
    for (RobotAgent& agent : agents) sent.push_back(agent.planning_outbox());
    if (std::ranges::all_of(agents, [](const RobotAgent& a) { return a.decided(); })) return;
    for (std::size_t receiver = 0; receiver < agents.size(); ++receiver)
      for (const int sender : graph[receiver])
        if (const auto& bytes = sent[static_cast<std::size_t>(sender)];
            bytes && !delivery_lost(radio, RadioTraffic::planning, step, round, sender, static_cast<int>(receiver)))
          agents[receiver].receive_planning(*bytes);
  }
}


// Over a lossy radio too: an agent told the drop probability (as the nodes take it from the
// scenario's communication section) runs the drop-aware protocol, as the simulator's planners do.
// Told nothing, the agents planned otherwise on 15 of these 18 lossy runs (every algorithm).
TEST(RobotAgent, PlansWhatThePlannerPlansForEveryRobot) {
  std::mt19937_64 rng(5);
  for (const double drop : {0.0, 0.5})
    for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
      for (int trial = 0; trial < 6; ++trial) {
        const int team_size = 1 + trial % 2;
        const Instance fleet = random_instance({.robots = 7, .targets = 4, .team_size = team_size, .seed = 40u + static_cast<unsigned>(trial)});
        const Communication radio{.comm_range = 6.0, .drop_probability = drop, .seed = static_cast<std::uint64_t>(trial)};
        const double time = 2.0;
        // Each robot with beliefs of its own: the fleet's estimates, shifted a little per robot.
        std::vector<std::vector<Estimate>> beliefs;
        std::vector<RobotAgent> agents;
        for (int i = 0; i < 7; ++i) {
          std::vector<Estimate> own = fleet.targets;
          for (Estimate& e : own) e.mean += Eigen::Vector2d(std::normal_distribution<double>(0, 0.2)(rng), 0.1 * i);
          beliefs.push_back(own);
          // Banks already at time + dt, so that begin_planning's prediction leaves them as they are.
          TargetBank bank(std::vector<TargetModel>(4), own, fleet.sensor_noise, fleet.dt, time + fleet.dt);
          agents.emplace_back(fleet, i, std::move(bank), RobotAgentSettings{.algorithm = algorithm, .drop_probability = drop});
        }
        std::vector<std::optional<Pose>> poses;
        for (const RobotSpec& robot : fleet.robots) poses.emplace_back(robot.pose);
        Planner planner(fleet, {.algorithm = algorithm});
        const Plan plan = plan_over_radio(planner, 1, poses, beliefs, radio).plan;

        for (std::size_t i = 0; i < agents.size(); ++i) {
          agents[i].begin_exchange(time, {});
          agents[i].begin_planning(fleet.robots[i].pose);
        }
        plan_in_rounds(agents, communication_graph(fleet, radio), default_max_rounds(7, 4, team_size, drop) + 1, radio, 1);
        for (std::size_t i = 0; i < agents.size(); ++i) {
          const RobotCommand command = agents[i].command();
          SCOPED_TRACE(std::string(to_string(algorithm)) + ", trial " + std::to_string(trial) + ", robot " + std::to_string(i) +
                       ", drop " + std::to_string(drop));
          EXPECT_EQ(command.status, plan.robots[i].status);
          EXPECT_EQ(command.action, plan.robots[i].action);
          EXPECT_EQ(command.target, plan.robots[i].target);
        }
      }
}

TEST(RobotAgent, BanksStayTheCentralOneWithFullDelivery) {
  // The shipped decentralized scenario, all-to-all and lossless: every step each agent's bank
  // equals, bit for bit, one central bank that fuses every measurement; the robots agree on
  // their teams, so what they do is a feasible assignment.
  Scenario s = parse_scenario(*builtin_scenario("decentralized"), "decentralized");
  World world(s);
  const Instance fleet = planning_instance(s);
  TargetBank central(tracker_models(s), world.initial_estimates(), s.fleet.sensor_noise, s.dt);
  std::vector<RobotAgent> agents;
  for (int i = 0; i < static_cast<int>(s.fleet.robots.size()); ++i)
    agents.emplace_back(fleet, i, central, RobotAgentSettings{.algorithm = Algorithm::distributed_greedy});
  const int N = static_cast<int>(agents.size());
  std::vector<std::vector<int>> all(static_cast<std::size_t>(N));
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < N; ++b)
      if (a != b) all[static_cast<std::size_t>(a)].push_back(b);

  std::vector<TargetObservation> observations;
  int measured = 0;
  for (int step = 0; step < 12; ++step) {
    const double time = world.time();
    for (RobotAgent& agent : agents) agent.begin_exchange(time, observations);
    test::exchange_in_rounds(agents, all);
    central.fuse(observations);
    central.predict_to(time);
    std::set<std::pair<int, int>> taken;  // (robot, target) of the step's measurements
    for (const TargetObservation& o : observations) taken.emplace(o.robot, o.target);
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const std::vector<FuseResult> results = agents[i].begin_planning(world.robots()[i]);
      std::set<std::pair<int, int>> held;
      for (const SharedObservation& h : agents[i].held()) held.emplace(h.observation.robot, h.observation.target);
      ASSERT_EQ(held, taken) << "robot " << i << " holds every measurement of the step, its own and relayed";
      ASSERT_EQ(results.size(), agents[i].held().size()) << "one result per measurement held";
    }
    for (const RobotAgent& agent : agents)
      for (int j = 0; j < central.size(); ++j)
        ASSERT_EQ(agent.fused()[static_cast<std::size_t>(j)].mean, central.estimate(j).mean) << "after the fusion, at the step's start";
    central.predict_to(time + s.dt);
    for (const RobotAgent& agent : agents)
      for (int j = 0; j < central.size(); ++j) {
        ASSERT_EQ(agent.bank().estimate(j).mean, central.estimate(j).mean) << "step " << step << ", robot " << agent.robot();
        ASSERT_EQ(agent.bank().estimate(j).covariance, central.estimate(j).covariance);
      }
    plan_in_rounds(agents, all, default_max_rounds(N, central.size(), fleet.team_size));

    std::map<int, TeamAssignment> teams;  // by target
    std::vector<Action> actions(agents.size());
    for (std::size_t i = 0; i < agents.size(); ++i) {
      const RobotCommand command = agents[i].command();
      ASSERT_NE(command.status, RobotStatus::failed);
      actions[i] = robot_actions(fleet, static_cast<int>(i))[static_cast<std::size_t>(command.action)];
      if (command.status != RobotStatus::assigned) continue;
      const Decision& decision = agents[i].decision();
      TeamAssignment& team = teams[command.target];
      team.target = command.target;
      team.robots.push_back(static_cast<int>(i));
      EXPECT_EQ(decision.target, command.target);
      EXPECT_TRUE(std::ranges::binary_search(decision.team, static_cast<int>(i)));
    }
    for (const auto& [target, team] : teams) {
      const Decision& first = agents[static_cast<std::size_t>(team.robots[0])].decision();
      EXPECT_EQ(team.robots, first.team) << "every member of target " << target << "'s team chose that same team";
      EXPECT_EQ(static_cast<int>(team.robots.size()), fleet.team_size);
    }
    std::vector<TeamAssignment> measuring;
    for (const auto& [target, team] : teams) measuring.push_back(team);
    world.advance(actions);
    observations = world.observe(measuring);
    measured += static_cast<int>(observations.size());
  }
  EXPECT_GT(measured, 12 * 4) << "the robots measure most steps";
}

TEST(RobotAgent, RefusesWhatCannotBeOneRobotsStep) {
  const Instance fleet = random_instance({.robots = 3, .targets = 2, .team_size = 1});
  const TargetBank bank(std::vector<TargetModel>(2), fleet.targets, fleet.sensor_noise, fleet.dt);
  const auto where = [&](auto make) -> std::string {
    return test::where_refused([&] { make(); });
  };
  EXPECT_EQ(where([&] { RobotAgent(fleet, 3, bank); }), "robot");
  EXPECT_EQ(where([&] { RobotAgent(fleet, 0, bank, {.algorithm = Algorithm::greedy}); }), "algorithm");
  EXPECT_EQ(where([&] { RobotAgent(fleet, 0, bank, {.hops = 0}); }), "hops");
  for (const double drop : {-0.1, 1.5, std::numeric_limits<double>::quiet_NaN()})
    EXPECT_EQ(where([&] { RobotAgent(fleet, 0, bank, {.drop_probability = drop}); }), "drop_probability");
  EXPECT_EQ(where([&] {
              RobotAgent(fleet, 0, TargetBank(std::vector<TargetModel>(1), {fleet.targets[0]}, fleet.sensor_noise, fleet.dt));
            }),
            "bank");
  RobotAgent agent(fleet, 0, bank);
  EXPECT_EQ(agent.command().status, RobotStatus::failed) << "no command before the first plan";
  EXPECT_EQ(where([&] { agent.receive_planning(Bytes{1, 0, 0, 0}); }), "message") << "before its planning began";
  agent.begin_exchange(0.0, {});
  EXPECT_EQ(where([&] { agent.receive_exchange(Bytes{1, 2, 3}); }), "broadcast.sender");
  TargetObservation later{.stamp = 5.0, .target = 1, .robot = 2, .observation = {SensorKind::range, {1.0, 1.0, 0.0}, {}}};
  later.observation.value.resize(1);
  later.observation.value << 3.0;
  EXPECT_EQ(where([&] { agent.receive_exchange(encode(MeasurementBroadcast{2, {{later, 0}}})); }), "broadcast.observations[0].stamp")
      << "a measurement of another step";
  agent.begin_planning(fleet.robots[0].pose);
  EXPECT_EQ(where([&] { agent.receive_planning(Bytes{1, 0, 0, 0}); }), "message.sender");
  EXPECT_EQ(agent.command().status, RobotStatus::idle) << "undecided: the idle policy";
}

}  // namespace
}  // namespace mrtt
