#include "target_measurement.hpp"

#include <cmath>

namespace mrtt::online {

bool well_formed(const TargetMeasurement& m) {
  const bool has_range = measures_range(m.kind), has_bearing = measures_bearing(m.kind);
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  return std::isfinite(m.stamp) && std::isfinite(m.sensor_pose.x) && std::isfinite(m.sensor_pose.y) &&
         std::isfinite(m.sensor_pose.theta) &&
         (!has_range || (std::isfinite(m.range) && m.range >= 0.0 && positive(m.range_variance))) &&
         (!has_bearing || (std::isfinite(m.bearing) && positive(m.bearing_variance)));
}

}  // namespace mrtt::online
