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

Pose step_unicycle(const Pose& pose, const Action& action, double dt, UnicycleOrder order) {
  const double theta = pose.theta + action.omega * dt;
  const double heading = order == UnicycleOrder::turn_then_move ? theta : pose.theta;
  return {pose.x + action.v * dt * std::cos(heading), pose.y + action.v * dt * std::sin(heading), theta};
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
