#include "mrtt/decentralized/network.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "mrtt/assign/greedy.hpp"
#include "mrtt/error.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

enum class Shape { chain, star, random_tree, random_connected };

/// Links of a connected graph of `robots` robots, robots numbered at random along it.
std::vector<std::array<int, 2>> connected_links(std::mt19937_64& rng, int robots, Shape shape) {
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

/// Checks that `plan` is feasible and that its network report matches an independent recount.
void expect_feasible(const Instance& instance, const Assignment& plan) {
  ASSERT_TRUE(plan.network);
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
  const NetworkReport& report = *plan.network;
  for (const auto* list : {&report.duplicated_robots, &report.undecided_robots, &report.unmatched_robots})
    for (int r : *list) EXPECT_FALSE(busy.count(r)) << "robot " << r << " reported and in a team";
  EXPECT_LE(report.evaluations_max, report.evaluations_total);
  EXPECT_LE(report.deliveries, report.broadcasts * static_cast<std::int64_t>(instance.robots.size()));
}

TEST(Network, GatherIsTheCentralizedGreedyOnConnectedLosslessGraphs) {
  std::mt19937_64 rng(16);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3, M = 1 + trial % 4;
    const int N = std::max(n, n * M + (trial / 3) % 3 - 1);
    const Metric metric = static_cast<Metric>(trial % 3);
    const Instance instance = test::random_test_instance(rng, N, M, n, metric);
    Communication radio;
    radio.links = connected_links(rng, N, static_cast<Shape>(trial % 4));
    const Assignment centralized = greedy(build_quality_table(instance));
    const Assignment plan = run_network(instance, Algorithm::gather, radio);
    expect_feasible(instance, plan);
    ASSERT_EQ(plan.teams.size(), centralized.teams.size()) << "trial " << trial;
    for (std::size_t k = 0; k < plan.teams.size(); ++k) {
      EXPECT_EQ(plan.teams[k].target, centralized.teams[k].target);
      EXPECT_EQ(plan.teams[k].robots, centralized.teams[k].robots);
      EXPECT_EQ(plan.teams[k].actions, centralized.teams[k].actions);
      EXPECT_EQ(plan.teams[k].quality, centralized.teams[k].quality);
    }
    EXPECT_EQ(plan.value, centralized.value);
    EXPECT_LE(plan.network->rounds, plan.network->diameter + 1);
  }
}

}  // namespace
}  // namespace mrtt
