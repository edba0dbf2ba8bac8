#include "mrtt/problem/instance.hpp"

#include <cmath>
#include <concepts>
#include <limits>
#include <numbers>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt {

std::span<const Action> robot_actions(const RobotSpec& robot, std::span<const Action> shared) {
  return robot.actions.empty() ? shared : std::span<const Action>(robot.actions);
}

namespace {

// A field's name reaches the checks as a string or as a callable that spells it out, so that
// checking a valid instance builds no strings (naming every field of 10⁵ targets took longer than
// building their sparse quality table's reach lists).
std::string spelled(const std::string& name) { return name; }
template <std::invocable Name>
std::string spelled(const Name& name) {
  return name();
}
/// The name parent + suffix, spelled out when called.
template <class Name>
auto field(const Name& parent, const char* suffix) {
  return [&parent, suffix] { return spelled(parent) + suffix; };
}

std::string indexed(const std::string& array, std::size_t i) { return array + "[" + std::to_string(i) + "]"; }

template <class Name>
void require_finite(double value, const Name& where) {
  if (!std::isfinite(value)) throw InvalidInput(spelled(where), "not a finite number");
}

template <class Name>
void validate_actions(const std::vector<Action>& actions, const Name& where) {
  for (std::size_t k = 0; k < actions.size(); ++k) {
    require_finite(actions[k].v, [&] { return indexed(spelled(where), k) + "[0]"; });
    require_finite(actions[k].omega, [&] { return indexed(spelled(where), k) + "[1]"; });
  }
}

void validate_noise(const DistanceNoise& noise, const std::string& where) {
  require_finite(noise.base, where + ".base");
  require_finite(noise.per_meter, where + ".per_meter");
  require_finite(noise.per_radian, where + ".per_radian");
  if (noise.base < 0.0) throw InvalidInput(where + ".base", "must be >= 0, got " + std::to_string(noise.base));
  if (noise.per_meter < 0.0)
    throw InvalidInput(where + ".per_meter", "must be >= 0, got " + std::to_string(noise.per_meter));
  if (noise.per_radian < 0.0)
    throw InvalidInput(where + ".per_radian", "must be >= 0, got " + std::to_string(noise.per_radian));
  if (noise.base == 0.0 && noise.per_meter == 0.0)
    throw InvalidInput(where, "base and per_meter are both 0 (noise-free sensors give infinite information)");
}

template <class Name>
void validate_max_range(double max_range, const Name& where) {
  if (std::isnan(max_range) || max_range == -std::numeric_limits<double>::infinity())
    throw InvalidInput(spelled(where), "not a number, nor inf (unlimited)");
  if (max_range <= 0.0) throw InvalidInput(spelled(where), "must be > 0, got " + std::to_string(max_range));
}

template <class Name>
void validate_fov(double fov, const Name& where) {
  require_finite(fov, where);
  if (fov <= 0.0) throw InvalidInput(spelled(where), "must be > 0, got " + std::to_string(fov));
  if (fov > 2.0 * std::numbers::pi)
    throw InvalidInput(spelled(where), "must be at most 2π = 6.283185307179586 (the full circle), got " + std::to_string(fov));
}

template <class Name>
void validate_probability(double p, const Name& where) {  // in (0, 1]; NaN fails
  if (!(p > 0.0 && p <= 1.0)) throw InvalidInput(spelled(where), "must be in (0, 1], got " + std::to_string(p));
}

template <class Name>
void validate_edge_probability(double p, double max_range, const Name& where) {
  validate_probability(p, where);
  if (!std::isfinite(max_range))
    throw InvalidInput(spelled(where), "needs a finite max_range (p_D falls from detection_probability to p_edge over it)");
}

bool valid_detection(const DetectionModel& detection, double max_range) {
  const double edge = detection.edge_probability;
  return detection.probability > 0.0 && detection.probability <= 1.0 &&
         (std::isnan(edge) || (edge > 0.0 && edge <= 1.0 && std::isfinite(max_range)));
}

template <class Name>
void check_covariance(const Eigen::Matrix2d& covariance, const Name& where) {
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c)
      require_finite(covariance(r, c), [&] { return spelled(where) + "[" + std::to_string(r) + "][" + std::to_string(c) + "]"; });
  const double a = covariance(0, 0), b = covariance(0, 1), c = covariance(1, 1);
  const double scale = std::abs(a) + std::abs(c) + std::abs(b);
  if (std::abs(b - covariance(1, 0)) > 1e-9 * scale) throw InvalidInput(spelled(where), "not symmetric");
  if (!(a > 0.0 && a * c - b * b > 0.0)) throw InvalidInput(spelled(where), "not positive definite");
}

}  // namespace

SensingRegion sensing_region(const RobotSpec& robot, const SensingRegion& shared) {
  const double max_range = robot.max_range.value_or(shared.max_range);
  // A shared p_edge does not reach a robot of unlimited range (validate refuses its own).
  const double edge = std::isfinite(max_range) ? robot.edge_probability.value_or(shared.detection.edge_probability)
                                               : std::numeric_limits<double>::quiet_NaN();
  return {max_range, robot.fov.value_or(shared.fov),
          {robot.detection_probability.value_or(shared.detection.probability), edge}};
}

bool valid_sensing(const SensingRegion& region) {
  return region.max_range > 0.0 && region.fov > 0.0 && region.fov <= 2.0 * std::numbers::pi &&  // false for NaN
         valid_detection(region.detection, region.max_range);
}

void validate_sensing(const SensingRegion& region, const std::string& where) {
  if (valid_sensing(region)) return;  // no field names spelled out for a valid region
  validate_max_range(region.max_range, where + ".max_range");
  validate_fov(region.fov, where + ".fov");
  validate_probability(region.detection.probability, where + ".detection_probability");
  if (!std::isnan(region.detection.edge_probability))
    validate_edge_probability(region.detection.edge_probability, region.max_range, where + ".p_edge");
}

void validate_covariance(const Eigen::Matrix2d& covariance, const std::string& where) {
  check_covariance(covariance, where);
}

void validate(const Instance& instance) {
  if (instance.team_size < 1)
    throw InvalidInput("team_size", "must be >= 1, got " + std::to_string(instance.team_size));
  require_finite(instance.dt, "dt");
  if (instance.dt <= 0.0) throw InvalidInput("dt", "must be > 0, got " + std::to_string(instance.dt));
  validate_actions(instance.actions, "actions");
  validate_noise(instance.sensor_noise.range, "sensor_noise.range");
  validate_noise(instance.sensor_noise.bearing, "sensor_noise.bearing");
  validate_sensing(instance.sensing, "sensing");

  if (instance.robots.size() < static_cast<std::size_t>(instance.team_size))
    throw InvalidInput("team_size", std::to_string(instance.team_size) + " is larger than the " +
                                        std::to_string(instance.robots.size()) +
                                        (instance.robots.size() == 1 ? " robot" : " robots"));
  for (std::size_t i = 0; i < instance.robots.size(); ++i) {
    const RobotSpec& robot = instance.robots[i];
    const auto where = [i] { return indexed("robots", i); };
    require_finite(robot.pose.x, field(where, ".pose[0]"));
    require_finite(robot.pose.y, field(where, ".pose[1]"));
    require_finite(robot.pose.theta, field(where, ".pose[2]"));
    validate_actions(robot.actions, field(where, ".actions"));
    if (robot.max_range) validate_max_range(*robot.max_range, field(where, ".max_range"));
    if (robot.fov) validate_fov(*robot.fov, field(where, ".fov"));
    if (robot.detection_probability) validate_probability(*robot.detection_probability, field(where, ".detection_probability"));
    if (robot.edge_probability)
      validate_edge_probability(*robot.edge_probability, robot.max_range.value_or(instance.sensing.max_range),
                                field(where, ".p_edge"));
    if (robot.actions.empty() && instance.actions.empty())
      throw InvalidInput(where(), "empty action set (no own \"actions\" and the shared list is empty)");
  }
  for (std::size_t j = 0; j < instance.targets.size(); ++j) {
    const auto where = [j] { return indexed("targets", j); };
    require_finite(instance.targets[j].mean.x(), field(where, ".mean[0]"));
    require_finite(instance.targets[j].mean.y(), field(where, ".mean[1]"));
    check_covariance(instance.targets[j].covariance, field(where, ".covariance"));
  }
}

}  // namespace mrtt
