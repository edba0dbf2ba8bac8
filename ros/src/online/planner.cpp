#include "planner.hpp"

#include <algorithm>
#include <utility>

#include "mrtt/assign/solve.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt::online {
namespace {

std::vector<Estimate> initial_estimates(const Scenario& scenario) {
  const StepRecord start = Simulator(scenario).current();  // validates; the scenario's t = 0
  std::vector<Estimate> estimates;
  for (const TargetRecord& target : start.targets) estimates.push_back(target.estimate);
  return estimates;
}

// Maps the instance's robot indices (positions in `up`) back to the scenario's.
void to_scenario_indices(Assignment& assignment, const std::vector<int>& up) {
  for (TeamAssignment& team : assignment.teams)
    for (int& robot : team.robots) robot = up[robot];
  for (int& robot : assignment.idle_robots) robot = up[robot];
}

}  // namespace

Planner::Planner(Scenario scenario, double pose_timeout)
    : scenario_(std::move(scenario)),
      roster_(static_cast<int>(scenario_.robots.size()), pose_timeout),
      targets_(scenario_, initial_estimates(scenario_)) {}

Plan Planner::plan(double now) {
  if (!targets_.started()) targets_.start(now);
  Plan plan{.time = now,
            .commands = std::vector<Action>(scenario_.robots.size()),
            .predicted = targets_.predicted(now + scenario_.dt)};
  const std::vector<int> up = roster_.up_robots(now);
  for (int i = 0; i < roster_.size(); ++i)
    if (!std::ranges::binary_search(up, i)) plan.failed_robots.push_back(i);

  plan.assignment.algorithm = std::string(to_string(scenario_.tracker.algorithm));
  plan.assignment.team_size = scenario_.tracker.team_size;
  if (static_cast<int>(up.size()) < scenario_.tracker.team_size) {
    // Too few robots for one team: nothing to plan, every target uncovered.
    plan.assignment.idle_robots = up;
    for (int j = 0; j < targets_.size(); ++j) plan.assignment.uncovered_targets.push_back(j);
    return plan;
  }

  Instance instance = planning_instance(scenario_);
  instance.robots.clear();
  for (int i : up) {
    RobotSpec robot = scenario_.robots[i];
    robot.pose = *roster_.pose(i);
    instance.robots.push_back(std::move(robot));
  }
  instance.targets = plan.predicted;
  plan.assignment = solve(instance, {.algorithm = scenario_.tracker.algorithm});
  for (const TeamAssignment& team : plan.assignment.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k)
      plan.commands[up[team.robots[k]]] = robot_actions(instance, team.robots[k])[team.actions[k]];
  to_scenario_indices(plan.assignment, up);
  return plan;
}

}  // namespace mrtt::online
