#include "mrtt/sim/radio_plan.hpp"

#include <algorithm>
#include <chrono>
#include <string>

#include "mrtt/decentralized/network.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

RadioPlan plan_over_radio(const Planner& planner, int step, std::span<const std::optional<Pose>> poses,
                          std::span<const std::vector<Estimate>> beliefs, const Communication& radio, IdleTargets idle) {
  const auto start = std::chrono::steady_clock::now();
  const Instance& fleet = planner.fleet();
  const PlannerSettings& settings = planner.settings();
  const std::size_t robots = fleet.robots.size();
  if (beliefs.size() != robots)
    throw InvalidInput("beliefs", std::to_string(beliefs.size()) + " lists for " + std::to_string(robots) + " robots");
  for (std::size_t i = 0; i < beliefs.size(); ++i)
    if (beliefs[i].size() != beliefs[0].size())
      throw InvalidInput("beliefs[" + std::to_string(i) + "]", std::to_string(beliefs[i].size()) + " targets, robot 0 has " +
                                                                  std::to_string(beliefs[0].size()));
  validate(radio, static_cast<int>(robots));
  // The instance's targets only size the step: every robot plans on its own beliefs.
  const auto first_up = std::ranges::find_if(poses, [](const std::optional<Pose>& pose) { return pose.has_value(); });
  StepInstance at = step_instance(
      fleet, poses,
      first_up == poses.end() ? std::span<const Estimate>() : beliefs[static_cast<std::size_t>(first_up - poses.begin())]);
  const std::vector<int>& up = at.fleet_index;

  RadioPlan result;
  Plan& plan = result.plan;
  plan.robots.assign(robots, RobotCommand{});
  result.known_covered.resize(robots);
  if (static_cast<int>(up.size()) >= fleet.team_size) {
    // The radio among the robots up, in their indices.
    std::vector<int> index(robots, -1);
    for (std::size_t r = 0; r < up.size(); ++r) index[static_cast<std::size_t>(up[r])] = static_cast<int>(r);
    Communication among_up = radio;
    if (radio.links) {
      among_up.links.emplace();
      for (const auto& [a, b] : *radio.links)
        if (index[static_cast<std::size_t>(a)] >= 0 && index[static_cast<std::size_t>(b)] >= 0)
          among_up.links->push_back({index[static_cast<std::size_t>(a)], index[static_cast<std::size_t>(b)]});
    }
    std::vector<std::vector<Estimate>> own;
    for (const int robot : up) own.push_back(beliefs[static_cast<std::size_t>(robot)]);
    NetworkRun run = simulate_network(at.instance, settings.algorithm, among_up,
                                      {.execution = settings.execution, .step = static_cast<std::uint64_t>(step), .beliefs = own});
    plan.result = {.assignment = std::move(run.assignment), .network = std::move(run.network)};
    for (const auto& [a, b] : run.dropped_links)
      result.dropped_links.push_back({up[static_cast<std::size_t>(a)], up[static_cast<std::size_t>(b)]});
    // Each robot carries out its own decision: a team that lost a duplicate claim still goes
    // for its target, since none of its members can know of the tie-break.
    for (std::size_t r = 0; r < up.size(); ++r) {
      plan.robots[static_cast<std::size_t>(up[r])] = command_of(run.decisions[r], static_cast<int>(r));
      result.known_covered[static_cast<std::size_t>(up[r])] = std::move(run.known_covered[r]);
    }
  } else {
    plan.result.assignment = no_team(at, settings.algorithm);
  }
  for (std::size_t r = 0; r < up.size(); ++r) {
    RobotCommand& command = plan.robots[static_cast<std::size_t>(up[r])];
    if (command.status == RobotStatus::assigned) continue;
    at.instance.targets = beliefs[static_cast<std::size_t>(up[r])];  // what this robot knows
    std::vector<int> unknown;  // the targets it knows no team for
    for (int j = 0; j < static_cast<int>(at.instance.targets.size()); ++j)
      if (!std::ranges::binary_search(result.known_covered[static_cast<std::size_t>(up[r])], j)) unknown.push_back(j);
    const std::vector<int>& uncovered = idle == IdleTargets::known ? unknown : plan.result.assignment.uncovered_targets;
    command = {RobotStatus::idle, idle_action(at.instance, static_cast<int>(r), uncovered), -1};
  }
  remap_robots(plan.result, up);
  plan.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace mrtt
