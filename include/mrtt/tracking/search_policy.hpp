#pragma once
/// The search policy (DESIGN.md §10): where the robots the assignment leaves idle look for the
/// targets nobody has detected yet, given a search map.

#include <span>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/tracking/search_map.hpp"

namespace mrtt {

/// The poses robot `robot`'s action `action` is valued at over `horizon` steps: the action's end
/// pose, then on straight at the action's speed (a robot choosing where to head, not only its
/// next look).
std::vector<Pose> search_path(const Instance& instance, int robot, int action, int horizon);

/// The search value of robot `robot`'s action `action`: the new targets it is expected to detect
/// from its search_path over the map's horizon (SearchMap::path_search_value); at horizon 1,
/// Σ_cells mass · p_D of its sensing region at the action's end pose.
double search_value(const Instance& instance, const SearchMap& map, int robot, int action);

/// The actions of the idle robots `robots` (instance indices), in that order: each takes the
/// action of largest search value (the first on ties) on the map as discounted by the robots
/// before it, whose chosen looks multiply the cells they cover by (1 − p_D), as the step's
/// update will. A robot with nothing to search near (no cell its actions' paths can see holds half
/// the mass of the heaviest cell) heads for the nearest cell that does (the first on ties), taking
/// the action that ends closest to its centre (action_towards), so that a robot of limited range
/// crosses searched ground towards mass instead of circling in it. On a map with no mass at all a
/// robot takes the idle policy's action (idle_action with `uncovered_targets`).
std::vector<int> search_actions(const Instance& instance, std::span<const int> robots, const SearchMap& map,
                                std::span<const int> uncovered_targets);

/// An assigned robot that searches instead of tracking (switch_to_search).
struct SearchSwitch {
  int robot = 0;   ///< instance index
  int action = 0;  ///< its search action
};

/// The assigned robots of `assignment` (instance indices) that search instead, at
/// `map.settings().find_value` w (none at w = 0): each leaves its team in `assignment`, whose
/// team qualities, value, idle robots and uncovered targets follow. `map` already holds the
/// looks of the robots the assignment left idle. Greedy: the robot whose w · (best search value,
/// on the map as discounted by the looks of the robots switched before it) most exceeds its
/// share of its team's quality, q(team) − q(team ∖ robot), switches with that action (ties: the
/// lowest robot), until no robot's exceeds it. The search values only fall as robots look, so a
/// value computed on an earlier map bounds today's, and only the robot on top is recomputed.
std::vector<SearchSwitch> switch_to_search(const Instance& instance, Assignment& assignment, SearchMap map);

}  // namespace mrtt
