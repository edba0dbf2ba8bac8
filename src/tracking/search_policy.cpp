#include "mrtt/tracking/search_policy.hpp"

#include <algorithm>
#include <limits>

#include "mrtt/quality/team_quality.hpp"
#include "mrtt/tracking/planner.hpp"

namespace mrtt {

namespace {

/// The nearest cell of at least `heavy` mass to `position`, the first on ties.
int nearest_heavy_cell(const SearchMap& map, const Eigen::Vector2d& position, double heavy) {
  int nearest = -1;
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < static_cast<int>(map.masses().size()); ++c)
    if (map.masses()[static_cast<std::size_t>(c)] >= heavy)
      if (const double d = (map.centre(c) - position).squaredNorm(); d < best) best = d, nearest = c;
  return nearest;
}

/// Whether a cell of at least `heavy` mass is inside the sensing region of one of the robot's actions.
bool heavy_in_reach(const Instance& instance, const SearchMap& map, int robot, double heavy) {
  const SensingRegion region = sensing_region(instance, robot);
  const int actions = static_cast<int>(robot_actions(instance, robot).size());
  for (int c = 0; c < static_cast<int>(map.masses().size()); ++c) {
    if (map.masses()[static_cast<std::size_t>(c)] < heavy) continue;
    for (int a = 0; a < actions; ++a)
      if (map.detection_probability(c, pose_after_action(instance, robot, a), region) > 0.0) return true;
  }
  return false;
}

}  // namespace

double search_value(const Instance& instance, const SearchMap& map, int robot, int action) {
  return map.search_value(pose_after_action(instance, robot, action), sensing_region(instance, robot));
}

std::vector<int> search_actions(const Instance& instance, std::span<const int> robots, const SearchMap& map,
                                std::span<const int> uncovered_targets) {
  SearchMap working = map;
  std::vector<int> chosen;
  for (const int robot : robots) {
    const auto& masses = working.masses();
    const double heaviest = masses.empty() ? 0.0 : *std::max_element(masses.begin(), masses.end());
    int action = 0;
    if (!(heaviest > 0.0)) {
      action = idle_action(instance, robot, uncovered_targets);
    } else if (const double heavy = 0.5 * heaviest; !heavy_in_reach(instance, working, robot, heavy)) {
      const Pose& pose = instance.robots[static_cast<std::size_t>(robot)].pose;
      action = action_towards(instance, robot, working.centre(nearest_heavy_cell(working, {pose.x, pose.y}, heavy)));
    } else {
      double best = -1.0;
      for (int a = 0, A = static_cast<int>(robot_actions(instance, robot).size()); a < A; ++a)
        if (const double value = search_value(instance, working, robot, a); value > best) best = value, action = a;
    }
    chosen.push_back(action);
    working.observe(pose_after_action(instance, robot, action), sensing_region(instance, robot));
  }
  return chosen;
}

}  // namespace mrtt
