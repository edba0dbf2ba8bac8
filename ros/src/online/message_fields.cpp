#include "message_fields.hpp"

namespace mrtt::online {

std::optional<SensorKind> sensor_of_kind(std::uint8_t kind) {
  switch (kind) {
    case 0: return SensorKind::range;
    case 1: return SensorKind::bearing;
    case 2: return SensorKind::range_bearing;
    default: return std::nullopt;
  }
}

std::uint8_t kind_of(SensorKind sensor) {
  return sensor == SensorKind::range ? 0 : sensor == SensorKind::bearing ? 1 : 2;
}

std::optional<TargetObservation> labelled_observation(double stamp, std::uint32_t target, int robot, std::uint8_t kind,
                                                      double range, double bearing, const Pose& sensor_pose) {
  const std::optional<SensorKind> sensor = sensor_of_kind(kind);
  if (!sensor) return std::nullopt;
  TargetObservation m{.stamp = stamp, .target = static_cast<int>(target), .robot = robot,
                      .observation = {.sensor = *sensor, .pose = sensor_pose}};
  Observation& z = m.observation;
  z.value.resize(measurement_size(z.sensor));
  if (measures_range(z.sensor)) z.value(0) = range;
  if (measures_bearing(z.sensor)) z.value(z.value.size() - 1) = bearing;
  return m;
}

}  // namespace mrtt::online
