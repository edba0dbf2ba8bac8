#include "mrtt/problem/random_instance.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "mrtt/error.hpp"
#include "portable_random.hpp"

namespace mrtt {

double world_side(const RandomInstanceOptions& options) {
  if (!options.robot_density) return options.world;
  return std::sqrt(static_cast<double>(options.robots) / *options.robot_density);
}

Instance random_instance(const RandomInstanceOptions& options) {
  if (options.robots < 0) throw InvalidInput("robots", "must be >= 0");
  if (options.targets < 0) throw InvalidInput("targets", "must be >= 0");
  if (!(options.world > 0.0)) throw InvalidInput("world", "must be > 0");
  if (options.robot_density && !(*options.robot_density > 0.0 && std::isfinite(*options.robot_density)))
    throw InvalidInput("robot_density", "must be a finite number > 0, got " + std::to_string(*options.robot_density));
  if (options.robot_density && options.robots == 0)  // the side √(robots / density) would be 0
    throw InvalidInput("robots", "must be >= 1 when a robot density sets the world's side");
  if (!(options.max_range > 0.0)) throw InvalidInput("max_range", "must be > 0 (inf: unlimited)");
  const double world = world_side(options);
  std::vector<SensorKind> sensors = options.sensors;
  if (sensors.empty()) sensors = {options.team_size == 1 ? SensorKind::range_bearing : SensorKind::range};

  Instance instance;
  instance.team_size = options.team_size;
  instance.dt = 0.5;
  instance.metric = Metric::trace;
  instance.actions = paper_actions();
  instance.sensor_noise = {{1e-4, 0.1}, {1e-4, 0.1}};
  instance.sensing.max_range = options.max_range;

  detail::PortableRandom random(options.seed);
  constexpr double pi = std::numbers::pi;
  for (int i = 0; i < options.robots; ++i) {
    RobotSpec robot;
    robot.pose.x = random.uniform(0.0, world);
    robot.pose.y = random.uniform(0.0, world);
    robot.pose.theta = pi - 2.0 * pi * random.unit();  // (−π, π]
    robot.sensor = sensors.size() == 1 ? sensors.front() : sensors[random.below(sensors.size())];
    instance.robots.push_back(robot);
  }
  for (int j = 0; j < options.targets; ++j) {
    const Eigen::Vector2d truth(random.uniform(0.0, world), random.uniform(0.0, world));
    const Eigen::Vector2d error(random.uniform(-0.3, 0.3), random.uniform(-0.3, 0.3));
    instance.targets.push_back({truth + error, 2.1 * Eigen::Matrix2d::Identity()});
  }
  validate(instance);
  return instance;
}

std::vector<SensorKind> parse_sensor_choice(std::string_view name, const std::string& where) {
  if (name == "default") return {};
  if (name == "mixed") return {SensorKind::range, SensorKind::bearing, SensorKind::range_bearing};
  if (const std::optional<SensorKind> kind = parse_sensor_kind(name)) return {*kind};
  throw InvalidInput(where, "unknown sensor \"" + std::string(name) +
                                "\" (range, bearing, range_bearing, mixed or default)");
}

}  // namespace mrtt
