#pragma once
/// The quality of one concrete choice: a team of robots, one action each, and a target.

#include <Eigen/Core>
#include <span>

#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// Pose of `robot` after executing its action number `action`.
Pose pose_after_action(const Instance& instance, int robot, int action);

/// Whether some action of `robot` ends with `target`'s a priori mean inside its sensing region
/// (always, without limits): whether the robot can help that target at all this step.
bool in_reach(const Instance& instance, int robot, int target);

/// Information the measurement of `robot` after action `action` adds about `target`
/// (evaluated at the target's a priori mean).
Eigen::Matrix2d action_information(const Instance& instance, int robot, int action, int target);

/// q = f(P⁻) − f(P⁺) of `target` given the summed measurement information of any number of
/// robot-actions (§2's formula for a team of any size).
double information_quality(const Instance& instance, int target, const Eigen::Matrix2d& information);

/// q(S, j) = f(P⁻) − f(P⁺) for that choice, computed directly from the definition.
double team_quality(const Instance& instance, int target, std::span<const int> robots,
                    std::span<const int> actions);

}  // namespace mrtt
