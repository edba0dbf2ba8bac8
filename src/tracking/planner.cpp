#include "mrtt/tracking/planner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "mrtt/decentralized/network.hpp"
#include "mrtt/error.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/tracking/search_policy.hpp"

namespace mrtt {

namespace {

/// The nearest of `targets` (not empty) to `pose`, ties to the largest covariance trace, then the first.
int nearest_target(const Instance& instance, const Pose& pose, std::span<const int> targets) {
  const auto distance = [&](int j) {
    return (instance.targets[static_cast<std::size_t>(j)].mean - Eigen::Vector2d(pose.x, pose.y)).norm();
  };
  const auto trace = [&](int j) { return instance.targets[static_cast<std::size_t>(j)].covariance.trace(); };
  return *std::min_element(targets.begin(), targets.end(), [&](int a, int b) {
    const double da = distance(a), db = distance(b);
    return da < db || (da == db && trace(a) > trace(b));
  });
}

}  // namespace

int action_towards(const Instance& instance, int robot, const Eigen::Vector2d& goal) {
  int best = 0;
  double best_distance = 0.0, best_bearing = 0.0;
  for (int a = 0, A = static_cast<int>(robot_actions(instance, robot).size()); a < A; ++a) {
    const Pose next = pose_after_action(instance, robot, a);
    const Eigen::Vector2d d = goal - Eigen::Vector2d(next.x, next.y);
    const double distance = d.norm(), bearing = std::abs(wrap_angle(std::atan2(d.y(), d.x()) - next.theta));
    if (a == 0 || distance < best_distance || (distance == best_distance && bearing < best_bearing))
      best = a, best_distance = distance, best_bearing = bearing;
  }
  return best;
}

int idle_action(const Instance& instance, int robot, std::span<const int> uncovered_targets) {
  // The targets that need a robot: those without a team, or all of them when every one has one.
  std::vector<int> all;
  if (uncovered_targets.empty()) {
    all.resize(instance.targets.size());
    std::iota(all.begin(), all.end(), 0);
  }
  const std::span<const int> wanted = uncovered_targets.empty() ? std::span<const int>(all) : uncovered_targets;
  if (!wanted.empty() && std::none_of(wanted.begin(), wanted.end(), [&](int j) { return in_reach(instance, robot, j); })) {
    const int goal = nearest_target(instance, instance.robots[static_cast<std::size_t>(robot)].pose, wanted);
    return action_towards(instance, robot, instance.targets[static_cast<std::size_t>(goal)].mean);
  }
  int best_action = 0;
  double best = -1.0;
  const int actions = static_cast<int>(robot_actions(instance, robot).size());
  for (int a = 0; a < actions; ++a)
    for (int j = 0; j < static_cast<int>(instance.targets.size()); ++j) {
      const double q = team_quality(instance, j, std::span(&robot, 1), std::span(&a, 1));
      if (q > best) best = q, best_action = a;
    }
  return best_action;
}

Planner::Planner(Instance fleet, PlannerSettings settings) : fleet_(std::move(fleet)), settings_(std::move(settings)) {
  validate(settings_.execution);
}

const Action& Planner::action(int robot, int action) const {
  return robot_actions(fleet_, robot)[static_cast<std::size_t>(action)];
}

RobotCommand command_of(const Decision& decision, int robot) {
  if (decision.idle()) return {};
  const auto self = std::ranges::find(decision.team, robot) - decision.team.begin();
  return {RobotStatus::assigned, decision.actions[static_cast<std::size_t>(self)], decision.target};
}

StepInstance step_instance(const Instance& fleet, std::span<const std::optional<Pose>> poses,
                           std::span<const Estimate> targets) {
  StepInstance step{fleet, {}};
  step.instance.robots.clear();
  step.instance.targets.assign(targets.begin(), targets.end());
  for (std::size_t i = 0; i < poses.size() && i < fleet.robots.size(); ++i) {
    if (!poses[i]) continue;
    step.fleet_index.push_back(static_cast<int>(i));
    step.instance.robots.push_back(fleet.robots[i]);
    step.instance.robots.back().pose = *poses[i];
  }
  return step;
}

void remap_robots(SolveResult& result, std::span<const int> fleet_index) {
  const auto remap = [&](int& robot) { robot = fleet_index[static_cast<std::size_t>(robot)]; };
  for (TeamAssignment& team : result.assignment.teams) std::ranges::for_each(team.robots, remap);
  std::ranges::for_each(result.assignment.idle_robots, remap);
  for (Backup& backup : result.backups) remap(backup.robot);
  if (result.robustness) std::ranges::for_each(result.robustness->attack, remap);
  if (NetworkReport* network = result.network ? &*result.network : nullptr)
    for (std::vector<int>* robots : {&network->duplicated_robots, &network->undecided_robots, &network->unmatched_robots})
      std::ranges::for_each(*robots, remap);
}

Plan Planner::plan(int step, std::span<const std::optional<Pose>> poses, std::span<const Estimate> targets,
                   const SearchMap* search) {
  const auto start = std::chrono::steady_clock::now();
  StepInstance at = step_instance(fleet_, poses, targets);
  const std::vector<int>& up = at.fleet_index;
  Plan plan;
  if (static_cast<int>(up.size()) >= fleet_.team_size) {
    build_quality_table(at.instance, table_, {.threads = settings_.execution.threads, .max_bytes = settings_.execution.max_memory_bytes});
    SolveOptions options{.algorithm = settings_.algorithm,
                         .execution = settings_.execution,
                         .seed = settings_.seed + static_cast<std::uint64_t>(step)};
    if (is_resilient(settings_.algorithm)) options.attacks = settings_.attacks;
    plan.result = solve(at.instance, table_, options);
  } else {
    plan.result.assignment = no_team(at, settings_.algorithm);
  }
  // The assignment's teams and backups carry out their actions; every other robot up is idle.
  plan.robots.assign(fleet_.robots.size(), RobotCommand{});
  for (const TeamAssignment& team : plan.result.assignment.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k)
      plan.robots[static_cast<std::size_t>(up[static_cast<std::size_t>(team.robots[k])])] = {RobotStatus::assigned,
                                                                                          team.actions[k], team.target};
  for (const Backup& backup : plan.result.backups)
    plan.robots[static_cast<std::size_t>(up[static_cast<std::size_t>(backup.robot)])] = {RobotStatus::assigned,
                                                                                        backup.action, backup.target};
  std::vector<int> idle;
  for (std::size_t r = 0; r < up.size(); ++r)
    if (plan.robots[static_cast<std::size_t>(up[r])].status != RobotStatus::assigned) idle.push_back(static_cast<int>(r));
  const std::vector<int>& uncovered = plan.result.assignment.uncovered_targets;
  std::vector<int> idle_actions;
  if (search) {
    idle_actions = search_actions(at.instance, idle, *search, uncovered);
  } else {
    for (const int r : idle) idle_actions.push_back(idle_action(at.instance, r, uncovered));
  }
  for (std::size_t k = 0; k < idle.size(); ++k)
    plan.robots[static_cast<std::size_t>(up[static_cast<std::size_t>(idle[k])])] = {RobotStatus::idle, idle_actions[k], -1};
  if (search && search->settings().find_value > 0.0) {  // assigned robots worth more searching join the search
    SearchMap looked = *search;
    for (std::size_t k = 0; k < idle.size(); ++k)
      looked.observe(pose_after_action(at.instance, idle[k], idle_actions[k]), sensing_region(at.instance, idle[k]));
    for (const SearchSwitch& s : switch_to_search(at.instance, plan.result.assignment, std::move(looked)))
      plan.robots[static_cast<std::size_t>(up[static_cast<std::size_t>(s.robot)])] = {RobotStatus::idle, s.action, -1};
  }
  remap_robots(plan.result, up);
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

Assignment no_team(const StepInstance& step, Algorithm algorithm) {
  Assignment assignment;
  assignment.algorithm = algorithm;
  assignment.team_size = step.instance.team_size;
  for (std::size_t r = 0; r < step.fleet_index.size(); ++r) assignment.idle_robots.push_back(static_cast<int>(r));
  for (std::size_t j = 0; j < step.instance.targets.size(); ++j) assignment.uncovered_targets.push_back(static_cast<int>(j));
  return assignment;
}

}  // namespace mrtt
