#include "mrtt/model/robot.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

namespace mrtt {
namespace {

TEST(Robot, UnicycleStepMatchesReference) {
  std::ifstream file(MRTT_REFERENCE_DIR "/models.json");
  if (!file) GTEST_SKIP() << "no reference models.json";
  const auto models = nlohmann::json::parse(file);
  ASSERT_FALSE(models["unicycle"].empty());
  for (const auto& c : models["unicycle"]) {
    const Pose pose{c["pose"][0], c["pose"][1], c["pose"][2]};
    const Pose next = step_unicycle(pose, {c["action"][0], c["action"][1]}, c["dt"]);
    EXPECT_NEAR(next.x, c["next"][0].get<double>(), 1e-12);
    EXPECT_NEAR(next.y, c["next"][1].get<double>(), 1e-12);
    EXPECT_NEAR(next.theta, c["next"][2].get<double>(), 1e-12);
  }
}

TEST(Robot, UnicycleMovesAlongHeadingThenTurns) {
  const Pose next = step_unicycle({1.0, 2.0, 0.5}, {2.0, -0.4}, 0.25);
  EXPECT_DOUBLE_EQ(next.x, 1.0 + 0.5 * std::cos(0.5));
  EXPECT_DOUBLE_EQ(next.y, 2.0 + 0.5 * std::sin(0.5));
  EXPECT_DOUBLE_EQ(next.theta, 0.5 - 0.1);
}

TEST(Robot, TurnThenMoveTranslatesAlongTheNewHeading) {
  const Pose next = step_unicycle({1.0, 2.0, 0.5}, {2.0, -0.4}, 0.25, UnicycleOrder::turn_then_move);
  EXPECT_DOUBLE_EQ(next.x, 1.0 + 0.5 * std::cos(0.4));
  EXPECT_DOUBLE_EQ(next.y, 2.0 + 0.5 * std::sin(0.4));
  EXPECT_DOUBLE_EQ(next.theta, 0.5 - 0.1);
  EXPECT_EQ(parse_unicycle_order(to_string(UnicycleOrder::turn_then_move)), UnicycleOrder::turn_then_move);
  EXPECT_EQ(parse_unicycle_order("move_then_turn"), UnicycleOrder::move_then_turn);
  EXPECT_FALSE(parse_unicycle_order("turn"));
}

TEST(Robot, ActionGridIsSpeedMajor) {
  const auto grid = action_grid(std::vector{0.0, 1.5, -1.5}, std::vector{0.0, 0.7, -0.7});
  EXPECT_EQ(paper_actions().size(), grid.size());
  ASSERT_EQ(grid.size(), 9u);
  EXPECT_EQ(grid[1].v, 0.0);
  EXPECT_EQ(grid[1].omega, 0.7);
  EXPECT_EQ(grid[3].v, 1.5);
  EXPECT_EQ(grid[3].omega, 0.0);
  EXPECT_EQ(grid[8].v, -1.5);
  EXPECT_EQ(grid[8].omega, -0.7);
  EXPECT_TRUE(action_grid(std::vector<double>{}, std::vector{1.0}).empty());
}

}  // namespace
}  // namespace mrtt
