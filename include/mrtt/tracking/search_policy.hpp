#pragma once
/// The search policy (DESIGN.md §10): where the robots the assignment leaves idle look for the
/// targets nobody has detected yet, given a search map.

#include <span>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/tracking/search_map.hpp"

namespace mrtt {

/// The search value of robot `robot`'s action `action`: Σ_cells mass · p_D of the robot's sensing
/// region at the action's end pose, the new targets it is expected to detect.
double search_value(const Instance& instance, const SearchMap& map, int robot, int action);

/// The actions of the idle robots `robots` (instance indices), in that order: each takes the
/// action of largest search value (the first on ties) on the map as discounted by the robots
/// before it, whose chosen looks multiply the cells they cover by (1 − p_D), as the step's
/// update will. A robot with nothing to search near (no cell its actions can see holds half the
/// mass of the heaviest cell) heads for the nearest cell that does (the first on ties), taking
/// the action that ends closest to its centre (action_towards), so that a robot of limited range
/// crosses searched ground towards mass instead of circling in it. On a map with no mass at all a
/// robot takes the idle policy's action (idle_action with `uncovered_targets`).
std::vector<int> search_actions(const Instance& instance, std::span<const int> robots, const SearchMap& map,
                                std::span<const int> uncovered_targets);

}  // namespace mrtt
