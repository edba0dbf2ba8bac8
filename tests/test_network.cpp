#include "mrtt/decentralized/network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <iostream>
#include <limits>
#include <numeric>
#include <set>

#include "mrtt/assign/greedy.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

enum class Shape { chain, star, random_tree, random_connected, random_geometric };

/// Links of a random geometric graph: robots uniform in the unit square, linked within a radius
/// that grows from 0.3 until the graph is connected.
std::vector<std::array<int, 2>> geometric_links(std::mt19937_64& rng, int robots) {
  std::vector<std::array<double, 2>> at(static_cast<std::size_t>(robots));
  for (auto& [x, y] : at) x = test::uniform(rng, 0.0, 1.0), y = test::uniform(rng, 0.0, 1.0);
  for (double radius = 0.3;; radius += 0.05) {
    std::vector<std::array<int, 2>> links;
    for (int a = 0; a < robots; ++a)
      for (int b = a + 1; b < robots; ++b)
        if (std::hypot(at[a][0] - at[b][0], at[a][1] - at[b][1]) <= radius) links.push_back({a, b});
    if (graph_diameter(neighbours_over(links, robots)) >= 0) return links;
  }
}

/// Links of a connected graph of `robots` robots, robots numbered at random along it.
std::vector<std::array<int, 2>> connected_links(std::mt19937_64& rng, int robots, Shape shape) {
  if (shape == Shape::random_geometric) return geometric_links(rng, robots);
  std::vector<int> order(static_cast<std::size_t>(robots));
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<std::array<int, 2>> links;
  for (int k = 1; k < robots; ++k) {
    const int parent = shape == Shape::chain  ? k - 1
                       : shape == Shape::star ? 0
                                              : std::uniform_int_distribution<int>(0, k - 1)(rng);
    links.push_back({order[static_cast<std::size_t>(parent)], order[static_cast<std::size_t>(k)]});
  }
  if (shape == Shape::random_connected)
    for (int extra = 0; extra < robots; ++extra) {
      const int a = std::uniform_int_distribution<int>(0, robots - 1)(rng), b = std::uniform_int_distribution<int>(0, robots - 1)(rng);
      if (a != b) links.push_back({a, b});
    }
  return links;
}

/// Checks that the run's plan is feasible and that its network report matches an independent recount.
void expect_feasible(const Instance& instance, const NetworkRun& run) {
  const Assignment& plan = run.assignment;
  std::set<int> busy;
  std::set<int> covered;
  double value = 0.0;
  for (const TeamAssignment& team : plan.teams) {
    EXPECT_EQ(team.robots.size(), static_cast<std::size_t>(instance.team_size));
    EXPECT_TRUE(covered.insert(team.target).second) << "target " << team.target << " counted twice";
    for (int r : team.robots) EXPECT_TRUE(busy.insert(r).second) << "robot " << r << " in two teams";
    EXPECT_NEAR(team.quality, team_quality(instance, team.target, team.robots, team.actions), 1e-9 * (1 + team.quality));
    value += team.quality;
  }
  EXPECT_DOUBLE_EQ(plan.value, value);
  for (int r : plan.idle_robots) EXPECT_FALSE(busy.count(r));
  EXPECT_EQ(busy.size() + plan.idle_robots.size(), instance.robots.size());
  const NetworkReport& report = run.network;
  for (const auto* list : {&report.duplicated_robots, &report.undecided_robots, &report.unmatched_robots})
    for (int r : *list) EXPECT_FALSE(busy.count(r)) << "robot " << r << " reported and in a team";
  EXPECT_LE(report.evaluations_max, report.evaluations_total);
  EXPECT_LE(report.deliveries, report.broadcasts * static_cast<std::int64_t>(instance.robots.size()));
}

void expect_settled(const NetworkReport& report) {
  EXPECT_EQ(report.duplicated_robots, std::vector<int>{});
  EXPECT_EQ(report.unmatched_robots, std::vector<int>{});
  EXPECT_EQ(report.undecided_robots, std::vector<int>{});
}

/// On a connected lossless graph without hop limit every robot that decided idle knows every team
/// of the assignment: what it knows covered is exactly the targets the assignment covers. (A
/// robot of distributed-greedy that joined a team early may not have seen the later phases' end
/// when the last robot decides.)
void expect_idle_robots_know_the_teams(const NetworkRun& run) {
  std::vector<int> covered;
  for (const TeamAssignment& team : run.assignment.teams) covered.push_back(team.target);
  ASSERT_EQ(run.known_covered.size(), run.decisions.size());
  for (std::size_t i = 0; i < run.known_covered.size(); ++i)
    if (run.decisions[i].idle()) {
      EXPECT_EQ(run.known_covered[i], covered) << "robot " << i;
    }
}

/// On a connected lossless graph without hop limit, `algorithm` returns exactly the centralized
/// greedy (teams, actions, values: the same doubles) on random instances of every team size,
/// metric, fleet size below, at and above n·M, and graph shape; with `detection`, random p_D < 1
/// (DESIGN.md §10), which the robots' states carry to each other.
void expect_centralized_greedy(Algorithm algorithm, int trials, std::uint64_t seed, bool detection = false) {
  std::mt19937_64 rng(seed);
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 1 + trial % 3, M = 1 + (trial / 3) % 5;
    const int N = std::max(n, n * M + (trial / 15) % 3 - 1);
    const Metric metric = static_cast<Metric>((trial / 45) % 3);
    Instance instance = test::random_test_instance(rng, N, M, n, metric);
    if (trial % 5 == 4)  // sensing limits (DESIGN.md §7): zero rows, teams of quality 0
      for (std::size_t i = 0; i < instance.robots.size(); i += 2) instance.robots[i].max_range = 3.0, instance.robots[i].fov = 2.0;
    if (detection) test::add_random_detection(rng, instance);
    Communication radio;
    radio.links = connected_links(rng, N, static_cast<Shape>(trial % 4));
    const Assignment centralized = greedy(build_quality_table(instance));
    const NetworkRun run = simulate_network(instance, algorithm, radio);
    const Assignment& plan = run.assignment;
    SCOPED_TRACE("trial " + std::to_string(trial) + ": N " + std::to_string(N) + ", M " + std::to_string(M) + ", n " +
                 std::to_string(n));
    expect_feasible(instance, run);
    ASSERT_EQ(plan.teams.size(), centralized.teams.size());
    for (std::size_t k = 0; k < plan.teams.size(); ++k) {
      EXPECT_EQ(plan.teams[k].target, centralized.teams[k].target);
      EXPECT_EQ(plan.teams[k].robots, centralized.teams[k].robots);
      EXPECT_EQ(plan.teams[k].actions, centralized.teams[k].actions);
      EXPECT_EQ(plan.teams[k].quality, centralized.teams[k].quality);
    }
    EXPECT_EQ(plan.value, centralized.value);
    EXPECT_EQ(plan.idle_robots, centralized.idle_robots);
    for (std::size_t i = 0; i < run.decisions.size(); ++i) {  // a robot's own decision: its team's target, idle outside every team
      const auto team = std::ranges::find_if(centralized.teams, [&](const TeamAssignment& t) {
        return std::ranges::count(t.robots, static_cast<int>(i)) > 0;
      });
      EXPECT_EQ(run.decisions[i].target, team == centralized.teams.end() ? -1 : team->target) << "robot " << i;
    }
    expect_idle_robots_know_the_teams(run);
    EXPECT_TRUE(run.network.duplicated_robots.empty() && run.network.undecided_robots.empty() &&
                run.network.unmatched_robots.empty());
    if (algorithm == Algorithm::gather) {
      EXPECT_LE(run.network.rounds, run.network.diameter + 1);
    }
  }
}

TEST(Network, GatherIsTheCentralizedGreedyOnConnectedLosslessGraphs) {
  expect_centralized_greedy(Algorithm::gather, 540, 16);
}

TEST(Network, DistributedGreedyIsTheCentralizedGreedyOnConnectedLosslessGraphs) {
  expect_centralized_greedy(Algorithm::distributed_greedy, 540, 17);
}

/// Recounts the accounting from what the robots decided, and checks that every team of the
/// assignment is one all its members committed to.
void expect_recount(const NetworkRun& run) {
  const Assignment& plan = run.assignment;
  const NetworkReport& report = run.network;
  const std::size_t N = run.decisions.size();
  std::vector<int> undecided, unmatched, duplicated;
  std::map<int, std::vector<const Decision*>> claims;  // formed teams by target
  for (std::size_t i = 0; i < N; ++i) {
    if (!run.decided[i]) {
      undecided.push_back(static_cast<int>(i));
      continue;
    }
    const Decision& d = run.decisions[i];
    if (d.idle() || d.quality <= 0.0) continue;
    bool agreed = true;
    for (int m : d.team) {
      const Decision& other = run.decisions[static_cast<std::size_t>(m)];
      agreed = agreed && run.decided[static_cast<std::size_t>(m)] && other.target == d.target && other.team == d.team &&
               other.actions == d.actions;
    }
    if (!agreed) unmatched.push_back(static_cast<int>(i));
    else if (d.team.front() == static_cast<int>(i)) claims[d.target].push_back(&d);
  }
  std::vector<TeamAssignment> kept;
  for (auto& [target, teams] : claims) {
    std::sort(teams.begin(), teams.end(), [](const Decision* a, const Decision* b) {
      return a->quality != b->quality ? a->quality > b->quality : a->team < b->team;
    });
    kept.push_back({target, teams.front()->team, teams.front()->actions, teams.front()->quality});
    for (std::size_t k = 1; k < teams.size(); ++k) duplicated.insert(duplicated.end(), teams[k]->team.begin(), teams[k]->team.end());
  }
  std::sort(duplicated.begin(), duplicated.end());
  EXPECT_EQ(report.undecided_robots, undecided);
  EXPECT_EQ(report.unmatched_robots, unmatched);
  EXPECT_EQ(report.duplicated_robots, duplicated);
  ASSERT_EQ(plan.teams.size(), kept.size());
  for (std::size_t k = 0; k < kept.size(); ++k) {
    EXPECT_EQ(plan.teams[k].target, kept[k].target);
    EXPECT_EQ(plan.teams[k].robots, kept[k].robots);
    EXPECT_EQ(plan.teams[k].actions, kept[k].actions);
    for (int m : plan.teams[k].robots) {  // every member committed to exactly this team
      EXPECT_TRUE(run.decided[static_cast<std::size_t>(m)]);
      EXPECT_EQ(run.decisions[static_cast<std::size_t>(m)].team, plan.teams[k].robots);
      EXPECT_EQ(run.decisions[static_cast<std::size_t>(m)].target, plan.teams[k].target);
    }
  }
}

TEST(Network, GatherAndDistributedGreedyAreTheCentralizedGreedyWithDetectionProbabilities) {
  expect_centralized_greedy(Algorithm::gather, 90, 18, true);
  expect_centralized_greedy(Algorithm::distributed_greedy, 90, 19, true);
}

TEST(Network, AuctionIsFeasibleOnConnectedLosslessGraphsAndItsValueIsReported) {
  std::mt19937_64 rng(18);
  double ratio_sum = 0.0, worst = 1.0;
  const int trials = 540;
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 1 + trial % 3, M = 1 + (trial / 3) % 5;
    const int N = std::max(n, n * M + (trial / 15) % 3 - 1);
    const Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>((trial / 45) % 3));
    Communication radio;
    radio.links = connected_links(rng, N, static_cast<Shape>(trial % 4));
    const NetworkRun run = simulate_network(instance, Algorithm::auction, radio);
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_feasible(instance, run);
    expect_recount(run);
    expect_settled(run.network);  // long before max_rounds, no robot left out of its partners' team
    expect_idle_robots_know_the_teams(run);
    const double reference = greedy(build_quality_table(instance)).value;
    const double ratio = reference > 0 ? run.assignment.value / reference : 1.0;
    ratio_sum += ratio, worst = std::min(worst, ratio);
  }
  RecordProperty("auction_value_over_greedy_mean", std::to_string(ratio_sum / trials));
  RecordProperty("auction_value_over_greedy_worst", std::to_string(worst));
  std::cout << "auction / greedy value: mean " << ratio_sum / trials << ", worst " << worst << "\n";
  // Near greedy's value: an auction whose claims block each other (a stale claim coming back
  // from a slow path) fell to 0.74 of it.
  EXPECT_GT(ratio_sum / trials, 0.99);
  EXPECT_GT(worst, 0.9);
}

TEST(Network, AuctionSettlesOnDisconnectedGraphs) {
  // Components plan apart and their words never meet: every robot must still decide, where a
  // winner list that let a released claim come back kept 99 of 100 robots bidding to max_rounds.
  for (const int n : {1, 2}) {
    const Instance instance = random_instance({.robots = 100, .targets = 100 / n, .team_size = n});
    const Communication radio{.comm_range = 1.5};
    const NetworkRun run = simulate_network(instance, Algorithm::auction, radio);
    SCOPED_TRACE("n = " + std::to_string(n));
    ASSERT_EQ(run.network.diameter, -1);  // disconnected indeed
    expect_feasible(instance, run);
    EXPECT_TRUE(run.network.undecided_robots.empty());
    EXPECT_GT(run.assignment.value, 0.0);
  }
}

TEST(Network, EveryAlgorithmIsFeasibleUnderLossesPartitionsAndHopLimits) {
  std::mt19937_64 rng(19);
  int trial = 0;
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
    for (const double drop : {0.0, 0.3, 0.6, 0.9})
      for (const std::optional<int> hops : {std::optional<int>{}, std::optional<int>{1}, std::optional<int>{2}, std::optional<int>{3}})
        for (int repeat = 0; repeat < 2; ++repeat, ++trial) {
          const int n = 1 + trial % 3, M = 2 + trial % 4, N = n * M + trial % 3;
          const Instance instance = test::random_test_instance(rng, N, M, n);
          Communication radio{.comm_range = trial % 2 ? 3.0 : 6.0,  // often disconnected in the 10 m square
                              .drop_probability = drop, .hops = hops, .seed = static_cast<std::uint64_t>(trial)};
          if (trial % 5 == 0) radio.max_rounds = 7;
          const NetworkRun run = simulate_network(instance, algorithm, radio, {.execution = {.threads = 1 + trial % 2}});
          SCOPED_TRACE(std::string(to_string(algorithm)) + " trial " + std::to_string(trial) + " drop " + std::to_string(drop));
          expect_feasible(instance, run);
          expect_recount(run);
          const int max_rounds = radio.max_rounds.value_or(default_max_rounds(N, M, n, drop));
          EXPECT_LE(run.network.rounds, max_rounds);
        }
}

TEST(Network, APlannerRefusesABidGivingItAnActionItLacks) {
  Instance step;
  step.team_size = 2;
  step.actions = paper_actions();
  for (int i = 0; i < 3; ++i) step.robots.push_back({.pose = {1.0 * i, 2.0, 0.0}});
  step.targets.push_back({{3.0, 1.0}, Eigen::Matrix2d::Identity()});
  const int lacking = static_cast<int>(step.actions.size());
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction}) {
    RobotPlanner planner(algorithm, robot_view(step, 1));
    Message message{.sender = 0, .team_size = 2};
    message.bids.push_back({.kind = BidKind::claim, .team = {0, 1}, .actions = {0, lacking}, .quality = 1.0});
    try {
      planner.receive(message);
      ADD_FAILURE() << to_string(algorithm) << " took robot 1's action " << lacking;
    } catch (const InvalidInput& error) {
      EXPECT_EQ(error.where(), "message.bids[0].actions") << to_string(algorithm);
    }
    message.bids[0].actions = {lacking, 0};  // another robot's action set is that robot's to check
    EXPECT_NO_THROW(planner.receive(message)) << to_string(algorithm);
  }
}

// Found by fuzz_message (regressions/message/auction-hop-overflow.bin): a word that said it had
// travelled 1 593 835 521 deliveries overflowed the auction's wait, farthest · ⌈1 / (1 − p)⌉.
// A hop count is now refused where the receiver could not add its own delivery to it.
TEST(Network, APlannerRefusesAHopCountItCannotAddADeliveryTo) {
  std::mt19937_64 rng(35);
  const Instance step = test::random_test_instance(rng, 3, 2, 1);
  constexpr int most = std::numeric_limits<int>::max();
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
    for (const double drop : {0.0, 0.5}) {
      RobotPlanner planner(algorithm, robot_view(step, 1), {.drop_probability = drop});
      Message message{.sender = 0, .team_size = 1};
      message.bids.push_back({.kind = BidKind::claim, .key = 0, .hops = most, .team = {0}, .actions = {0}, .quality = 1.0});
      message.epochs = EpochReport{.epoch = 1, .content = 1, .holds = std::vector<bool>(3)};  // the lossy auction's runs in epochs
      EXPECT_EQ(test::where_refused([&] { planner.receive(message); }), "message.bids[0].hops") << to_string(algorithm);
      message.bids[0].hops = most - 1;  // the most a delivery can add one to
      EXPECT_NO_THROW(planner.receive(message)) << to_string(algorithm);
      for (int round = 0; round < 50; ++round) (void)planner.outbox();  // and the waits stay in range
    }
}

// The lossy auction runs in epochs: a message must say its sender's (encoding version 2).
TEST(Network, ALossyAuctionRefusesAMessageWithoutItsEpochReportOrWithABadOne) {
  std::mt19937_64 rng(36);
  const Instance step = test::random_test_instance(rng, 3, 2, 1);
  RobotPlanner planner(Algorithm::auction, robot_view(step, 1), {.drop_probability = 0.3});
  (void)planner.outbox();
  Message message{.sender = 0, .team_size = 1};
  EXPECT_EQ(test::where_refused([&] { planner.receive(message); }), "message.epochs");
  message.epochs = EpochReport{.epoch = 2, .content = 3, .holds = std::vector<bool>(3)};
  EXPECT_EQ(test::where_refused([&] { planner.receive(message); }), "message.epochs.content");
  message.epochs = EpochReport{.epoch = 0, .holds = std::vector<bool>(3)};
  EXPECT_EQ(test::where_refused([&] { planner.receive(message); }), "message.epochs.epoch");
  message.epochs = EpochReport{.epoch = 1, .silent = true, .holds = std::vector<bool>(3)};
  EXPECT_EQ(test::where_refused([&] { planner.receive(message); }), "message.epochs.silent");
  message.epochs = EpochReport{.epoch = 1, .content = 1, .holds = std::vector<bool>(4)};
  EXPECT_EQ(test::where_refused([&] { planner.receive(message); }), "message.epochs.holds");
  message.epochs->holds.resize(3);
  EXPECT_NO_THROW(planner.receive(message));
}

TEST(Network, APlannerPastMaxRoundsDecidesIdleAndSaysSo) {
  // Issue 30: past max_rounds a planner stayed undecided for ever, so a caller's documented
  // "until every robot decided" loop never ended. Five robots all-to-all, and a lone robot of
  // five that hears nobody: by max_rounds + 1 outbox calls every one has decided.
  const Instance step = random_instance({.robots = 5, .targets = 3, .team_size = 2, .seed = 5});
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
    for (const int max_rounds : {1, 2, 3, 5}) {
      SCOPED_TRACE(std::string(to_string(algorithm)) + ", max_rounds " + std::to_string(max_rounds));
      std::vector<RobotPlanner> planners;
      for (int i = 0; i < 5; ++i) planners.emplace_back(algorithm, robot_view(step, i), RobotPlannerSettings{.max_rounds = max_rounds});
      RobotPlanner lone(algorithm, robot_view(step, 0), {.max_rounds = max_rounds});
      for (int round = 1; round <= max_rounds + 1; ++round) {
        (void)lone.outbox();
        std::vector<std::optional<Message>> air;
        for (RobotPlanner& p : planners) air.push_back(p.outbox());
        for (std::size_t sender = 0; sender < air.size(); ++sender)
          for (std::size_t receiver = 0; receiver < planners.size(); ++receiver)
            if (air[sender] && receiver != sender) planners[receiver].receive(*air[sender]);
      }
      planners.push_back(std::move(lone));
      for (RobotPlanner& p : planners) {
        EXPECT_TRUE(p.decided());
        EXPECT_FALSE(p.outbox());  // silent from round max_rounds + 1 on, and still decided
        EXPECT_TRUE(p.decided());
        if (!p.timed_out()) {
          EXPECT_LE(p.decided_round(), max_rounds);
          continue;
        }
        EXPECT_TRUE(p.decision().idle());
        EXPECT_EQ(p.decided_round(), max_rounds);
      }
      // Alone, it forms no team of two; before its patience (3 rounds of silence) it waits.
      if (max_rounds <= 2) {
        EXPECT_TRUE(planners.back().timed_out());
      }
    }
  // The simulated radio reports the timed-out robots as undecided, and rounds as max_rounds.
  const NetworkRun run = simulate_network(step, Algorithm::distributed_greedy, {.max_rounds = 1});
  expect_recount(run);
  EXPECT_FALSE(run.network.undecided_robots.empty());
  EXPECT_EQ(run.network.rounds, 1);
}

// On a lossy radio a robot still in a phase its neighbours have left cannot hear every robot's
// part of it any more: it settles on the pairs that phase took, which a neighbour relays.
TEST(Network, ALossyPlannerBehindSettlesOnThePairsANeighbourRelays) {
  std::mt19937_64 rng(32);
  const Instance step = test::random_test_instance(rng, 3, 2, 1);
  for (const double drop : {0.0, 0.5}) {
    RobotPlanner planner(Algorithm::distributed_greedy, robot_view(step, 1), {.drop_probability = drop});
    (void)planner.outbox();  // phase 1
    Message ahead{.sender = 0, .phase = 2, .team_size = 1, .heard = {true, true, true}};
    ahead.bids.push_back({.kind = BidKind::taken, .key = 1, .target = 1, .stamp = 1, .team = {1}, .actions = {0}, .quality = 0.5});
    planner.receive(ahead);
    (void)planner.outbox();
    SCOPED_TRACE("drop " + std::to_string(drop));
    EXPECT_EQ(planner.decided(), drop > 0.0);  // a lossless planner waits for phase 1's parts
    if (drop > 0.0) {
      EXPECT_EQ(planner.decision().target, 1);
      EXPECT_EQ(planner.decision().team, std::vector<int>{1});
    }
  }
}

TEST(Network, DefaultMaxRoundsDoesNotOverflow) {
  EXPECT_EQ(default_max_rounds(10, 5, 2), (5 + 2) * (2 * 10 + 4));
  EXPECT_EQ(default_max_rounds(10, 5, 2, 0.5), (5 + 2) * (2 * 10 + 4) * (2 * loss_wait(0.5) + 1));
  EXPECT_EQ(loss_wait(0.5), 20);  // 0.5^20 < 10⁻⁶ < 0.5^19
  EXPECT_EQ(loss_wait(1.0), loss_wait(largest_planned_drop));  // a dead radio's rounds stay bounded
  EXPECT_EQ(default_max_rounds(6, 5, 2), (3 + 2) * (2 * 6 + 4));  // ⌊N/n⌋ targets covered
  // Issue 30: (25 000 + 2)(100 004) wrapped to a negative int, and the planners sent nothing.
  constexpr int most = std::numeric_limits<int>::max();
  EXPECT_EQ(default_max_rounds(50'000, 25'000, 1), most);
  EXPECT_EQ(default_max_rounds(most, most, 1), most);
  EXPECT_EQ(default_max_rounds(most, most, 1, 0.9), most);
  EXPECT_EQ(default_max_rounds(50'000, 25'000, 1, 0.9), most);
  EXPECT_LT(default_max_rounds(30'000, 30'000, 1), most);
  EXPECT_EQ(default_max_rounds(30'000, 30'000, 1), 30'002 * 60'004);
  RobotView view = robot_view(random_instance({.robots = 1, .targets = 1, .team_size = 1, .seed = 1}), 0);
  view.num_robots = 50'000;
  view.targets.assign(25'000, view.targets.front());
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction}) {
    RobotPlanner planner(algorithm, view);
    EXPECT_TRUE(planner.outbox()) << to_string(algorithm) << " sent nothing in round 1";
    EXPECT_FALSE(planner.timed_out());
  }
}

/// The same teams, actions and values (the same doubles), the same idle robots.
void expect_same_plan(const Assignment& plan, const Assignment& reference) {
  ASSERT_EQ(plan.teams.size(), reference.teams.size());
  for (std::size_t k = 0; k < plan.teams.size(); ++k) {
    EXPECT_EQ(plan.teams[k].target, reference.teams[k].target);
    EXPECT_EQ(plan.teams[k].robots, reference.teams[k].robots);
    EXPECT_EQ(plan.teams[k].actions, reference.teams[k].actions);
    EXPECT_EQ(plan.teams[k].quality, reference.teams[k].quality);
  }
  EXPECT_EQ(plan.value, reference.value);
  EXPECT_EQ(plan.idle_robots, reference.idle_robots);
}

/// Random instances of every team size on random connected graphs of every shape, each with a
/// drop probability of 0.1 … 0.9: calls check(instance, lossless radio, lossy radio, trial).
template <class Check>
void for_lossy_connected_graphs(std::uint64_t seed, int trials, Check&& check) {
  std::mt19937_64 rng(seed);
  const double drops[] = {0.1, 0.3, 0.5, 0.7, 0.9};
  for (int trial = 0; trial < trials; ++trial) {
    const int n = 1 + trial % 3, M = 1 + (trial / 3) % 4;
    const int N = std::max(n + 1, n * M + (trial / 12) % 3 - 1);
    const Instance instance = test::random_test_instance(rng, N, M, n);
    Communication lossless;
    lossless.links = connected_links(rng, N, static_cast<Shape>(trial % 5));
    Communication lossy = lossless;
    lossy.drop_probability = drops[(trial / 5) % 5], lossy.seed = static_cast<std::uint64_t>(trial);
    SCOPED_TRACE("trial " + std::to_string(trial) + ": N " + std::to_string(N) + ", M " + std::to_string(M) + ", n " +
                 std::to_string(n) + ", drop " + std::to_string(lossy.drop_probability));
    check(instance, lossless, lossy, trial);
  }
}

// Issue 32: distributed-greedy committed on what it had heard so far, so that at drop 0.5 it kept
// 0.80 of the centralized greedy's value (24 robots, 12 targets, n = 2, 20 seeds) where it keeps
// 0.997 without losses, and gather waited 3 rounds of silence for a state that might be lost.
// With the default max_rounds, losses now cost rounds only.
TEST(Network, UnderLossGatherAndDistributedGreedyAreTheirLosslessRunBitForBit) {
  for_lossy_connected_graphs(32, 600, [](const Instance& instance, const Communication& lossless,
                                         const Communication& lossy, int trial) {
    for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy}) {
      SCOPED_TRACE(to_string(algorithm));
      const NetworkRun reference = simulate_network(instance, algorithm, lossless);
      const NetworkRun run = simulate_network(instance, algorithm, lossy, {.execution = {.threads = 1 + trial % 2}});
      expect_feasible(instance, run);
      expect_recount(run);
      expect_settled(run.network);
      expect_same_plan(run.assignment, reference.assignment);
      EXPECT_LE(run.network.rounds, default_max_rounds(static_cast<int>(instance.robots.size()),
                                                       static_cast<int>(instance.targets.size()), instance.team_size,
                                                       lossy.drop_probability));
    }
  });
}

// The auction is not exact, and which claims meet first decided what it settled on under loss:
// at drop 0.5 it left 42 robots unmatched on the 20 seeds, 9 duplicated at drop 0.7 on an
// all-to-all radio (n = 1, N = 12, M = 6), and with the repairs of issue 32's first part it still
// landed below its lossless value on 3 to 5 of those seeds. Run in epochs, it is its lossless run.
// And that run settles every robot: when a robot decided after its quiet rounds counted from the
// farthest word it had heard, 2 of these 600 graphs (n = 3 chains of diameter 7 and 9) left a
// robot idle whose partners decided on a team with it.
TEST(Network, UnderLossTheAuctionIsItsLosslessRunBitForBit) {
  double worst_epoch = 0.0;
  for_lossy_connected_graphs(33, 600, [&](const Instance& instance, const Communication& lossless,
                                          const Communication& lossy, int trial) {
    const NetworkRun reference = simulate_network(instance, Algorithm::auction, lossless);
    const NetworkRun run = simulate_network(instance, Algorithm::auction, lossy, {.execution = {.threads = 1 + trial % 2}});
    expect_feasible(instance, run);
    expect_recount(run);
    expect_settled(reference.network);
    expect_settled(run.network);
    expect_same_plan(run.assignment, reference.assignment);
    EXPECT_EQ(run.network.evaluations_total, reference.network.evaluations_total);
    EXPECT_LE(run.network.rounds, default_max_rounds(static_cast<int>(instance.robots.size()),
                                                     static_cast<int>(instance.targets.size()), instance.team_size,
                                                     lossy.drop_probability));
    // The stated bound (docs/algorithms.md "Losses"): W + r · (2 · loss_wait + 1).
    const int wait = 3 + loss_wait(lossy.drop_probability), epoch = 2 * loss_wait(lossy.drop_probability) + 1;
    EXPECT_LE(run.network.rounds, wait + reference.network.rounds * epoch);
    worst_epoch = std::max(worst_epoch, double(run.network.rounds - wait) / reference.network.rounds / epoch);
  });
  RecordProperty("auction_rounds_per_epoch_over_bound_worst", std::to_string(worst_epoch));
  std::cout << "auction rounds per epoch, at most " << worst_epoch << " of the bound\n";
}

// A partition that heals (docs/decentralized.md "Partitions"): the rounds [1, h) cut every link
// between two halves of the fleet. With patience ≥ h + 2 (the rounds a robot waits for news),
// every algorithm still returns the plan of the same run without the partition (the auction's
// epochs start once the cut healed, its neighbours heard), and each settles within R + W rounds after healing:
// R the rounds of the run without the partition, W = patience + loss_wait(p) its wait.
TEST(Network, APartitionThatHealsCostsRoundsWithinTheStatedBound) {
  for_lossy_connected_graphs(34, 600, [](const Instance& instance, const Communication&, const Communication& lossy, int trial) {
    const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
    std::vector<int> left, right;
    for (int i = 0; i < N; ++i) (i < N / 2 ? left : right).push_back(i);
    const int heals = 2 + trial % 40, patience = heals + 2;
    const std::vector<CommunicationPartition> cut{{.from_step = 1, .to_step = heals, .groups = {left, right}}};
    Communication radio = lossy;  // generous: the partition and the longer wait on top of the default
    radio.max_rounds = heals + 4 * default_max_rounds(N, M, instance.team_size, lossy.drop_probability);
    for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction}) {
      SCOPED_TRACE(std::string(to_string(algorithm)) + ", healed at round " + std::to_string(heals));
      const NetworkRun whole = simulate_network(instance, algorithm, radio, {.patience = patience});
      const NetworkRun run = simulate_network(instance, algorithm, radio, {.partitions = cut, .patience = patience});
      expect_feasible(instance, run);
      expect_recount(run);
      EXPECT_EQ(run.network.unmatched_robots, whole.network.unmatched_robots);
      EXPECT_EQ(run.network.duplicated_robots, whole.network.duplicated_robots);
      EXPECT_EQ(run.network.undecided_robots, std::vector<int>{});
      expect_same_plan(run.assignment, whole.assignment);
      EXPECT_LE(run.network.rounds - heals, whole.network.rounds + patience + loss_wait(lossy.drop_probability));
    }
  });
}

TEST(Network, ResultsDoNotDependOnTheThreadCount) {
  std::mt19937_64 rng(20);
  const Instance instance = test::random_test_instance(rng, 12, 5, 2);
  const std::vector<CommunicationPartition> cut{{.from_step = 2, .to_step = 9, .groups = {{0, 1, 2, 3, 4, 5}, {6, 7, 8, 9, 10, 11}}}};
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
    for (const double drop : {0.3, 0.9}) {
      const Communication radio{.comm_range = 4.0, .drop_probability = drop, .seed = 5};
      const auto run = [&](int threads) {
        return simulate_network(instance, algorithm, radio, {.execution = {.threads = threads}, .step = 3, .partitions = cut, .patience = 10});
      };
      const NetworkRun one = run(1), four = run(4);
      SCOPED_TRACE(std::string(to_string(algorithm)) + " drop " + std::to_string(drop));
      expect_same_plan(four.assignment, one.assignment);
      EXPECT_EQ(one.network.bytes, four.network.bytes);
      EXPECT_EQ(one.network.deliveries, four.network.deliveries);
      EXPECT_EQ(one.network.rounds, four.network.rounds);
      EXPECT_EQ(one.dropped_links, four.dropped_links);
    }
}

// Issue 30: every planner kept a slot per fleet robot (its states, best pairs, words), so robots
// that hear nobody held N² of them: 2000 robots, n = 1, 50 targets peaked at 1.47 GB under
// --max-memory 256M, and 10⁴ ended in bad_alloc. A planner now keeps what it hears of, and the
// network is refused up front by its estimate: robots apart fit where the same fleet all
// hearing each other does not.
TEST(Network, ANetworkAboveTheMemoryLimitIsRefusedBeforeItRuns) {
  const Instance fleet = random_instance({.robots = 400, .targets = 5, .team_size = 1, .seed = 3});
  const std::size_t limit = std::size_t{32} << 20;
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction}) {
    SCOPED_TRACE(to_string(algorithm));
    EXPECT_NO_THROW(simulate_network(fleet, algorithm, {.comm_range = 0.001}, {.execution = {.max_memory_bytes = limit}}));
    // All 400 hear each other: each planner holds 400 states or bids.
    try {
      simulate_network(fleet, algorithm, {}, {.execution = {.max_memory_bytes = limit}});
      ADD_FAILURE() << "ran above the limit";
    } catch (const LimitExceeded& refusal) {
      EXPECT_EQ(refusal.kind(), Limit::memory_bytes);
      EXPECT_EQ(refusal.limit(), static_cast<double>(limit));
      EXPECT_GT(refusal.needed(), 400.0 * 400.0 * sizeof(Bid));
      EXPECT_NE(std::string(refusal.what()).find("the " + std::string(to_string(algorithm)) +
                                                 " network of 400 robots and 5 targets needs"),
                std::string::npos)
          << refusal.what();
    }
    // solve() holds it to max_memory_bytes as it does the quality table.
    EXPECT_THROW(solve(fleet, {.algorithm = algorithm, .execution = {.max_memory_bytes = limit}}), LimitExceeded);
  }
  // 2000 robots apart, 7 MiB apiece before: a few kilobytes each now.
  const Instance apart = random_instance({.robots = 2000, .targets = 5, .team_size = 1, .seed = 3});
  EXPECT_NO_THROW(simulate_network(apart, Algorithm::distributed_greedy, {.comm_range = 0.001}, {.execution = {.max_memory_bytes = limit}}));
}

// What a robot can hear is its part of the graph: gather's tables grow with it, so a connected
// fleet needs more than the same robots apart.
TEST(Network, TheEstimateGrowsWithWhatTheRobotsHear) {
  const Instance instance = random_instance({.robots = 60, .targets = 40, .team_size = 3, .seed = 4});
  const std::size_t limit = std::size_t{32} << 20;
  EXPECT_NO_THROW(simulate_network(instance, Algorithm::gather, {.comm_range = 0.001}, {.execution = {.max_memory_bytes = limit}}));
  // Every robot hears all 60: each of the two threads builds a table of C(60, 3) = 34 220 teams × 40 targets.
  EXPECT_THROW(simulate_network(instance, Algorithm::gather, {}, {.execution = {.threads = 2, .max_memory_bytes = limit}}), LimitExceeded);
}

TEST(Network, DistributedGreedySplitsTheTableWhereGatherComputesItEverywhere) {
  std::mt19937_64 rng(21);
  const Instance instance = test::random_test_instance(rng, 30, 10, 2);
  const Communication radio{.comm_range = 4.0};
  const NetworkReport split = simulate_network(instance, Algorithm::distributed_greedy, radio).network;
  const NetworkReport whole = simulate_network(instance, Algorithm::gather, radio).network;
  std::int64_t table = 0;  // Σ over teams of Π |A_i|, times M: the centralized table's evaluations
  const QualityTable full = build_quality_table(instance);
  for (int t = 0; t < full.num_teams(); ++t) {
    std::int64_t joint = 1;
    for (int r : full.team(t)) joint *= static_cast<std::int64_t>(robot_actions(instance, r).size());
    table += joint * full.num_targets;
  }
  EXPECT_EQ(split.evaluations_total, table);  // each row computed once
  EXPECT_LE(split.evaluations_max * 30, 4 * split.evaluations_total);  // busiest ≤ 4 × the mean share
  EXPECT_EQ(whole.evaluations_max, table);
  EXPECT_EQ(whole.evaluations_total, 30 * table);
}

TEST(Network, CommunicationIsValidatedByField) {
  std::mt19937_64 rng(22);
  const Instance instance = test::random_test_instance(rng, 4, 2, 1);
  const auto where = [&](Communication radio) {
    const SolveOptions options{.algorithm = Algorithm::greedy, .communication = std::move(radio)};
    return test::where_refused([&] { (void)solve(instance, options); });
  };
  EXPECT_EQ(where({.comm_range = -1.0}), "communication.comm_range");
  EXPECT_EQ(where({.comm_range = std::nan("")}), "communication.comm_range");
  EXPECT_EQ(where({.drop_probability = 1.5}), "communication.drop_probability");
  EXPECT_EQ(where({.hops = 0}), "communication.hops");
  EXPECT_EQ(where({.max_rounds = 0}), "communication.max_rounds");
  EXPECT_EQ(where({.links = std::vector<std::array<int, 2>>{{0, 1}, {2, 4}}}), "communication.links[1]");
  EXPECT_EQ(where({.links = std::vector<std::array<int, 2>>{{3, 3}}}), "communication.links[0]");
  EXPECT_EQ(where({.comm_range = std::numeric_limits<double>::infinity(), .drop_probability = 1.0}), "accepted");
  const SolveResult plan = solve(instance, {.algorithm = Algorithm::distributed_greedy});
  EXPECT_EQ(plan.assignment.algorithm, Algorithm::distributed_greedy);
  ASSERT_TRUE(plan.network);
}

TEST(Network, GraphFromRangeOrLinks) {
  Instance instance;
  for (double x : {0.0, 1.0, 2.5, 10.0}) instance.robots.push_back({.pose = {x, 0.0, 0.0}});
  const auto by_range = communication_graph(instance, {.comm_range = 1.5});
  EXPECT_EQ(by_range, (std::vector<std::vector<int>>{{1}, {0, 2}, {1}, {}}));
  EXPECT_EQ(graph_diameter(by_range), -1);
  const auto linked = communication_graph(instance, {.comm_range = 0.0, .links = std::vector<std::array<int, 2>>{{0, 3}, {3, 1}, {1, 2}, {2, 1}}});
  EXPECT_EQ(linked, (std::vector<std::vector<int>>{{3}, {2, 3}, {1}, {0, 1}}));
  EXPECT_EQ(graph_diameter(linked), 3);
}

TEST(Network, LinksAtAStepLeaveOutRobotsDownAndPartitionedPairs) {
  // Robots 0..4 on a line 1 m apart, robot 2 down; a partition {0, 1} | {3} over steps 5..6.
  std::vector<std::optional<Pose>> poses;
  for (double x : {0.0, 1.0, 2.0, 3.0, 4.0}) poses.push_back(Pose{x, 0.0, 0.0});
  poses[2].reset();
  ScenarioCommunication radio;
  radio.radio.comm_range = 2.0;
  radio.partitions.push_back({.from_step = 5, .to_step = 7, .groups = {{0, 1}, {3}}});
  using Links = std::vector<std::array<int, 2>>;
  EXPECT_EQ(links_at(radio, poses, 4), (Links{{0, 1}, {1, 3}, {3, 4}})) << "in range, robot 2 down";
  EXPECT_EQ(links_at(radio, poses, 5), (Links{{0, 1}, {3, 4}})) << "robot 4 is in no group: keeps its link";
  EXPECT_EQ(links_at(radio, poses, 7), links_at(radio, poses, 4)) << "to_step is healed";
  // Explicit links, either way round and twice, are each listed once, lower robot first.
  ScenarioCommunication linked;
  linked.radio.links = Links{{4, 0}, {0, 4}, {1, 2}, {3, 1}};
  EXPECT_EQ(links_at(linked, poses, 1), (Links{{0, 4}, {1, 3}}));
  EXPECT_EQ(neighbours_over(links_at(linked, poses, 1), 5), (std::vector<std::vector<int>>{{4}, {3}, {}, {1}, {0}}));
}

}  // namespace
}  // namespace mrtt
