#include "mrtt/model/robot.hpp"

#include <cmath>

#include "enum_names.hpp"

namespace mrtt {

namespace {

constexpr detail::EnumNames<UnicycleOrder, 2> order_names{
    {{UnicycleOrder::move_then_turn, "move_then_turn"}, {UnicycleOrder::turn_then_move, "turn_then_move"}}};

}  // namespace

std::string_view to_string(UnicycleOrder order) { return detail::name_of(order_names, order); }

std::optional<UnicycleOrder> parse_unicycle_order(std::string_view name) { return detail::value_named(order_names, name); }

double step_heading(const Pose& pose, const Action& action, double dt, UnicycleOrder order) {
  return order == UnicycleOrder::turn_then_move ? pose.theta + action.omega * dt : pose.theta;
}

Pose step_unicycle(const Pose& pose, const Action& action, double dt, double cos_heading, double sin_heading) {
  return {pose.x + action.v * dt * cos_heading, pose.y + action.v * dt * sin_heading, pose.theta + action.omega * dt};
}

Pose step_unicycle(const Pose& pose, const Action& action, double dt, UnicycleOrder order) {
  const double heading = step_heading(pose, action, dt, order);
  return step_unicycle(pose, action, dt, std::cos(heading), std::sin(heading));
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
