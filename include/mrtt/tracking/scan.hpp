#pragma once
/// Unlabelled detections (DESIGN.md §9): what a perception stack reports, before association.

#include <optional>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt {

/// One measurement of some target or of clutter: [range], [bearing] or [range, bearing] as the
/// scan's sensor returns them, with no target label.
using Detection = Measurement;

/// One robot's detections in one step, taken from `pose` with its sensor, which sees `region`.
struct Scan {
  int robot = 0;  ///< orders the rows of a stacked update, and the scans of a JPDA step
  Pose pose{};
  SensorKind sensor = SensorKind::range_bearing;
  SensingRegion region{};
  std::vector<Detection> detections{};
  /// None: the sensor sees its whole region, and every track in it may take a detection and
  /// expects one. A value (`measure: team`): the sensor is pointed at the track of this id, which
  /// alone may take its detections and expects one (-1: at no track); the others only start tracks.
  std::optional<int> aimed_track{};

  /// Detection `k` as an observation for the EKF.
  Observation observation(int k) const { return {sensor, pose, detections[static_cast<std::size_t>(k)]}; }
};

/// Checks every scan once, throwing InvalidInput that names `scans[i]...`: a pose or a detection
/// that is not finite, a detection of the wrong size for its sensor, a region out of range.
void validate_scans(const std::vector<Scan>& scans);

}  // namespace mrtt
