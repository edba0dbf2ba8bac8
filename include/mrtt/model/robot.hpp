#pragma once
/// Unicycle robots and their discrete action sets.

#include <span>
#include <vector>

namespace mrtt {

/// Planar robot pose: position (x, y) in metres and heading theta in radians.
struct Pose {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/// Unicycle control held for one time step: forward speed v (m/s), turn rate omega (rad/s).
struct Action {
  double v = 0.0;
  double omega = 0.0;
};

/// Pose after applying `action` for `dt` seconds (the paper's first-order unicycle:
/// translate along the current heading, then turn).
Pose step_unicycle(const Pose& pose, const Action& action, double dt);

/// Every combination {v} × {omega}, v-major: the grid the paper uses for its action sets.
std::vector<Action> action_grid(std::span<const double> speeds, std::span<const double> turn_rates);

/// The paper's 9 actions {0, 1.5, −1.5} m/s × {0, 0.7, −0.7} rad/s, the default action set.
std::vector<Action> paper_actions();

}  // namespace mrtt
