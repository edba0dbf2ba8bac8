#include "robot_roster.hpp"

#include <cmath>

namespace mrtt::online {

RobotRoster::RobotRoster(int robots, double pose_timeout) : timeout_(pose_timeout), reports_(robots) {}

bool RobotRoster::report(int robot, const Pose& pose, double time) {
  if (robot < 0 || robot >= size() || !std::isfinite(pose.x) || !std::isfinite(pose.y) ||
      !std::isfinite(pose.theta) || !std::isfinite(time))
    return false;
  reports_[robot] = Report{pose, time};
  return true;
}

bool RobotRoster::up(int robot, double now) const {
  return reports_[robot].has_value() && now - reports_[robot]->time <= timeout_;
}

std::vector<int> RobotRoster::up_robots(double now) const {
  std::vector<int> result;
  for (int i = 0; i < size(); ++i)
    if (up(i, now)) result.push_back(i);
  return result;
}

std::optional<Pose> RobotRoster::pose(int robot) const {
  if (!reports_[robot]) return std::nullopt;
  return reports_[robot]->pose;
}

}  // namespace mrtt::online
