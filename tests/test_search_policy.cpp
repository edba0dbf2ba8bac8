// The search policy: the idle robots' choices against a brute force over their actions in
// robot order, and a robot with nothing near heading for the mass.
#include "mrtt/tracking/search_policy.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>
#include <random>

#include "mrtt/quality/team_quality.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/tracking/planner.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

constexpr DetectionModel kFalling{0.9, 0.4};

/// A 10 m × 10 m map with uniform mass and random heavy patches, its actions valued over `horizon` steps.
SearchMap random_map(std::mt19937_64& rng, int horizon = 1, double find_value = 0.0) {
  SearchMap map(10.0, 10.0, {.cell = 0.5, .expected_targets = test::uniform(rng, 0.0, 3.0), .find_value = find_value, .horizon = horizon},
                kFalling);
  for (int k = std::uniform_int_distribution<int>(0, 4)(rng); k > 0; --k) {
    const Eigen::Vector2d low(test::uniform(rng, 0, 9), test::uniform(rng, 0, 9));
    map.add(low, low + Eigen::Vector2d(test::uniform(rng, 0.2, 3), test::uniform(rng, 0.2, 3)), test::uniform(rng, 0.1, 2.0));
  }
  return map;
}

/// The poses of robot `robot`'s action `action` over `horizon` steps, written out: the action's
/// end pose, then on with no turn at its speed.
std::vector<Pose> path_of(const Instance& instance, int robot, int action, int horizon) {
  std::vector<Pose> path{pose_after_action(instance, robot, action)};
  const double v = robot_actions(instance, robot)[static_cast<std::size_t>(action)].v;
  for (int k = 1; k < horizon; ++k) {
    const Pose& last = path.back();
    path.push_back({last.x + v * instance.dt * std::cos(last.theta), last.y + v * instance.dt * std::sin(last.theta), last.theta});
  }
  return path;
}

/// The policy written out: robot after robot, each cell's mass times the chance that one of the
/// looks along the action's path detects a target there (p_D at the action's end pose for a
/// horizon of 1) summed over all cells; the best action (first on ties) unless no cell of half
/// the heaviest mass is in the region of any pose of any action's path, then the action towards
/// the nearest such cell; each choice's look discounts a copy of the map before the next robot
/// chooses.
std::vector<int> brute_force(const Instance& instance, std::span<const int> robots, SearchMap map) {
  std::vector<int> chosen;
  const int cells = map.columns() * map.rows(), horizon = map.settings().horizon;
  for (const int robot : robots) {
    const SensingRegion region = sensing_region(instance, robot);
    const int actions = static_cast<int>(robot_actions(instance, robot).size());
    const double heaviest = *std::max_element(map.masses().begin(), map.masses().end());
    std::vector<double> value(static_cast<std::size_t>(actions), 0.0);
    bool heavy_near = false;
    for (int a = 0; a < actions; ++a) {
      const std::vector<Pose> path = path_of(instance, robot, a, horizon);
      for (int c = 0; c < cells; ++c) {
        const double mass = map.masses()[static_cast<std::size_t>(c)];
        double unseen = 1.0;
        for (const Pose& pose : path) {
          const double p = kFalling.at(pose, region, map.centre(c));
          unseen *= 1.0 - p;
          heavy_near |= p > 0.0 && mass >= 0.5 * heaviest;
        }
        value[static_cast<std::size_t>(a)] += horizon == 1 ? mass * kFalling.at(path[0], region, map.centre(c)) : mass * (1.0 - unseen);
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
  for (int trial = 0; trial < 300; ++trial) {
    Instance instance = test::random_test_instance(rng, std::uniform_int_distribution<int>(1, 6)(rng), 2, 1);
    test::add_random_sensing_limits(rng, instance);
    const int horizon = trial % 2 == 0 ? 1 : std::uniform_int_distribution<int>(2, 6)(rng);
    const SearchMap map = random_map(rng, horizon);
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

/// switch_to_search written out: each round, every assigned robot's gain — find_value times its
/// best search value on the map as it stands, less q(team) − q(team ∖ robot) — from scratch;
/// the largest (the lowest robot on ties) switches if it is positive, and its look discounts
/// the map. Returns the switches; `assignment` is left as they leave it.
std::vector<SearchSwitch> switches_by_full_greedy(const Instance& instance, Assignment& assignment, SearchMap map) {
  const double w = map.settings().find_value;
  std::vector<SearchSwitch> switched;
  for (;;) {
    double best_gain = 0.0;
    int best_robot = -1, best_action = -1;
    for (const TeamAssignment& team : assignment.teams)
      for (std::size_t k = 0; k < team.robots.size(); ++k) {
        std::vector<int> robots = team.robots, actions = team.actions;
        robots.erase(robots.begin() + static_cast<std::ptrdiff_t>(k));
        actions.erase(actions.begin() + static_cast<std::ptrdiff_t>(k));
        const double share = team_quality(instance, team.target, team.robots, team.actions) - team_quality(instance, team.target, robots, actions);
        for (int a = 0, A = static_cast<int>(robot_actions(instance, team.robots[k]).size()); a < A; ++a) {
          const double gain = w * search_value(instance, map, team.robots[k], a) - share;
          if (gain > best_gain || (gain == best_gain && best_robot >= 0 && team.robots[k] < best_robot && gain > 0.0))
            best_gain = gain, best_robot = team.robots[k], best_action = a;
        }
      }
    if (best_robot < 0) return switched;
    switched.push_back({best_robot, best_action});
    map.observe(pose_after_action(instance, best_robot, best_action), sensing_region(instance, best_robot));
    for (auto team = assignment.teams.begin(); team != assignment.teams.end(); ++team) {
      const auto at = std::ranges::find(team->robots, best_robot);
      if (at == team->robots.end()) continue;
      team->actions.erase(team->actions.begin() + (at - team->robots.begin()));
      team->robots.erase(at);
      assignment.idle_robots.push_back(best_robot);
      std::ranges::sort(assignment.idle_robots);
      if (team->robots.empty()) {
        assignment.uncovered_targets.push_back(team->target);
        std::ranges::sort(assignment.uncovered_targets);
        assignment.teams.erase(team);
      } else {
        team->quality = team_quality(instance, team->target, team->robots, team->actions);
      }
      break;
    }
  }
}

TEST(SearchPolicy, SwitchesEqualAFullGreedyAndLeaveNoAssignedRobotWorthMoreSearching) {
  std::mt19937_64 rng(23);
  int with_switches = 0, without = 0, teams_emptied = 0, teams_left_smaller = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const int robots = std::uniform_int_distribution<int>(2, 8)(rng), team_size = std::uniform_int_distribution<int>(1, 2)(rng);
    Instance instance = test::random_test_instance(rng, robots, std::uniform_int_distribution<int>(1, 4)(rng), team_size);
    test::add_random_sensing_limits(rng, instance);
    const SearchMap map = random_map(rng, std::uniform_int_distribution<int>(1, 4)(rng), std::exp(test::uniform(rng, -6.0, 1.0)));
    const Assignment planned = solve(instance, {.algorithm = Algorithm::greedy}).assignment;
    Assignment expected = planned, assignment = planned;
    const std::vector<SearchSwitch> oracle = switches_by_full_greedy(instance, expected, map);
    const std::vector<SearchSwitch> switched = switch_to_search(instance, assignment, map);
    SCOPED_TRACE("trial " + std::to_string(trial));
    ASSERT_EQ(switched.size(), oracle.size());
    for (std::size_t k = 0; k < oracle.size(); ++k) {
      EXPECT_EQ(switched[k].robot, oracle[k].robot);
      EXPECT_EQ(switched[k].action, oracle[k].action);
    }
    EXPECT_EQ(test::teams_of(assignment), test::teams_of(expected));
    EXPECT_EQ(assignment.idle_robots, expected.idle_robots);
    EXPECT_EQ(assignment.uncovered_targets, expected.uncovered_targets);
    double value = 0.0;
    for (const TeamAssignment& team : expected.teams) value += team.quality;
    EXPECT_NEAR(assignment.value, oracle.empty() ? planned.value : value, 1e-12);
    (switched.empty() ? without : with_switches) += 1;
    const int emptied = static_cast<int>(planned.teams.size() - assignment.teams.size());
    teams_emptied += emptied;
    teams_left_smaller += static_cast<int>(switched.size()) - emptied;
  }
  EXPECT_GT(with_switches, 10);  // every case met
  EXPECT_GT(without, 10);
  EXPECT_GT(teams_emptied, 2);
  EXPECT_GT(teams_left_smaller, 2);
}

TEST(SearchPolicy, WithoutAFindValueNoAssignedRobotSearches) {
  std::mt19937_64 rng(4);
  Instance instance = test::random_test_instance(rng, 6, 3, 1);
  const SearchMap map = random_map(rng);
  Assignment assignment = solve(instance, {.algorithm = Algorithm::greedy}).assignment;
  const Assignment before = assignment;
  EXPECT_TRUE(switch_to_search(instance, assignment, map).empty());
  EXPECT_EQ(test::teams_of(assignment), test::teams_of(before));
  EXPECT_EQ(assignment.value, before.value);
}

}  // namespace
}  // namespace mrtt
