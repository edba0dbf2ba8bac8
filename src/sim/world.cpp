#include "mrtt/sim/world.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>

#include "mrtt/tracking/gating.hpp"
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

std::vector<KnownTarget> known_tracks(const Scenario& scenario, const std::vector<Estimate>& initial) {
  std::vector<KnownTarget> known;
  const std::vector<TargetModel> models = tracker_models(scenario);
  for (std::size_t j = 0; j < scenario.world.targets.size(); ++j)
    if (known_at_start(scenario.world.targets[j])) known.push_back({initial[j], models[j]});
  return known;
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

  /// Whether a target with detection probability `p_d` is detected: a draw only when p_d < 1,
  /// so that a world that detects everything draws as one without detection model.
  bool detected(double p_d) { return p_d >= 1.0 || random.unit() < p_d; }
};

World::World(Scenario scenario) : scenario_(std::move(scenario)) {
  validate(scenario_);
  noise_ = std::make_unique<Noise>(Noise{detail::PortableRandom(scenario_.seed), {}});
  for (const RobotSpec& robot : scenario_.fleet.robots) robots_.push_back(robot.pose);
  initial_estimates_ = draw_initial_estimates(scenario_, noise_->random);
  truth_ = scenario_.world.targets;
  for (const ScenarioTarget& target : truth_) {
    targets_.push_back(target.position);
    noise_->process_factors.push_back(cholesky_factor(target.process_noise));
  }
}

World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::advance(std::span<const Action> actions) {
  const double before = time();
  ++step_;  // a robot down at the new step neither moves into it nor measures in it
  for (std::size_t i = 0; i < robots_.size() && i < actions.size(); ++i)
    if (up(static_cast<int>(i))) robots_[i] = step_unicycle(robots_[i], actions[i], scenario_.dt, scenario_.fleet.unicycle);
  for (std::size_t j = 0; j < targets_.size(); ++j)
    if (mrtt::alive(truth_[j], before) && alive(static_cast<int>(j)))
      targets_[j] = propagate(truth_[j].motion, targets_[j], scenario_.dt) + gaussian(noise_->random, noise_->process_factors[j]);
  if (!scenario_.world.births) return;
  const BirthProcess& births = *scenario_.world.births;
  for (int born = noise_->random.poisson(births.rate * scenario_.dt); born > 0; --born) {
    ScenarioTarget target{.motion = births.motion, .process_noise = births.process_noise, .birth = time()};
    for (int axis = 0; axis < 2; ++axis) target.position(axis) = noise_->random.uniform(births.low(axis), births.high(axis));
    if (births.lifetime) target.death = time() + *births.lifetime;
    truth_.push_back(target);
    targets_.push_back(target.position);
    noise_->process_factors.push_back(cholesky_factor(target.process_noise));
  }
}

std::vector<TargetObservation> World::observe(std::span<const TeamAssignment> teams) {
  std::vector<TargetObservation> observations;
  const DetectionModel& detection = scenario_.world.detection;
  const auto measure_target = [&](int robot, int target) {
    const Eigen::Vector2d& truth = targets_[static_cast<std::size_t>(target)];
    const Pose& pose = robots_[static_cast<std::size_t>(robot)];
    // The plan counted on where the estimate is; what is measured depends on where the target is.
    const SensingRegion region = sensing_region(scenario_, robot);
    if (!alive(target) || !region.contains(pose, truth) || !noise_->detected(detection.at(pose, region, truth))) return;
    // Additive Gaussian noise of the sensor's variance at the true distance (and bearing), as
    // DESIGN.md §2 models it; a range is not clamped at zero, which would bias the filter.
    const SensorKind sensor = scenario_.fleet.robots[static_cast<std::size_t>(robot)].sensor;
    Measurement z = measure(sensor, pose, truth);
    const Measurement variances = noise_variances(sensor, scenario_.fleet.sensor_noise, pose, truth);
    for (int k = 0; k < z.size(); ++k) z(k) += std::sqrt(variances(k)) * noise_->random.normal();
    if (measures_bearing(sensor)) z(z.size() - 1) = wrap_angle(z(z.size() - 1));
    observations.push_back({time(), target, robot, {sensor, pose, z}});
  };
  if (scenario_.fleet.measure == Measure::region) {
    for (int robot = 0; robot < static_cast<int>(robots_.size()); ++robot)
      if (up(robot))
        for (int target = 0; target < static_cast<int>(targets_.size()); ++target) measure_target(robot, target);
    return observations;
  }
  for (const TeamAssignment& team : teams) {
    if (team.target < 0) continue;
    for (const int robot : team.robots)
      if (up(robot)) measure_target(robot, team.target);
  }
  return observations;
}

WorldDetections World::detect(std::span<const TeamAssignment> teams) {
  const std::vector<TargetObservation> observations = observe(teams);
  WorldDetections out;
  std::vector<int> scan_of(robots_.size(), -1);
  for (int robot = 0; robot < static_cast<int>(robots_.size()); ++robot) {
    if (!up(robot)) continue;
    scan_of[static_cast<std::size_t>(robot)] = static_cast<int>(out.scans.size());
    out.scans.push_back({robot, robots_[static_cast<std::size_t>(robot)],
                         scenario_.fleet.robots[static_cast<std::size_t>(robot)].sensor, sensing_region(scenario_, robot), {}});
    out.sources.emplace_back();
  }
  for (const TargetObservation& observation : observations) {
    const auto scan = static_cast<std::size_t>(scan_of[static_cast<std::size_t>(observation.robot)]);
    out.scans[scan].detections.push_back(observation.observation.value);
    out.sources[scan].push_back(observation.target);
  }
  // Clutter, uniform over each scan's measurement space: range on [0, r_max], relative bearing
  // on the field of view.
  const double rate = scenario_.world.clutter_rate;
  for (std::size_t k = 0; k < out.scans.size() && rate > 0.0; ++k) {
    Scan& scan = out.scans[k];
    const double range = std::isfinite(scan.region.max_range) ? scan.region.max_range : scenario_.world.clutter_range;
    for (int n = noise_->random.poisson(rate); n > 0; --n) {
      Detection z(measurement_size(scan.sensor));
      int row = 0;
      if (measures_range(scan.sensor)) z(row++) = noise_->random.uniform(0.0, range);
      if (measures_bearing(scan.sensor)) z(row++) = wrap_angle(noise_->random.uniform(-0.5 * scan.region.fov, 0.5 * scan.region.fov));
      scan.detections.push_back(z);
      out.sources[k].push_back(-1);
      ++out.clutter;
    }
  }
  return out;
}

int World::target_near(const Estimate& estimate, double gate_probability) const {
  const double gate = chi_square_quantile(gate_probability, 2);
  const Eigen::Matrix2d information = estimate.covariance.inverse();
  int nearest = -1;
  double best = gate;
  for (int j = 0; j < static_cast<int>(targets_.size()); ++j) {
    if (!alive(j)) continue;
    const Eigen::Vector2d d = targets_[static_cast<std::size_t>(j)] - estimate.mean;
    if (const double d2 = d.dot(information * d); d2 <= best) best = d2, nearest = j;
  }
  return nearest;
}

}  // namespace mrtt
