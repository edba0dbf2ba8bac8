#include "mrtt/model/robot.hpp"

#include <cmath>

namespace mrtt {

Pose step_unicycle(const Pose& pose, const Action& action, double dt) {
  return {pose.x + action.v * dt * std::cos(pose.theta),
          pose.y + action.v * dt * std::sin(pose.theta),
          pose.theta + action.omega * dt};
}

std::vector<Action> action_grid(std::span<const double> speeds, std::span<const double> turn_rates) {
  std::vector<Action> grid;
  grid.reserve(speeds.size() * turn_rates.size());
  for (double v : speeds)
    for (double omega : turn_rates) grid.push_back({v, omega});
  return grid;
}

std::vector<Action> paper_actions() { return action_grid(std::vector{0.0, 1.5, -1.5}, std::vector{0.0, 0.7, -0.7}); }

}  // namespace mrtt
