#pragma once
/// Where a recorded detection lies in the world, as the figures (snapshots.svg, replay.html) draw
/// it. Private to src/report.

#include <Eigen/Core>
#include <vector>

#include "mrtt/sim/simulator.hpp"

namespace mrtt {

/// The first recorded detection or track a figure cannot draw, as InvalidInput naming it
/// (`steps[3].detection.reported[2].robot`): a robot not in the step or the fleet, a value of the wrong size
/// for its robot's sensor or not finite, a target not in the step, a track's estimate not finite.
void validate_detection_records(const SimulationResult& result);

/// Detection `detection` of a step whose robots are `robots`, as world points: a range-and-bearing
/// detection is its point; a bearing-only one the ray from the robot along the bearing out to the
/// region's range (the scenario's clutter_range when unlimited: the clutter's extent); a range-only
/// one its range circle across the robot's field of view, as a polyline of at most 5° pieces.
std::vector<Eigen::Vector2d> detection_shape(const Scenario& scenario, const std::vector<RobotRecord>& robots,
                                             const ReportedDetection& detection);

}  // namespace mrtt
