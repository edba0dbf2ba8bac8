#include "mrtt/problem/random_instance.hpp"

#include <gtest/gtest.h>

#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"

namespace mrtt {
namespace {

TEST(RandomInstance, SameSeedSameInstanceOtherSeedOtherInstance) {
  const RandomInstanceOptions options{.robots = 8, .targets = 4, .team_size = 2, .seed = 42};
  EXPECT_EQ(instance_to_json(random_instance(options)), instance_to_json(random_instance(options)));
  RandomInstanceOptions other = options;
  other.seed = 43;
  EXPECT_NE(instance_to_json(random_instance(options)), instance_to_json(random_instance(other)));
}

TEST(RandomInstance, DrawnLikeThePapersComparison) {
  const Instance instance = random_instance({.robots = 200, .targets = 200, .team_size = 1, .seed = 7, .world = 20});
  EXPECT_EQ(instance.actions.size(), 9u);
  EXPECT_EQ(instance.dt, 0.5);
  EXPECT_EQ(instance.sensor_noise.range.base, 1e-4);
  EXPECT_EQ(instance.sensor_noise.bearing.per_meter, 0.1);
  for (const RobotSpec& r : instance.robots) {
    EXPECT_EQ(r.sensor, SensorKind::range_bearing);
    EXPECT_TRUE(r.pose.x >= 0 && r.pose.x < 20 && r.pose.y >= 0 && r.pose.y < 20);
    EXPECT_TRUE(r.pose.theta > -std::numbers::pi && r.pose.theta <= std::numbers::pi);
    EXPECT_TRUE(r.actions.empty());
  }
  for (const Estimate& t : instance.targets) {
    EXPECT_EQ(t.covariance, 2.1 * Eigen::Matrix2d::Identity());
    EXPECT_TRUE(t.mean.x() > -0.3 && t.mean.x() < 20.3);
  }
  EXPECT_EQ(random_instance({.robots = 4, .targets = 2, .team_size = 2}).robots[0].sensor, SensorKind::range);
}

TEST(RandomInstance, MixedSensorsUseEveryKind) {
  const Instance instance = random_instance(
      {.robots = 60, .targets = 1, .team_size = 1, .sensors = {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}});
  int count[3] = {0, 0, 0};
  for (const RobotSpec& r : instance.robots) ++count[static_cast<int>(r.sensor)];
  EXPECT_GT(count[0], 5);
  EXPECT_GT(count[1], 5);
  EXPECT_GT(count[2], 5);
}

TEST(RandomInstance, RejectsImpossibleRequests) {
  EXPECT_THROW(random_instance({.robots = 1, .targets = 1, .team_size = 2}), InvalidInput);
  EXPECT_THROW(random_instance({.robots = 4, .targets = 1, .team_size = 0}), InvalidInput);
  EXPECT_THROW(random_instance({.robots = 4, .targets = 1, .team_size = 1, .world = 0}), InvalidInput);
}

TEST(RandomInstance, SensorChoiceSpellings) {
  EXPECT_EQ(parse_sensor_choice("default", "sensor"), std::vector<SensorKind>{});
  EXPECT_EQ(parse_sensor_choice("mixed", "sensor"),
            (std::vector{SensorKind::range, SensorKind::bearing, SensorKind::range_bearing}));
  EXPECT_EQ(parse_sensor_choice("bearing", "sensor"), std::vector{SensorKind::bearing});
  try {
    parse_sensor_choice("sonar", "--sensor");
    FAIL();
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.where(), "--sensor");
    EXPECT_NE(error.problem().find("\"sonar\""), std::string::npos) << error.what();
  }
}

TEST(RandomInstance, DensityGivesTheWorldSideAndTheRangeIsShared) {
  const RandomInstanceOptions by_density{.robots = 250, .targets = 100, .seed = 4, .robot_density = 1000.0 / 160000.0, .max_range = 15.0};
  EXPECT_DOUBLE_EQ(world_side(by_density), 200.0);  // 250 robots at 1,000 per 400 m × 400 m
  RandomInstanceOptions by_side = by_density;
  by_side.robot_density.reset();
  by_side.world = 200.0;
  const Instance a = random_instance(by_density), b = random_instance(by_side);
  EXPECT_EQ(instance_to_json(a), instance_to_json(b));
  EXPECT_EQ(a.sensing.max_range, 15.0);
  double largest = 0.0;
  for (const RobotSpec& robot : a.robots) largest = std::max({largest, robot.pose.x, robot.pose.y});
  EXPECT_GT(largest, 190.0);
  EXPECT_LE(largest, 200.0);
  EXPECT_THROW(random_instance({.robot_density = 0.0}), InvalidInput);
  EXPECT_THROW(random_instance({.max_range = -1.0}), InvalidInput);
}

}  // namespace
}  // namespace mrtt
