#include "mrtt/sim/world.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <utility>

#include "portable_random.hpp"

namespace mrtt {

namespace {

Eigen::Matrix2d cholesky_factor(const Eigen::Matrix2d& covariance) { return covariance.llt().matrixL(); }

/// A draw from N(0, L Lᵀ).
Eigen::Vector2d gaussian(detail::PortableRandom& random, const Eigen::Matrix2d& cholesky) {
  const double a = random.normal(), b = random.normal();
  return cholesky * Eigen::Vector2d(a, b);
}

/// The first draws of the world's stream.
std::vector<Estimate> draw_initial_estimates(const Scenario& scenario, detail::PortableRandom& random) {
  std::vector<Estimate> estimates;
  for (std::size_t j = 0; j < scenario.world.targets.size(); ++j) {
    const TargetPrior& given = prior(scenario, j);
    // The error is drawn even when it is given, so that giving one target its error leaves
    // every other target's draw, and the rest of the run's noise, as it was.
    const Eigen::Vector2d drawn = gaussian(random, cholesky_factor(given.covariance));
    estimates.push_back({scenario.world.targets[j].position + given.error.value_or(drawn), given.covariance});
  }
  return estimates;
}

}  // namespace

std::vector<Estimate> initial_estimates(const Scenario& scenario) {
  validate(scenario);
  detail::PortableRandom random(scenario.seed);
  return draw_initial_estimates(scenario, random);
}

std::vector<TeamAssignment> claiming_teams(std::span<const RobotCommand> commands, std::span<const int> formed) {
  std::vector<int> targets(formed.begin(), formed.end()), others;
  for (const RobotCommand& command : commands)
    if (command.status == RobotStatus::assigned && std::ranges::find(targets, command.target) == targets.end())
      others.push_back(command.target);
  std::ranges::sort(others);
  targets.insert(targets.end(), others.begin(), std::unique(others.begin(), others.end()));
  std::vector<TeamAssignment> teams;
  for (const int target : targets) {
    TeamAssignment& team = teams.emplace_back();
    team.target = target;
    for (std::size_t i = 0; i < commands.size(); ++i)
      if (commands[i].status == RobotStatus::assigned && commands[i].target == target)
        team.robots.push_back(static_cast<int>(i)), team.actions.push_back(commands[i].action);
  }
  return teams;
}

struct World::Noise {
  detail::PortableRandom random;
  std::vector<Eigen::Matrix2d> process_factors;  ///< Cholesky factors of the targets' Q
};

World::World(Scenario scenario) : scenario_(std::move(scenario)) {
  validate(scenario_);
  noise_ = std::make_unique<Noise>(Noise{detail::PortableRandom(scenario_.seed), {}});
  for (const RobotSpec& robot : scenario_.fleet.robots) robots_.push_back(robot.pose);
  initial_estimates_ = draw_initial_estimates(scenario_, noise_->random);
  for (const ScenarioTarget& target : scenario_.world.targets) {
    targets_.push_back(target.position);
    noise_->process_factors.push_back(cholesky_factor(target.process_noise));
  }
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::advance(std::span<const Action> actions) {
  ++step_;  // a robot down at the new step neither moves into it nor measures in it
  for (std::size_t i = 0; i < robots_.size() && i < actions.size(); ++i)
    if (up(static_cast<int>(i))) robots_[i] = step_unicycle(robots_[i], actions[i], scenario_.dt, scenario_.fleet.unicycle);
  for (std::size_t j = 0; j < targets_.size(); ++j)
    targets_[j] = propagate(scenario_.world.targets[j].motion, targets_[j], scenario_.dt) +
                  gaussian(noise_->random, noise_->process_factors[j]);
}

std::vector<TargetObservation> World::observe(std::span<const TeamAssignment> teams) {
  std::vector<TargetObservation> observations;
  for (const TeamAssignment& team : teams) {
    const Eigen::Vector2d& truth = targets_[static_cast<std::size_t>(team.target)];
    for (const int robot : team.robots) {
      if (!up(robot)) continue;
      const Pose& pose = robots_[static_cast<std::size_t>(robot)];
      // The plan counted on where the estimate is; what is measured depends on where the target is.
      if (!sensing_region(scenario_, robot).contains(pose, truth)) continue;
      // Additive Gaussian noise of the sensor's variance at the true distance (and bearing), as
      // DESIGN.md §2 models it; a range is not clamped at zero, which would bias the filter.
      const SensorKind sensor = scenario_.fleet.robots[static_cast<std::size_t>(robot)].sensor;
      Measurement z = measure(sensor, pose, truth);
      const Measurement variances = noise_variances(sensor, scenario_.fleet.sensor_noise, pose, truth);
      for (int k = 0; k < z.size(); ++k) z(k) += std::sqrt(variances(k)) * noise_->random.normal();
      if (measures_bearing(sensor)) z(z.size() - 1) = wrap_angle(z(z.size() - 1));
      observations.push_back({time(), team.target, robot, {sensor, pose, z}});
    }
  }
  return observations;
}

}  // namespace mrtt
