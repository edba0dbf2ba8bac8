#pragma once
/// Range, bearing and range-and-bearing sensors: measurement, Jacobian, noise, information.

#include <Eigen/Core>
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

/// Noise variance that grows linearly with distance: sigma²(r) = base + per_meter · r.
struct DistanceNoise {
  double base = 1e-4;
  double per_meter = 0.1;
  template <class Distance>  // double, or a vector of them
  Distance variance(Distance distance) const {
    return base + per_meter * distance;
  }
};

/// Noise of each measurement kind: range in m², bearing in rad².
struct SensorNoise {
  DistanceNoise range;
  DistanceNoise bearing;
};

/// Angle wrapped to (-pi, pi].
double wrap_angle(double angle);

using Measurement = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2, 1>;
using MeasurementJacobian = Eigen::Matrix<double, Eigen::Dynamic, 2, 0, 2, 2>;

/// Noise-free measurement h(y) of target position y from `pose`: [range], [bearing] or
/// [range, bearing]; the bearing is relative to the heading and wrapped to (-pi, pi].
Measurement measure(SensorKind kind, const Pose& pose, const Eigen::Vector2d& target);

/// Jacobian of `measure` with respect to the target position (rows as in `measure`).
/// Zero at zero range, where it is undefined: such a measurement carries no information.
MeasurementJacobian measurement_jacobian(SensorKind kind, const Pose& pose, const Eigen::Vector2d& target);

/// Diagonal of the measurement noise covariance R at the given range.
Measurement noise_variances(SensorKind kind, const SensorNoise& noise, double distance);

/// Fisher information Hᵀ R⁻¹ H that one measurement adds about the target position,
/// with H and R evaluated at `target` (the EKF's linearisation point).
Eigen::Matrix2d measurement_information(SensorKind kind, const SensorNoise& noise, const Pose& pose,
                                        const Eigen::Vector2d& target);

}  // namespace mrtt
