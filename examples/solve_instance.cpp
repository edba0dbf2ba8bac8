// Draw a planning step like the paper's comparison, assign pairs of range-only robots to
// targets with the greedy algorithm and the exact optimum, and print both plans.
#include <iostream>

#include "mrtt/mrtt.hpp"

int main() {
  const mrtt::Instance step = mrtt::random_instance({.robots = 10, .targets = 4, .team_size = 2, .seed = 7});
  const mrtt::QualityTable table = mrtt::build_quality_table(step, {.threads = 2});
  const mrtt::Assignment plan = mrtt::greedy(table);
  const mrtt::Assignment best = mrtt::optimal(table);

  for (const mrtt::TeamAssignment& team : plan.teams) {
    std::cout << "target " << team.target << ":";
    for (std::size_t k = 0; k < team.robots.size(); ++k) {
      const mrtt::Action& a = mrtt::robot_actions(step, team.robots[k])[static_cast<std::size_t>(team.actions[k])];
      std::cout << "  robot " << team.robots[k] << " [v " << a.v << ", w " << a.omega << "]";
    }
    std::cout << "  quality " << team.quality << '\n';
  }
  std::cout << "greedy " << plan.value << ", optimal " << best.value << ", ratio " << plan.value / best.value << '\n';
  // The paper's guarantee for pairs: greedy is within a factor 1/3 of the optimum.
  return plan.value >= best.value / 3.0 && plan.value <= best.value + 1e-9 ? 0 : 1;
}
