#include "mrtt/tracking/search_policy.hpp"

#include <algorithm>
#include <limits>
#include <optional>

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

/// Whether a cell of at least `heavy` mass is inside the sensing region somewhere on the search
/// path of one of the robot's actions.
bool heavy_in_reach(const Instance& instance, const SearchMap& map, int robot, double heavy) {
  const SensingRegion region = sensing_region(instance, robot);
  std::vector<Pose> poses;
  for (int a = 0, A = static_cast<int>(robot_actions(instance, robot).size()); a < A; ++a)
    for (const Pose& pose : search_path(instance, robot, a, map.settings().horizon)) poses.push_back(pose);
  for (int c = 0; c < static_cast<int>(map.masses().size()); ++c) {
    if (map.masses()[static_cast<std::size_t>(c)] < heavy) continue;
    for (const Pose& pose : poses)
      if (map.detection_probability(c, pose, region) > 0.0) return true;
  }
  return false;
}

/// The action of largest search value on `map` (the first on ties), and that value.
std::pair<int, double> best_search(const Instance& instance, const SearchMap& map, int robot) {
  std::pair<int, double> best{0, -1.0};
  for (int a = 0, A = static_cast<int>(robot_actions(instance, robot).size()); a < A; ++a)
    if (const double value = search_value(instance, map, robot, a); value > best.second) best = {a, value};
  return best;
}

/// q(team) − q(team ∖ member k): what member k adds to its team's quality.
double share_of(const Instance& instance, const TeamAssignment& team, std::size_t k) {
  std::vector<int> robots = team.robots, actions = team.actions;
  robots.erase(robots.begin() + static_cast<std::ptrdiff_t>(k));
  actions.erase(actions.begin() + static_cast<std::ptrdiff_t>(k));
  return team_quality(instance, team.target, team.robots, team.actions) - team_quality(instance, team.target, robots, actions);
}

}  // namespace

std::vector<Pose> search_path(const Instance& instance, int robot, int action, int horizon) {
  std::vector<Pose> path{pose_after_action(instance, robot, action)};
  const Action straight{robot_actions(instance, robot)[static_cast<std::size_t>(action)].v, 0.0};
  while (static_cast<int>(path.size()) < horizon) path.push_back(step_unicycle(path.back(), straight, instance.dt, instance.unicycle));
  return path;
}

double search_value(const Instance& instance, const SearchMap& map, int robot, int action) {
  return map.path_search_value(search_path(instance, robot, action, map.settings().horizon), sensing_region(instance, robot));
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
      action = best_search(instance, working, robot).first;
    }
    chosen.push_back(action);
    working.observe(pose_after_action(instance, robot, action), sensing_region(instance, robot));
  }
  return chosen;
}

std::vector<SearchSwitch> switch_to_search(const Instance& instance, Assignment& assignment, SearchMap map) {
  const double w = map.settings().find_value;
  std::vector<SearchSwitch> switched;
  if (!(w > 0.0)) return switched;
  struct Candidate {
    int robot;
    double share;   ///< exact for the team as it is
    double bound;   ///< w · a search value on this or an earlier map: at least today's
    bool fresh;     ///< bound is on today's map
    int action;
  };
  std::vector<Candidate> candidates;
  for (const TeamAssignment& team : assignment.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k) {
      const auto [action, value] = best_search(instance, map, team.robots[k]);
      candidates.push_back({team.robots[k], share_of(instance, team, k), w * value, true, action});
    }
  std::ranges::sort(candidates, {}, &Candidate::robot);
  while (!candidates.empty()) {
    auto top = candidates.begin();  // the largest bound on the gain, the lowest robot on ties
    for (auto c = candidates.begin() + 1; c != candidates.end(); ++c)
      if (c->bound - c->share > top->bound - top->share) top = c;
    if (!(top->bound - top->share > 0.0)) break;
    if (!top->fresh) {
      const auto [action, value] = best_search(instance, map, top->robot);
      *top = {top->robot, top->share, w * value, true, action};
      continue;
    }
    const int robot = top->robot;
    switched.push_back({robot, top->action});
    map.observe(pose_after_action(instance, robot, top->action), sensing_region(instance, robot));
    candidates.erase(top);
    for (Candidate& c : candidates) c.fresh = false;
    // Out of its team: the team's quality, and its other members' shares, follow.
    const auto team = std::ranges::find_if(assignment.teams, [&](const TeamAssignment& t) { return std::ranges::count(t.robots, robot) > 0; });
    const auto k = static_cast<std::size_t>(std::ranges::find(team->robots, robot) - team->robots.begin());
    team->robots.erase(team->robots.begin() + static_cast<std::ptrdiff_t>(k));
    team->actions.erase(team->actions.begin() + static_cast<std::ptrdiff_t>(k));
    team->quality = team->robots.empty() ? 0.0 : team_quality(instance, team->target, team->robots, team->actions);
    for (std::size_t m = 0; m < team->robots.size(); ++m)
      std::ranges::find(candidates, team->robots[m], &Candidate::robot)->share = share_of(instance, *team, m);
    assignment.idle_robots.insert(std::ranges::upper_bound(assignment.idle_robots, robot), robot);
    if (team->robots.empty()) {
      assignment.uncovered_targets.insert(std::ranges::upper_bound(assignment.uncovered_targets, team->target), team->target);
      assignment.teams.erase(team);
    }
  }
  if (!switched.empty()) {
    assignment.value = 0.0;
    for (const TeamAssignment& team : assignment.teams) assignment.value += team.quality;
  }
  return switched;
}

}  // namespace mrtt
