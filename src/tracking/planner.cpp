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

/// The action that ends closest to `goal`; among those ending equally close (turning in place,
/// or the same translation with different turns), the one that leaves the goal most nearly
/// ahead, so that a field of view comes round to it.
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

}  // namespace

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

Plan Planner::plan(int step, std::span<const std::optional<Pose>> poses, std::span<const Estimate> targets) {
  return plan_step(step, poses, targets, {}, nullptr);
}

Plan Planner::plan(int step, std::span<const std::optional<Pose>> poses, std::span<const std::vector<Estimate>> beliefs,
                   const Communication& radio) {
  const std::size_t robots = fleet_.robots.size();
  if (beliefs.size() != robots)
    throw InvalidInput("beliefs", std::to_string(beliefs.size()) + " lists for " + std::to_string(robots) + " robots");
  for (std::size_t i = 0; i < beliefs.size(); ++i)
    if (beliefs[i].size() != beliefs[0].size())
      throw InvalidInput("beliefs[" + std::to_string(i) + "]", std::to_string(beliefs[i].size()) + " targets, robot 0 has " +
                                                                  std::to_string(beliefs[0].size()));
  validate(radio, static_cast<int>(robots));
  const auto first_up = std::ranges::find_if(poses, [](const std::optional<Pose>& pose) { return pose.has_value(); });
  // The instance's targets only size the step: every robot plans on its own beliefs.
  const std::span<const Estimate> targets =
      first_up == poses.end() ? std::span<const Estimate>() : beliefs[static_cast<std::size_t>(first_up - poses.begin())];
  return plan_step(step, poses, targets, beliefs, &radio);
}

Plan Planner::plan_step(int step, std::span<const std::optional<Pose>> poses, std::span<const Estimate> targets,
                        std::span<const std::vector<Estimate>> beliefs, const Communication* radio) {
  const auto start = std::chrono::steady_clock::now();
  // The step's instance holds the robots up; up[r] is instance robot r's index in the fleet.
  Instance instance = fleet_;
  instance.robots.clear();
  instance.targets.assign(targets.begin(), targets.end());
  std::vector<int> up;
  for (std::size_t i = 0; i < poses.size() && i < fleet_.robots.size(); ++i) {
    if (!poses[i]) continue;
    up.push_back(static_cast<int>(i));
    instance.robots.push_back(fleet_.robots[i]);
    instance.robots.back().pose = *poses[i];
  }

  Plan plan;
  if (radio && static_cast<int>(up.size()) >= fleet_.team_size) {
    // The radio among the robots up, in their indices; each plans on its own beliefs.
    std::vector<int> index(fleet_.robots.size(), -1);
    for (std::size_t r = 0; r < up.size(); ++r) index[static_cast<std::size_t>(up[r])] = static_cast<int>(r);
    Communication among_up = *radio;
    if (radio->links) {
      among_up.links.emplace();
      for (const auto& [a, b] : *radio->links)
        if (index[static_cast<std::size_t>(a)] >= 0 && index[static_cast<std::size_t>(b)] >= 0)
          among_up.links->push_back({index[static_cast<std::size_t>(a)], index[static_cast<std::size_t>(b)]});
    }
    std::vector<std::vector<Estimate>> own;
    for (const int robot : up) own.push_back(beliefs[static_cast<std::size_t>(robot)]);
    NetworkRun run = simulate_network(instance, settings_.algorithm, among_up,
                                      {.execution = settings_.execution, .step = static_cast<std::uint64_t>(step), .beliefs = own});
    plan.result = {.assignment = std::move(run.assignment), .network = std::move(run.network)};
    for (const auto& [a, b] : run.dropped_links)
      plan.dropped_links.push_back({up[static_cast<std::size_t>(a)], up[static_cast<std::size_t>(b)]});
    // Each robot carries out its own decision: a team that lost a duplicate claim still goes
    // for its target, since none of its members can know of the tie-break.
    plan.robots.assign(fleet_.robots.size(), RobotCommand{});
    for (std::size_t r = 0; r < up.size(); ++r) {
      const Decision& decision = run.decisions[r];
      if (decision.idle()) continue;
      const auto self = std::ranges::find(decision.team, static_cast<int>(r)) - decision.team.begin();
      plan.robots[static_cast<std::size_t>(up[r])] = {RobotStatus::assigned, decision.actions[static_cast<std::size_t>(self)],
                                                      decision.target};
    }
  } else if (static_cast<int>(up.size()) >= fleet_.team_size) {
    build_quality_table(instance, table_, {.threads = settings_.execution.threads, .max_bytes = settings_.execution.max_memory_bytes});
    SolveOptions options{.algorithm = settings_.algorithm,
                         .execution = settings_.execution,
                         .seed = settings_.seed + static_cast<std::uint64_t>(step)};
    if (is_resilient(settings_.algorithm)) options.attacks = settings_.attacks;
    plan.result = solve(instance, table_, options);
  } else {
    plan.result.assignment.algorithm = settings_.algorithm;
    plan.result.assignment.team_size = fleet_.team_size;
    for (std::size_t r = 0; r < up.size(); ++r) plan.result.assignment.idle_robots.push_back(static_cast<int>(r));
    for (std::size_t j = 0; j < targets.size(); ++j) plan.result.assignment.uncovered_targets.push_back(static_cast<int>(j));
  }

  if (plan.robots.empty()) {  // central: the assignment's teams and backups
    plan.robots.assign(fleet_.robots.size(), RobotCommand{});
    for (const TeamAssignment& team : plan.result.assignment.teams)
      for (std::size_t k = 0; k < team.robots.size(); ++k)
        plan.robots[static_cast<std::size_t>(up[static_cast<std::size_t>(team.robots[k])])] = {
            RobotStatus::assigned, team.actions[k], team.target};
    for (const Backup& backup : plan.result.backups)
      plan.robots[static_cast<std::size_t>(up[static_cast<std::size_t>(backup.robot)])] = {RobotStatus::assigned,
                                                                                          backup.action, backup.target};
  }
  for (std::size_t r = 0; r < up.size(); ++r) {
    RobotCommand& command = plan.robots[static_cast<std::size_t>(up[r])];
    if (command.status == RobotStatus::assigned) continue;
    if (radio) instance.targets = beliefs[static_cast<std::size_t>(up[r])];  // what this robot knows
    command = {RobotStatus::idle, idle_action(instance, static_cast<int>(r), plan.result.assignment.uncovered_targets), -1};
  }
  for (TeamAssignment& team : plan.result.assignment.teams)
    for (int& robot : team.robots) robot = up[static_cast<std::size_t>(robot)];
  for (int& robot : plan.result.assignment.idle_robots) robot = up[static_cast<std::size_t>(robot)];
  for (Backup& backup : plan.result.backups) backup.robot = up[static_cast<std::size_t>(backup.robot)];
  if (plan.result.robustness)
    for (int& robot : plan.result.robustness->attack) robot = up[static_cast<std::size_t>(robot)];
  if (NetworkReport* network = plan.result.network ? &*plan.result.network : nullptr)
    for (std::vector<int>* robots : {&network->duplicated_robots, &network->undecided_robots, &network->unmatched_robots})
      for (int& robot : *robots) robot = up[static_cast<std::size_t>(robot)];
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return plan;
}

}  // namespace mrtt
