#include "report/detection_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt {

void validate_detection_records(const SimulationResult& result) {
  for (std::size_t k = 0; k < result.steps.size(); ++k) {
    const StepRecord& step = result.steps[k];
    if (!step.detection) continue;
    const std::string at = "steps[" + std::to_string(k) + "].detection";
    const auto robots = static_cast<int>(std::min(step.robots.size(), result.scenario.fleet.robots.size()));
    for (std::size_t n = 0; n < step.detection->reported.size(); ++n) {
      const ReportedDetection& z = step.detection->reported[n];
      const std::string where = at + ".reported[" + std::to_string(n) + "]";
      if (z.robot < 0 || z.robot >= robots)
        throw InvalidInput(where + ".robot", std::to_string(z.robot) + " is not a robot of the step");
      const SensorKind sensor = result.scenario.fleet.robots[static_cast<std::size_t>(z.robot)].sensor;
      if (z.value.size() != measurement_size(sensor))
        throw InvalidInput(where + ".value", std::to_string(z.value.size()) + " values for a " +
                                                 std::string(to_string(sensor)) + " sensor");
      if (!z.value.allFinite()) throw InvalidInput(where + ".value", "not finite");
      if (z.target < -1 || z.target >= static_cast<int>(step.targets.size()))
        throw InvalidInput(where + ".target", std::to_string(z.target) + " is not a target of the step");
    }
    for (std::size_t n = 0; n < step.detection->tracks.size(); ++n) {
      const TrackRecord& t = step.detection->tracks[n];
      const std::string where = at + ".tracks[" + std::to_string(n) + "]";
      if (!t.track.estimate.mean.allFinite()) throw InvalidInput(where + ".estimate.mean", "not finite");
      if (!t.track.estimate.covariance.allFinite()) throw InvalidInput(where + ".estimate.covariance", "not finite");
      if (t.target < -1 || t.target >= static_cast<int>(step.targets.size()))
        throw InvalidInput(where + ".target", std::to_string(t.target) + " is not a target of the step");
    }
  }
}

std::vector<Eigen::Vector2d> detection_shape(const Scenario& scenario, const std::vector<RobotRecord>& robots,
                                             const ReportedDetection& detection) {
  const Pose& pose = robots[static_cast<std::size_t>(detection.robot)].pose;
  const SensorKind sensor = scenario.fleet.robots[static_cast<std::size_t>(detection.robot)].sensor;
  const SensingRegion region = sensing_region(scenario, detection.robot);
  const Eigen::Vector2d robot(pose.x, pose.y);
  const auto along = [&](double bearing, double range) {  // bearing relative to the heading
    return Eigen::Vector2d(robot + range * Eigen::Vector2d(std::cos(pose.theta + bearing), std::sin(pose.theta + bearing)));
  };
  const Detection& z = detection.value;
  switch (sensor) {
    case SensorKind::range_bearing: return {along(z(1), z(0))};
    case SensorKind::bearing:
      return {robot, along(z(0), std::isfinite(region.max_range) ? region.max_range : scenario.world.clutter_range)};
    case SensorKind::range: {
      // A range is not clamped at zero (the noise is additive): the circle's radius is its size.
      const double fov = std::min(region.fov, 2.0 * std::numbers::pi);
      const int pieces = std::max(2, static_cast<int>(std::ceil(fov / (5.0 * std::numbers::pi / 180.0))));
      std::vector<Eigen::Vector2d> arc;
      for (int n = 0; n <= pieces; ++n) arc.push_back(along(-0.5 * fov + fov * n / pieces, std::abs(z(0))));
      return arc;
    }
  }
  return {};
}

}  // namespace mrtt
