#include "mrtt/model/sensor.hpp"

#include <cmath>
#include <numbers>

#include "enum_names.hpp"
#include "model/information_form.hpp"

namespace mrtt {

namespace {

constexpr detail::EnumNames<SensorKind, 3> sensor_names{
    {{SensorKind::range, "range"}, {SensorKind::bearing, "bearing"}, {SensorKind::range_bearing, "range_bearing"}}};

}  // namespace

std::string_view to_string(SensorKind kind) { return detail::name_of(sensor_names, kind); }

std::optional<SensorKind> parse_sensor_kind(std::string_view name) { return detail::value_named(sensor_names, name); }

int measurement_size(SensorKind kind) { return kind == SensorKind::range_bearing ? 2 : 1; }

double wrap_angle(double angle) {
  constexpr double pi = std::numbers::pi;
  double wrapped = std::remainder(angle, 2.0 * pi);  // in [-pi, pi]
  return wrapped <= -pi ? wrapped + 2.0 * pi : wrapped;
}

Measurement measure(SensorKind kind, const Pose& pose, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - Eigen::Vector2d(pose.x, pose.y);
  Measurement z(measurement_size(kind));
  int row = 0;
  if (measures_range(kind)) z(row++) = d.norm();
  if (measures_bearing(kind)) z(row++) = wrap_angle(std::atan2(d.y(), d.x()) - pose.theta);
  return z;
}

MeasurementJacobian measurement_jacobian(SensorKind kind, const Pose& pose, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - Eigen::Vector2d(pose.x, pose.y);
  const double r2 = d.squaredNorm();
  MeasurementJacobian H = MeasurementJacobian::Zero(measurement_size(kind), 2);
  if (r2 == 0.0) return H;
  const double r = std::sqrt(r2);
  int row = 0;
  if (measures_range(kind)) H.row(row++) << d.x() / r, d.y() / r;
  if (measures_bearing(kind)) H.row(row++) << -d.y() / r2, d.x() / r2;
  return H;
}

namespace {

Measurement variances_at(SensorKind kind, const SensorNoise& noise, double distance, double absolute_bearing) {
  Measurement variances(measurement_size(kind));
  int row = 0;
  if (measures_range(kind)) variances(row++) = noise.range.variance(distance, absolute_bearing);
  if (measures_bearing(kind)) variances(row++) = noise.bearing.variance(distance, absolute_bearing);
  return variances;
}

}  // namespace

Measurement noise_variances(SensorKind kind, const SensorNoise& noise, double distance) {
  return variances_at(kind, noise, distance, 0.0);
}

Measurement noise_variances(SensorKind kind, const SensorNoise& noise, const Pose& pose, const Eigen::Vector2d& target) {
  const Eigen::Vector2d d = target - Eigen::Vector2d(pose.x, pose.y);
  return variances_at(kind, noise, d.norm(), std::abs(wrap_angle(std::atan2(d.y(), d.x()) - pose.theta)));
}

bool SensingRegion::contains(const Pose& pose, const Eigen::Vector2d& point) const {
  return detail::inside_region(detail::SensorFrame(pose.theta, *this), point.x() - pose.x, point.y() - pose.y);
}

double DetectionModel::at(const Pose& pose, const SensingRegion& region, const Eigen::Vector2d& point) const {
  if (!region.contains(pose, point)) return 0.0;
  return at_distance(std::hypot(point.x() - pose.x, point.y() - pose.y), region.max_range);
}

Eigen::Matrix2d measurement_information(SensorKind kind, const SensorNoise& noise, const Pose& pose,
                                        const Eigen::Vector2d& target, const SensingRegion& region) {
  const detail::Information<> y = detail::pose_information(kind, noise, pose, target.x(), target.y(), region);
  return Eigen::Matrix2d{{y.a, y.b}, {y.b, y.c}};
}

}  // namespace mrtt
