#pragma once
/// Range, bearing and range-and-bearing sensors: measurement, Jacobian, noise, information.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>

#include "mrtt/model/robot.hpp"

namespace mrtt {

enum class SensorKind { range, bearing, range_bearing };

/// "range", "bearing" or "range_bearing".
std::string_view to_string(SensorKind kind);
std::optional<SensorKind> parse_sensor_kind(std::string_view name);

/// Number of scalar measurements the sensor returns (1 or 2).
int measurement_size(SensorKind kind);

/// Whether the sensor's measurement has a range row, and a bearing row.
inline bool measures_range(SensorKind kind) { return kind != SensorKind::bearing; }
inline bool measures_bearing(SensorKind kind) { return kind != SensorKind::range; }

/// Noise variance that grows linearly with distance, sigma²(r) = base + per_meter · r (DESIGN.md
/// §2), and optionally with the absolute relative bearing |β| of the target (the paper authors'
/// released code): sigma²(r, β) = base + per_meter · r + per_radian · |β|.
struct DistanceNoise {
  double base = 1e-4;
  double per_meter = 0.1;
  double per_radian = 0.0;
  template <class T>  // double, or a vector of them
  T variance(T distance, T absolute_bearing) const {
    return base + per_meter * distance + per_radian * absolute_bearing;
  }
};

/// Noise of each measurement kind: range in m², bearing in rad².
struct SensorNoise {
  DistanceNoise range;
  DistanceNoise bearing;
};

/// Angle wrapped to (-pi, pi].
double wrap_angle(double angle);

struct SensingRegion;

/// Probability that a target inside a sensor's region is detected (DESIGN.md §9):
/// p_D(r) = probability + (edge_probability − probability)·r/max_range; the edge value applies
/// only to a finite max_range (NaN: the same as `probability`). Outside the region p_D = 0.
struct DetectionModel {
  double probability = 1.0;
  double edge_probability = std::numeric_limits<double>::quiet_NaN();

  /// Whether every target in the region is detected (p_D = 1 throughout).
  bool certain() const { return probability == 1.0 && (std::isnan(edge_probability) || edge_probability == 1.0); }
  /// p_D at `distance` from a sensor of range `max_range`, for a point inside its region; T is
  /// double or a vector of lanes.
  template <class T>
  T at_distance(T distance, double max_range) const {
    if (std::isnan(edge_probability) || !std::isfinite(max_range)) return T{} + probability;
    return probability + (edge_probability - probability) * (distance / max_range);
  }
  /// p_D of a point at `point` for a sensor at `pose` seeing `region` (0 outside it).
  double at(const Pose& pose, const SensingRegion& region, const Eigen::Vector2d& point) const;
};

/// Where a sensor sees (DESIGN.md §7): points within `max_range` of its position and inside its
/// field of view, the wedge of full angle `fov` centred on the heading (boundaries included);
/// and how likely it detects a target there, which the planner's expected information weighs
/// (DESIGN.md §10). The defaults see everywhere and detect every target.
struct SensingRegion {
  double max_range = std::numeric_limits<double>::infinity();  ///< m
  double fov = 2.0 * std::numbers::pi;                         ///< rad, in (0, 2π]
  DetectionModel detection{};
  /// Whether the region is the whole plane (both limits at their defaults; whatever p_D).
  bool unlimited() const { return max_range == std::numeric_limits<double>::infinity() && fov >= 2.0 * std::numbers::pi; }
  /// Whether `point` is inside the region of a sensor at `pose`; a field of view may wrap
  /// through ±π. The sensor's own position is inside.
  bool contains(const Pose& pose, const Eigen::Vector2d& point) const;
};

using Measurement = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1>;
using MeasurementJacobian = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, 2, 2>;

/// Noise-free measurement h(y) of target position y from `pose`: [range], [bearing] or
/// [range, bearing]; the bearing is relative to the heading and wrapped to (-pi, pi].
Measurement measure(SensorKind kind, const Pose& pose, const Eigen::Vector2d& target);

/// Jacobian of `measure` with respect to the target position (rows as in `measure`).
/// Zero at zero range, where it is undefined: such a measurement carries no information.
MeasurementJacobian measurement_jacobian(SensorKind kind, const Pose& pose, const Eigen::Vector2d& target);

/// Diagonal of the measurement noise covariance R at the given range (ignores per_radian).
Measurement noise_variances(SensorKind kind, const SensorNoise& noise, double distance);

/// Diagonal of R for a target at `target` seen from `pose`: at its range and relative bearing.
Measurement noise_variances(SensorKind kind, const SensorNoise& noise, const Pose& pose, const Eigen::Vector2d& target);

/// Fisher information Hᵀ R⁻¹ H that one measurement adds about the target position,
/// with H and R evaluated at `target` (the EKF's linearisation point); zero when `target` is
/// outside the sensing `region`. With p_D < 1 in the region it is the expected information
/// p_D(target) Hᵀ R⁻¹ H (DESIGN.md §10).
Eigen::Matrix2d measurement_information(SensorKind kind, const SensorNoise& noise, const Pose& pose,
                                        const Eigen::Vector2d& target, const SensingRegion& region = {});

}  // namespace mrtt
