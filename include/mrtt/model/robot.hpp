#pragma once
/// Unicycle robots and their discrete action sets.

#include <optional>
#include <span>
#include <string_view>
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

/// Order of a unicycle step's two motions. `move_then_turn` is the paper's model (DESIGN.md §2);
/// `turn_then_move` is the paper authors' released code: turn first, then translate along the
/// new heading.
enum class UnicycleOrder { move_then_turn, turn_then_move };

/// "move_then_turn" or "turn_then_move".
std::string_view to_string(UnicycleOrder order);
std::optional<UnicycleOrder> parse_unicycle_order(std::string_view name);

/// Pose after applying `action` for `dt` seconds (the paper's first-order unicycle by default:
/// translate along the current heading, then turn).
Pose step_unicycle(const Pose& pose, const Action& action, double dt,
                   UnicycleOrder order = UnicycleOrder::move_then_turn);

/// The heading step_unicycle translates along: the pose's, or the turned one for turn_then_move.
double step_heading(const Pose& pose, const Action& action, double dt, UnicycleOrder order);

/// step_unicycle with the cosine and sine of its step_heading given, for callers that compute
/// them once for the actions sharing a heading (bitwise the same pose).
Pose step_unicycle(const Pose& pose, const Action& action, double dt, double cos_heading, double sin_heading);

/// Every combination {v} × {omega}, v-major: the grid the paper uses for its action sets.
std::vector<Action> action_grid(std::span<const double> speeds, std::span<const double> turn_rates);

/// The paper's 9 actions {0, 1.5, −1.5} m/s × {0, 0.7, −0.7} rad/s, the default action set.
std::vector<Action> paper_actions();

}  // namespace mrtt
