#pragma once
/// Which robots are up: a robot is up while its last pose is younger than the timeout. One that
/// falls silent is down (left out of the planning) until it reports again.

#include <optional>
#include <vector>

#include "mrtt/model/robot.hpp"

namespace mrtt::online {

class RobotRoster {
 public:
  RobotRoster(int robots, double pose_timeout);

  /// Records robot `robot`'s pose received at `time`; false (and ignored) for an unknown robot
  /// or a non-finite pose.
  bool report(int robot, const Pose& pose, double time);

  int size() const { return static_cast<int>(reports_.size()); }
  bool up(int robot, double now) const;
  /// The robots up at `now`, increasing.
  std::vector<int> up_robots(double now) const;
  /// The last pose reported; none before the first.
  std::optional<Pose> pose(int robot) const;

 private:
  struct Report {
    Pose pose{};
    double time = 0.0;
  };
  double timeout_ = 1.0;
  std::vector<std::optional<Report>> reports_{};
};

}  // namespace mrtt::online
