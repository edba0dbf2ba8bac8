// The decentralized closed loop's planning step: every robot carries out its own decision, and
// what does not fit the fleet is refused.

#include "mrtt/sim/radio_plan.hpp"

#include <gtest/gtest.h>

#include <array>

#include "mrtt/problem/random_instance.hpp"
#include "mrtt/solve/solve.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(RadioPlan, EveryRobotCarriesOutItsOwnDecision) {
  // Two pairs that cannot hear each other, one target: each pair claims it. The assignment keeps
  // one team; the other pair cannot know that, so it goes for the target too.
  Instance fleet = random_instance({.robots = 4, .targets = 1, .team_size = 2, .seed = 3});
  const std::vector<Estimate> targets = fleet.targets;
  Planner planner(fleet, {.algorithm = Algorithm::distributed_greedy});
  std::vector<std::optional<Pose>> poses;
  for (const RobotSpec& robot : fleet.robots) poses.emplace_back(robot.pose);
  const std::vector<std::vector<Estimate>> beliefs(4, targets);
  const Plan plan = plan_over_radio(planner, 1, poses, beliefs, Communication{.links = {{{0, 1}, {2, 3}}}}).plan;
  ASSERT_EQ(plan.result.assignment.teams.size(), 1u);
  ASSERT_TRUE(plan.result.network);
  EXPECT_EQ(plan.result.network->duplicated_robots.size(), 2u);
  for (const std::array<int, 2> pair : {std::array{0, 1}, std::array{2, 3}}) {
    // What the pair would do alone: its own best team, the one a lone pair's planner finds.
    Instance alone = fleet;
    alone.robots = {fleet.robots[static_cast<std::size_t>(pair[0])], fleet.robots[static_cast<std::size_t>(pair[1])]};
    const Assignment own = solve(alone, {.algorithm = Algorithm::greedy}).assignment;
    ASSERT_EQ(own.teams.size(), 1u);
    for (std::size_t k = 0; k < 2; ++k) {
      const RobotCommand& command = plan.robots[static_cast<std::size_t>(pair[k])];
      EXPECT_EQ(command.status, RobotStatus::assigned) << "robot " << pair[k];
      EXPECT_EQ(command.target, 0);
      EXPECT_EQ(command.action, own.teams[0].actions[k]) << "robot " << pair[k];
    }
  }
}

TEST(RadioPlan, RejectsBeliefsAndLinksThatDoNotFitTheFleet) {
  const Instance fleet = random_instance({.robots = 3, .targets = 2, .team_size = 1, .seed = 2});
  Planner planner(fleet, {.algorithm = Algorithm::gather});
  std::vector<std::optional<Pose>> poses;
  for (const RobotSpec& robot : fleet.robots) poses.emplace_back(robot.pose);
  const std::vector<std::vector<Estimate>> beliefs(3, fleet.targets);
  const auto where = [&](std::span<const std::vector<Estimate>> b, const Communication& radio) -> std::string {
    return test::where_refused([&] { plan_over_radio(planner, 1, poses, b, radio); });
  };
  EXPECT_EQ(where(std::span(beliefs).first(2), {}), "beliefs") << "one list per fleet robot";
  std::vector<std::vector<Estimate>> short_one = beliefs;
  short_one[2].pop_back();
  EXPECT_EQ(where(short_one, {}), "beliefs[2]");
  EXPECT_EQ(where(beliefs, {.links = {{{0, 1}, {1, 3}}}}), "communication.links[1]") << "robot 3 is not in the fleet";
  EXPECT_EQ(where(beliefs, {.links = {{{0, 1}, {1, 2}}}}), "accepted");
}

}  // namespace
}  // namespace mrtt
