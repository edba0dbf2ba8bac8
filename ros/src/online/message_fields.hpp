#pragma once
/// What the nodes' messages (ROS 1's and ROS 2's, which have the same fields) mean to the
/// library: the planar pose of a 3-D one, and the labelled measurement's kind and values.

#include <cmath>
#include <cstdint>
#include <optional>

#include "mrtt/model/robot.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt::online {

/// The yaw of unit quaternion (x, y, z, w): the heading of a planar pose.
inline double yaw_of(double x, double y, double z, double w) {
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

/// The quaternion's z and w of heading `theta` (x = y = 0).
struct PlanarQuaternion {
  double z, w;
};
inline PlanarQuaternion quaternion_of(double theta) { return {std::sin(theta / 2.0), std::cos(theta / 2.0)}; }

/// The Measurement message's kind constants: RANGE=0, BEARING=1, RANGE_BEARING=2.
std::optional<SensorKind> sensor_of_kind(std::uint8_t kind);
std::uint8_t kind_of(SensorKind sensor);

/// A Measurement message's fields as the observation they describe; none for an unknown kind.
/// The values are not checked (the bank's admissible() judges them).
std::optional<TargetObservation> labelled_observation(double stamp, std::uint32_t target, int robot, std::uint8_t kind,
                                                      double range, double bearing, const Pose& sensor_pose);

}  // namespace mrtt::online
