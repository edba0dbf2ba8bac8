// The search policy: the idle robots' choices against a brute force over their actions in
// robot order, and a robot with nothing near heading for the mass.
#include "mrtt/tracking/search_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

#include "mrtt/tracking/planner.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

constexpr DetectionModel kFalling{0.9, 0.4};

/// A 10 m × 10 m map with uniform mass and random heavy patches.
SearchMap random_map(std::mt19937_64& rng) {
  SearchMap map(10.0, 10.0, {.cell = 0.5, .expected_targets = test::uniform(rng, 0.0, 3.0)}, kFalling);
  for (int k = std::uniform_int_distribution<int>(0, 4)(rng); k > 0; --k) {
    const Eigen::Vector2d low(test::uniform(rng, 0, 9), test::uniform(rng, 0, 9));
    map.add(low, low + Eigen::Vector2d(test::uniform(rng, 0.2, 3), test::uniform(rng, 0.2, 3)), test::uniform(rng, 0.1, 2.0));
  }
  return map;
}

/// The policy written out: robot after robot, each cell's mass times p_D at every action's end
/// pose summed over all cells; the best action (first on ties) unless no cell of half the
/// heaviest mass is in any action's region, then the action towards the nearest such cell; each
/// choice's look discounts a copy of the map before the next robot chooses.
std::vector<int> brute_force(const Instance& instance, std::span<const int> robots, SearchMap map) {
  std::vector<int> chosen;
  const int cells = map.columns() * map.rows();
  for (const int robot : robots) {
    const SensingRegion region = sensing_region(instance, robot);
    const int actions = static_cast<int>(robot_actions(instance, robot).size());
    const double heaviest = *std::max_element(map.masses().begin(), map.masses().end());
    std::vector<double> value(static_cast<std::size_t>(actions), 0.0);
    bool heavy_near = false;
    for (int a = 0; a < actions; ++a) {
      const Pose pose = pose_after_action(instance, robot, a);
      for (int c = 0; c < cells; ++c) {
        const double p = kFalling.at(pose, region, map.centre(c)), mass = map.masses()[static_cast<std::size_t>(c)];
        value[static_cast<std::size_t>(a)] += mass * p;
        heavy_near |= p > 0.0 && mass >= 0.5 * heaviest;
      }
    }
    int action = static_cast<int>(std::max_element(value.begin(), value.end()) - value.begin());
    if (!heavy_near) {
      const Pose& pose = instance.robots[static_cast<std::size_t>(robot)].pose;
      int goal = -1;
      for (int c = 0; c < cells; ++c)
        if (map.masses()[static_cast<std::size_t>(c)] >= 0.5 * heaviest &&
            (goal < 0 || (map.centre(c) - Eigen::Vector2d(pose.x, pose.y)).squaredNorm() <
                             (map.centre(goal) - Eigen::Vector2d(pose.x, pose.y)).squaredNorm()))
          goal = c;
      action = action_towards(instance, robot, map.centre(goal));
    }
    chosen.push_back(action);
    map.observe(pose_after_action(instance, robot, action), region);
  }
  return chosen;
}

TEST(SearchPolicy, ChoicesEqualABruteForceOverTheIdleRobotsInOrder) {
  std::mt19937_64 rng(17);
  int heading = 0, searching = 0;
  for (int trial = 0; trial < 150; ++trial) {
    Instance instance = test::random_test_instance(rng, std::uniform_int_distribution<int>(1, 6)(rng), 2, 1);
    test::add_random_sensing_limits(rng, instance);
    const SearchMap map = random_map(rng);
    if (!(map.total() > 0.0)) continue;
    std::vector<int> idle(instance.robots.size());
    std::iota(idle.begin(), idle.end(), 0);
    std::shuffle(idle.begin(), idle.end(), rng);
    idle.resize(std::uniform_int_distribution<std::size_t>(1, idle.size())(rng));
    const std::vector<int> expected = brute_force(instance, idle, map);
    EXPECT_EQ(search_actions(instance, idle, map, {}), expected) << "trial " << trial;
    for (std::size_t k = 0; k < idle.size(); ++k)
      (search_value(instance, map, idle[k], expected[k]) > 0.0 ? searching : heading) += 1;
  }
  EXPECT_GT(heading, 10);    // both rules are exercised
  EXPECT_GT(searching, 10);
}

TEST(SearchPolicy, TheRobotsBeforeDiscountTheMapTheNextOneChoosesOn) {
  // Two robots at one pose, a heavy patch 2 m ahead and a lighter one beside them: the first
  // drives to the patch; on the map its look has emptied there, the second stays by the other.
  Instance instance;
  instance.dt = 1.0;
  instance.actions = {{0.0, 0.0}, {2.0, 0.0}, {0.0, std::numbers::pi / 2}};
  instance.sensing = {1.0, 2.0 * std::numbers::pi};
  for (int i = 0; i < 2; ++i) instance.robots.push_back({.pose = {5.0, 5.0, 0.0}});
  SearchMap map(10.0, 10.0, {.cell = 0.5}, {});  // p_D = 1: a look empties what it sees
  map.add({6.5, 4.5}, {7.5, 5.5}, 2.0);          // 2 m ahead
  map.add({4.5, 5.5}, {5.5, 6.5}, 1.0);          // beside them: half of it within 1 m at rest
  EXPECT_EQ(search_value(instance, map, 1, 1), 2.0);
  EXPECT_EQ(search_value(instance, map, 1, 0), 0.5);
  EXPECT_EQ(search_actions(instance, std::vector{0, 1}, map, {}), (std::vector{1, 0}));
  EXPECT_EQ(search_actions(instance, std::vector{0}, map, {}), (std::vector{1}));  // alone, each would drive
}

TEST(SearchPolicy, ARobotWithNothingNearHeadsForTheMassInsteadOfCircling) {
  Instance instance;
  instance.dt = 0.5;
  instance.actions = action_grid(std::vector{0.0, 1.5}, std::vector{0.0, 0.8, -0.8});
  instance.sensing = {1.0, 2.0 * std::numbers::pi};
  instance.robots.push_back({.pose = {1.0, 1.0, 2.5}});  // facing away
  SearchMap map(20.0, 20.0, {.cell = 1.0}, kFalling);
  map.add({15.0, 15.0}, {18.0, 18.0}, 4.0);
  const Eigen::Vector2d patch(15.5, 15.5);  // the nearest of its cells
  double distance = (patch - Eigen::Vector2d(1.0, 1.0)).norm();
  for (int step = 0; step < 60; ++step) {
    const int action = search_actions(instance, std::vector{0}, map, {})[0];
    EXPECT_EQ(search_value(instance, map, 0, action), 0.0);
    instance.robots[0].pose = pose_after_action(instance, 0, action);
    const double now = (patch - Eigen::Vector2d(instance.robots[0].pose.x, instance.robots[0].pose.y)).norm();
    EXPECT_LT(now, distance + 1e-9) << "step " << step;  // never away from it
    distance = now;
    if (distance < 2.5) break;
  }
  EXPECT_LT(distance, 2.5);  // got there: 60 steps of 0.75 m cover the 20.5 m
}

TEST(SearchPolicy, OnAnEmptyMapARobotTakesTheIdlePolicysAction) {
  std::mt19937_64 rng(3);
  Instance instance = test::random_test_instance(rng, 3, 2, 1);
  test::add_random_sensing_limits(rng, instance);
  const SearchMap empty(10.0, 10.0, {.cell = 1.0}, kFalling);
  const std::vector<int> uncovered = {1};
  EXPECT_EQ(search_actions(instance, std::vector{2, 0}, empty, uncovered),
            (std::vector{idle_action(instance, 2, uncovered), idle_action(instance, 0, uncovered)}));
}

}  // namespace
}  // namespace mrtt
