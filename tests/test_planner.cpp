// The tracking core's planner against solve() on the instance of the robots that are up.

#include "mrtt/tracking/planner.hpp"

#include <gtest/gtest.h>

#include "mrtt/solve/solve.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/quality/team_quality.hpp"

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
    const Assignment expected = solve(up, {.algorithm = algorithm, .seed = 43});  // seed + step

    ASSERT_EQ(plan.assignment.teams.size(), expected.teams.size());
    EXPECT_DOUBLE_EQ(plan.assignment.value, expected.value);
    for (std::size_t t = 0; t < expected.teams.size(); ++t) {
      const TeamAssignment& got = plan.assignment.teams[t];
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
      EXPECT_NE(std::find(plan.assignment.idle_robots.begin(), plan.assignment.idle_robots.end(), robot),
                plan.assignment.idle_robots.end());
      EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].status, RobotStatus::idle);
      EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].action, idle_action(up, r));
    }
  }
}

TEST(IdleAction, IsTheBestSingleRobotActionForAnyTarget) {
  const Instance step = random_instance({.robots = 4, .targets = 3, .team_size = 1, .seed = 2});
  for (int robot = 0; robot < 4; ++robot) {
    const int chosen = idle_action(step, robot);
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
  EXPECT_TRUE(plan.assignment.teams.empty());
  EXPECT_EQ(plan.assignment.idle_robots, (std::vector<int>{0, 2}));
  EXPECT_EQ(plan.assignment.uncovered_targets, (std::vector<int>{0, 1}));
  EXPECT_EQ(plan.robots[0].status, RobotStatus::idle);
  EXPECT_EQ(plan.robots[1].status, RobotStatus::failed);
}

}  // namespace
}  // namespace mrtt
