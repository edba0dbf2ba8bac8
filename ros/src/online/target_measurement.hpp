#pragma once
/// One robot's measurement of one target, as the planner fuses it (the ROS-free twin of
/// mrtt_ros/Measurement).

#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt::online {

struct TargetMeasurement {
  double stamp = 0.0;  ///< seconds, on the planner's clock
  int robot = 0;
  int target = 0;
  SensorKind kind = SensorKind::range;
  double range = 0.0;             ///< m, when kind has a range
  double bearing = 0.0;           ///< rad relative to the heading, when kind has a bearing
  double range_variance = 0.0;    ///< m²
  double bearing_variance = 0.0;  ///< rad²
  Pose sensor_pose{};             ///< where the robot was when it measured
};

/// True when the fields the kind uses are finite, the range is non-negative and their variances
/// are positive: what the EKF needs to stay well defined.
bool well_formed(const TargetMeasurement& measurement);

}  // namespace mrtt::online
