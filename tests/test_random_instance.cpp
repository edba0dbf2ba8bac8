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

}  // namespace
}  // namespace mrtt
