#pragma once
/// When the DDS planner plans: its clock is the odometry stamps, as ROS 2's simulated time would
/// be. A step opens at the first odometry stamped at least dt / 2 after the last step planned,
/// and is due once every robot has reported a pose stamped at or after it, or `wait` seconds of
/// wall time after it opened (a robot that fell silent does not hold the team; the roster then
/// judges it by its pose timeout).

#include <optional>
#include <vector>

namespace mrtt::dds_io {

class StepTrigger {
 public:
  /// InvalidInput naming `dt` or `wait` unless both are finite and > 0.
  StepTrigger(int robots, double dt, double wait);

  /// Robot `robot`'s odometry stamped `stamp` arrived at wall time `wall` (seconds). An unknown
  /// robot or a non-finite stamp is ignored.
  void report(int robot, double stamp, double wall);

  /// The time of the step to plan now: the stamp that opened it; none while none is due.
  std::optional<double> due(double wall) const;
  /// The wall time by which the open step falls due whatever the robots report; none when none is open.
  std::optional<double> deadline() const;
  /// The open step was planned: the next one opens at a stamp ≥ its time + dt / 2.
  void planned();
  /// The open step could not be planned (no priors yet): the next odometry opens one again.
  void skipped() { open_.reset(); }

 private:
  double dt_, wait_;
  std::vector<std::optional<double>> latest_;  ///< per robot: its latest stamp
  std::optional<double> last_planned_{};
  std::optional<double> open_{};               ///< the open step's time
  double opened_wall_ = 0.0;
};

}  // namespace mrtt::dds_io
