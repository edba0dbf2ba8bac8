#pragma once
/// One planning step: robots with their sensors and actions, and the targets' a priori estimates.

#include <optional>
#include <span>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/estimation/metric.hpp"

namespace mrtt {

struct RobotSpec {
  Pose pose{};
  SensorKind sensor = SensorKind::range_bearing;
  std::vector<Action> actions{};  ///< the robot's own action set; empty: the instance's shared list
  std::optional<double> max_range{};  ///< m; none: the instance's `sensing.max_range` (inf: unlimited)
  std::optional<double> fov{};        ///< rad; none: the instance's `sensing.fov` (2π: unlimited)
  /// p_D near the sensor, and at its max_range; none: the instance's `sensing.detection`.
  std::optional<double> detection_probability{}, edge_probability{};
};

struct Instance {
  int team_size = 1;                ///< robots per target (n)
  double dt = 0.5;                  ///< seconds each action is held
  Metric metric = Metric::trace;    ///< f in q = f(P⁻) − f(P⁺)
  std::vector<Action> actions{};    ///< shared action set
  SensorNoise sensor_noise{};
  std::vector<RobotSpec> robots{};
  std::vector<Estimate> targets{};  ///< a priori (already predicted) estimates ŷ⁻, P⁻
  SensingRegion sensing{};          ///< the robots' shared sensing limits and p_D (DESIGN.md §7, §10)
  UnicycleOrder unicycle = UnicycleOrder::move_then_turn;
};

/// The actions a robot chooses from: its own list, or the shared one when it has none.
std::span<const Action> robot_actions(const RobotSpec& robot, std::span<const Action> shared);
inline std::span<const Action> robot_actions(const Instance& instance, int robot) {
  return robot_actions(instance.robots[static_cast<std::size_t>(robot)], instance.actions);
}

/// A robot's sensing region: its own limits and p_D where it has them, the instance's shared ones
/// otherwise.
SensingRegion sensing_region(const RobotSpec& robot, const SensingRegion& shared);
inline SensingRegion sensing_region(const Instance& instance, int robot) {
  return sensing_region(instance.robots[static_cast<std::size_t>(robot)], instance.sensing);
}

/// Throws InvalidInput naming the first offending field (e.g. `targets[3].covariance: not
/// positive definite`): non-finite numbers, team_size < 1, fewer robots than team_size, an empty
/// action set, negative noise, non-positive dt, a covariance that is not symmetric positive definite,
/// a sensing limit that is not positive (max_range may be inf; fov at most 2π), or a detection
/// probability outside (0, 1] (p_edge only with a finite max_range).
void validate(const Instance& instance);

/// Whether the region is valid: max_range > 0 (inf: unlimited), fov in (0, 2π], p_D in (0, 1]
/// and its edge value (NaN: none) in (0, 1] with a finite max_range only.
bool valid_sensing(const SensingRegion& region);

/// Throws InvalidInput naming `where.max_range`, `where.fov`, `where.detection_probability` or
/// `where.p_edge` unless the region is valid.
void validate_sensing(const SensingRegion& region, const std::string& where);

/// Throws InvalidInput unless `covariance` is finite, symmetric (to rounding) and positive definite.
void validate_covariance(const Eigen::Matrix2d& covariance, const std::string& where);

}  // namespace mrtt
