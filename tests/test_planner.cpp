// The tracking core's planner against solve() on the instance of the robots that are up.

#include "mrtt/tracking/planner.hpp"

#include <gtest/gtest.h>

#include <array>

#include "mrtt/error.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/tracking/search_policy.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Planner, PlansTheRobotsUpAsSolveDoesAndMapsThemBack) {
  for (const Algorithm algorithm : {Algorithm::greedy, Algorithm::optimal, Algorithm::random}) {
    const Instance step = random_instance({.robots = 9, .targets = 3, .team_size = 2, .seed = 5});
    Planner planner(step, {.algorithm = algorithm, .seed = 40});
    std::vector<std::optional<Pose>> poses;
    Instance up = step;
    up.robots.clear();
    std::vector<int> fleet_index;
    for (int i = 0; i < 9; ++i) {
      if (i == 2 || i == 5) {
        poses.emplace_back();
        continue;
      }
      poses.emplace_back(step.robots[static_cast<std::size_t>(i)].pose);
      up.robots.push_back(step.robots[static_cast<std::size_t>(i)]);
      fleet_index.push_back(i);
    }
    const Plan plan = planner.plan(3, poses, step.targets);
    const Assignment expected = solve(up, {.algorithm = algorithm, .seed = 43}).assignment;  // seed + step

    ASSERT_EQ(plan.result.assignment.teams.size(), expected.teams.size());
    EXPECT_DOUBLE_EQ(plan.result.assignment.value, expected.value);
    for (std::size_t t = 0; t < expected.teams.size(); ++t) {
      const TeamAssignment& got = plan.result.assignment.teams[t];
      EXPECT_EQ(got.target, expected.teams[t].target);
      for (std::size_t k = 0; k < got.robots.size(); ++k) {
        const int robot = fleet_index[static_cast<std::size_t>(expected.teams[t].robots[k])];
        EXPECT_EQ(got.robots[k], robot);
        EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].status, RobotStatus::assigned);
        EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].action, expected.teams[t].actions[k]);
        EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].target, got.target);
      }
    }
    EXPECT_EQ(plan.robots[2].status, RobotStatus::failed);
    EXPECT_EQ(plan.robots[5].action, -1);
    for (const int r : expected.idle_robots) {
      const int robot = fleet_index[static_cast<std::size_t>(r)];
      EXPECT_NE(std::find(plan.result.assignment.idle_robots.begin(), plan.result.assignment.idle_robots.end(), robot),
                plan.result.assignment.idle_robots.end());
      EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].status, RobotStatus::idle);
      EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].action, idle_action(up, r, expected.uncovered_targets));
    }
  }
}

TEST(IdleAction, IsTheBestSingleRobotActionForAnyTarget) {
  const Instance step = random_instance({.robots = 4, .targets = 3, .team_size = 1, .seed = 2});
  for (int robot = 0; robot < 4; ++robot) {
    const int chosen = idle_action(step, robot, {});
    double best = -1.0, of_chosen = -1.0;
    for (int a = 0; a < static_cast<int>(robot_actions(step, robot).size()); ++a)
      for (int j = 0; j < 3; ++j) {
        const double q = team_quality(step, j, std::span(&robot, 1), std::span(&a, 1));
        best = std::max(best, q);
        if (a == chosen) of_chosen = std::max(of_chosen, q);
      }
    EXPECT_EQ(of_chosen, best) << "robot " << robot;
  }
}

TEST(Planner, WithTooFewRobotsUpEveryoneIsIdleAndNoTargetCovered) {
  const Instance step = random_instance({.robots = 4, .targets = 2, .team_size = 3, .seed = 1});
  Planner planner(step);
  const std::vector<std::optional<Pose>> poses{step.robots[0].pose, std::nullopt, step.robots[2].pose, std::nullopt};
  const Plan plan = planner.plan(1, poses, step.targets);
  EXPECT_TRUE(plan.result.assignment.teams.empty());
  EXPECT_EQ(plan.result.assignment.idle_robots, (std::vector<int>{0, 2}));
  EXPECT_EQ(plan.result.assignment.uncovered_targets, (std::vector<int>{0, 1}));
  EXPECT_EQ(plan.robots[0].status, RobotStatus::idle);
  EXPECT_EQ(plan.robots[1].status, RobotStatus::failed);
}

/// One robot at the origin facing +x, sensing 2 m, with the paper's actions, and targets at `means`
/// with covariance `traces[j] / 2 · I`.
Instance out_of_reach(const std::vector<Eigen::Vector2d>& means, const std::vector<double>& traces) {
  Instance step;
  step.actions = paper_actions();
  step.sensing.max_range = 2.0;
  step.robots = {RobotSpec{.pose = {0.0, 0.0, 0.0}}};
  for (std::size_t j = 0; j < means.size(); ++j) step.targets.push_back({means[j], traces[j] / 2 * Eigen::Matrix2d::Identity()});
  return step;
}

/// The closest the robot's actions end to `goal`, computed directly.
double closest_approach(const Instance& step, const Eigen::Vector2d& goal) {
  double closest = std::numeric_limits<double>::infinity();
  for (const Action& action : step.actions) {
    const Pose next = step_unicycle(step.robots[0].pose, action, step.dt);
    closest = std::min(closest, (goal - Eigen::Vector2d(next.x, next.y)).norm());
  }
  return closest;
}

double end_distance(const Instance& step, int action, const Eigen::Vector2d& goal) {
  const Pose next = step_unicycle(step.robots[0].pose, step.actions[static_cast<std::size_t>(action)], step.dt);
  return (goal - Eigen::Vector2d(next.x, next.y)).norm();
}

TEST(IdleAction, WithNothingInReachHeadsForTheNearestUncoveredTarget) {
  // Target 1 is nearest but covered; of the uncovered ones, target 0 is nearer than target 2.
  const Instance step = out_of_reach({{10.0, 0.0}, {0.0, -8.0}, {-12.0, 1.0}}, {2.0, 2.0, 9.0});
  const std::vector<int> uncovered{0, 2};
  const int chosen = idle_action(step, 0, uncovered);
  EXPECT_EQ(end_distance(step, chosen, step.targets[0].mean), closest_approach(step, step.targets[0].mean));
  EXPECT_EQ(step.actions[static_cast<std::size_t>(chosen)].v, 1.5) << "ahead, towards (10, 0)";
  EXPECT_GT(end_distance(step, chosen, step.targets[1].mean), closest_approach(step, step.targets[1].mean));
  // Every target covered: the nearest of all.
  const int any = idle_action(step, 0, {});
  EXPECT_EQ(end_distance(step, any, step.targets[1].mean), closest_approach(step, step.targets[1].mean));
}

TEST(IdleAction, ACoveredTargetInReachDoesNotHoldARobotThatAnUncoveredOneNeeds) {
  const Instance step = out_of_reach({{1.0, 0.0}, {0.0, -10.0}}, {2.0, 2.0});
  const int chosen = idle_action(step, 0, std::vector<int>{1});
  EXPECT_EQ(end_distance(step, chosen, step.targets[1].mean), closest_approach(step, step.targets[1].mean));
  // With target 1 covered too, target 0 (in reach) keeps it: the best single-robot quality.
  const int stays = idle_action(step, 0, {});
  for (int a = 0; a < static_cast<int>(step.actions.size()); ++a)
    EXPECT_LE(team_quality(step, 0, std::vector<int>{0}, std::vector<int>{a}),
              team_quality(step, 0, std::vector<int>{0}, std::vector<int>{stays}));
}

TEST(IdleAction, NearestTiesGoToTheLargestCovarianceTrace) {
  for (const double trace_behind : {1.0, 6.0}) {
    const Instance step = out_of_reach({{10.0, 0.0}, {-10.0, 0.0}}, {2.0, trace_behind});
    const std::vector<int> uncovered{0, 1};
    const int goal = trace_behind > 2.0 ? 1 : 0;
    const int chosen = idle_action(step, 0, uncovered);
    EXPECT_EQ(end_distance(step, chosen, step.targets[static_cast<std::size_t>(goal)].mean),
              closest_approach(step, step.targets[static_cast<std::size_t>(goal)].mean))
        << "trace of the target behind " << trace_behind;
  }
}

TEST(IdleAction, AmongEquallyCloseActionsTheOneThatFacesTheTarget) {
  // 1 m to the robot's left, outside a 0.5 rad field of view whatever it does this step: turning
  // in place ends exactly as close as standing still, and turning left faces it better.
  Instance step = out_of_reach({{0.0, 1.0}}, {2.0});
  step.sensing.fov = 0.5;
  step.actions = {{0.0, 0.0}, {0.0, -0.7}, {0.0, 0.7}};
  EXPECT_EQ(idle_action(step, 0, std::vector<int>{0}), 2);
}

TEST(IdleAction, WithATargetInReachKeepsTheBestSingleRobotQuality) {
  // Target 0 is uncovered and in reach, target 1 uncovered far behind: heading for target 1
  // (the policy without anything in reach) would give target 0 nothing.
  Instance step = out_of_reach({{1.5, 0.0}, {-30.0, 0.0}}, {2.0, 2.0});
  const int chosen = idle_action(step, 0, std::vector<int>{0, 1});
  double best = 0.0;
  for (int a = 0; a < static_cast<int>(step.actions.size()); ++a)
    best = std::max(best, team_quality(step, 0, std::vector<int>{0}, std::vector<int>{a}));
  EXPECT_GT(best, 0.0);
  EXPECT_EQ(team_quality(step, 0, std::vector<int>{0}, std::vector<int>{chosen}), best);
}

TEST(Planner, ARobotWithNothingInReachLooksForAnUncoveredTarget) {
  // Two robots, one target in reach of robot 0 only, one target out of everybody's reach.
  Instance fleet;
  fleet.actions = paper_actions();
  fleet.sensing.max_range = 3.0;
  fleet.robots = {RobotSpec{.pose = {0.0, 0.0, 0.0}}, RobotSpec{.pose = {20.0, 0.0, 0.0}}};
  const std::vector<Estimate> targets{{Eigen::Vector2d(1.0, 1.0), Eigen::Matrix2d::Identity()},
                                      {Eigen::Vector2d(20.0, 15.0), Eigen::Matrix2d::Identity()}};
  Planner planner(fleet);
  std::vector<std::optional<Pose>> poses{fleet.robots[0].pose, fleet.robots[1].pose};
  Instance step = fleet;
  step.targets = targets;
  for (int k = 1; k <= 12; ++k) {  // robot 1 turns towards the target, then drives to it
    const Plan plan = planner.plan(k, poses, targets);
    EXPECT_EQ(plan.robots[0].status, RobotStatus::assigned);
    ASSERT_EQ(plan.robots[1].status, RobotStatus::idle) << "step " << k;
    step.robots[1].pose = *poses[1];
    EXPECT_EQ(plan.robots[1].action, idle_action(step, 1, plan.result.assignment.uncovered_targets));
    for (int i = 0; i < 2; ++i) poses[i] = step_unicycle(*poses[i], planner.action(i, plan.robots[i].action), fleet.dt);
  }
  EXPECT_LT((targets[1].mean - Eigen::Vector2d(poses[1]->x, poses[1]->y)).norm(), 15.0 - 5 * 0.75)
      << "at least five steps' drive closer to the target it looks for";
}

TEST(Planner, WithAFindValueTheAssignedRobotsWorthMoreSearchingSearchAfterTheIdleOnes) {
  std::mt19937_64 rng(6);
  Instance fleet = test::random_test_instance(rng, 8, 5, 1);
  fleet.sensing.max_range = 4.0;  // each look sees a part of the map
  const SearchMap map(10.0, 10.0, {.cell = 0.5, .expected_targets = 3.0, .find_value = 2.0, .horizon = 3}, {0.9, 0.5});
  std::vector<std::optional<Pose>> poses;
  for (const RobotSpec& robot : fleet.robots) poses.emplace_back(robot.pose);
  poses[3].reset();  // down: fleet and instance indices differ
  Planner planner(fleet);
  const Plan plan = planner.plan(2, poses, fleet.targets, &map);

  // The plan without a find value, then switch_to_search on its assignment and the idle robots' looks.
  SearchSettings no_find_value = map.settings();
  no_find_value.find_value = 0.0;
  const SearchMap same_map(10.0, 10.0, no_find_value, {0.9, 0.5});
  Planner plain(fleet);
  const Plan before = plain.plan(2, poses, fleet.targets, &same_map);
  const StepInstance at = step_instance(fleet, poses, fleet.targets);
  SearchMap looked = map;
  std::vector<int> idle;  // instance indices
  for (std::size_t r = 0; r < at.fleet_index.size(); ++r) {
    const RobotCommand& command = before.robots[static_cast<std::size_t>(at.fleet_index[r])];
    if (command.status != RobotStatus::idle) continue;
    idle.push_back(static_cast<int>(r));
    looked.observe(pose_after_action(at.instance, static_cast<int>(r), command.action), sensing_region(at.instance, static_cast<int>(r)));
  }
  Assignment expected = solve(at.instance, {.algorithm = Algorithm::greedy}).assignment;
  const std::vector<SearchSwitch> switched = switch_to_search(at.instance, expected, looked);
  ASSERT_FALSE(switched.empty());
  for (const SearchSwitch& s : switched) {
    const RobotCommand& command = plan.robots[static_cast<std::size_t>(at.fleet_index[static_cast<std::size_t>(s.robot)])];
    EXPECT_EQ(command.status, RobotStatus::idle);
    EXPECT_EQ(command.action, s.action);
  }
  for (const int r : idle) EXPECT_EQ(plan.robots[static_cast<std::size_t>(at.fleet_index[static_cast<std::size_t>(r)])].action,
                                     before.robots[static_cast<std::size_t>(at.fleet_index[static_cast<std::size_t>(r)])].action);
  EXPECT_EQ(plan.result.assignment.teams.size(), expected.teams.size());
  EXPECT_NEAR(plan.result.assignment.value, expected.value, 1e-12);
  for (const TeamAssignment& team : plan.result.assignment.teams)
    for (const int robot : team.robots) EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].status, RobotStatus::assigned);
}

}  // namespace
}  // namespace mrtt
