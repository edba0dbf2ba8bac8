#include "mrtt/sim/simulator.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "decentralized/broadcast_rounds.hpp"
#include "mrtt/decentralized/network.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/robot_tracker.hpp"

namespace mrtt {

namespace {

/// A filter that has left the representable range (e.g. a huge process noise on a target no
/// robot sees) must stop the run with the step and target, never reach the outputs as NaN or inf.
void check_estimate(const Estimate& estimate, int step, std::size_t target, const char* stage) {
  const Eigen::Matrix2d& P = estimate.covariance;
  if (estimate.mean.allFinite() && P.allFinite() && P(0, 0) > 0.0 && P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0) > 0.0) return;
  throw std::runtime_error("step " + std::to_string(step) + ", target " + std::to_string(target) + ": the " +
                           stage + " estimate is no longer finite and positive definite (covariance trace " +
                           std::to_string(P.trace()) + ")");
}

/// Who measures each covered target: its team with its backups, robots increasing.
std::vector<TeamAssignment> measuring_teams(const Assignment& plan) {
  std::vector<TeamAssignment> teams = plan.teams;
  for (const Backup& backup : plan.backups)
    for (TeamAssignment& team : teams)
      if (team.target == backup.target) {
        const auto at = std::upper_bound(team.robots.begin(), team.robots.end(), backup.robot) - team.robots.begin();
        team.robots.insert(team.robots.begin() + at, backup.robot);
        team.actions.insert(team.actions.begin() + at, backup.action);
      }
  return teams;
}

/// Decentralized: each target is measured by the robots whose own decision claims it, robots
/// increasing, so two groups that claimed one target unaware of each other both measure it.
/// The assignment's targets first, in its order (with every decision agreeing, its teams), then
/// the others increasing.
std::vector<TeamAssignment> claiming_teams(const Assignment& plan, std::span<const RobotCommand> commands) {
  std::vector<int> targets;
  for (const TeamAssignment& team : plan.teams) targets.push_back(team.target);
  std::vector<int> others;
  for (const RobotCommand& command : commands)
    if (command.status == RobotStatus::assigned && std::ranges::find(targets, command.target) == targets.end())
      others.push_back(command.target);
  std::ranges::sort(others);
  targets.insert(targets.end(), others.begin(), std::unique(others.begin(), others.end()));
  std::vector<TeamAssignment> teams;
  for (const int target : targets) {
    TeamAssignment& team = teams.emplace_back();
    team.target = target;
    for (std::size_t i = 0; i < commands.size(); ++i)
      if (commands[i].status == RobotStatus::assigned && commands[i].target == target)
        team.robots.push_back(static_cast<int>(i)), team.actions.push_back(commands[i].action);
  }
  return teams;
}

/// The robots of `plan` (fleet indices) whose loss costs it most, `attacks` of them, on the
/// step's instance: every robot at `poses`, the targets' predicted estimates.
std::vector<int> worst_attack(const Scenario& scenario, std::span<const Pose> poses, std::span<const Estimate> targets,
                              const Assignment& plan, int attacks) {
  Instance instance = planning_instance(scenario);
  for (std::size_t i = 0; i < poses.size(); ++i) instance.robots[i].pose = poses[i];
  instance.targets.assign(targets.begin(), targets.end());
  return evaluate_robustness(instance, plan, attacks, 1e6).attack;
}

/// The step's measurements shared over `graph` (DESIGN.md §6 "Closed loop"): each robot up starts
/// with its own and broadcasts what is new to it each round, until no robot has news or the
/// radio's max_rounds (default: one per robot).
detail::RoundAccount exchange_measurements(std::vector<RobotTracker>& trackers, const std::vector<std::vector<int>>& graph,
                                           std::span<const std::optional<Pose>> poses, const Communication& radio, int step,
                                           std::span<const TargetObservation> observations) {
  const std::size_t N = trackers.size();
  for (std::size_t i = 0; i < N; ++i)
    if (poses[i]) trackers[i].begin_exchange(observations);
  using Observations = std::vector<SharedObservation>;
  return detail::run_rounds<Observations>(
      radio, graph,
      {.traffic = RadioTraffic::measurements,
       .step = static_cast<std::uint64_t>(step),
       .last_round = radio.max_rounds.value_or(static_cast<int>(N))},
      [&](std::size_t i) -> std::optional<detail::Broadcast<Observations>> {
        if (!poses[i]) return std::nullopt;
        Observations news = trackers[i].outbox();
        if (news.empty()) return std::nullopt;
        const std::int64_t bytes = broadcast_bytes(news);
        return detail::Broadcast<Observations>{std::move(news), bytes};
      },
      [&](std::size_t receiver, const Observations& news) { trackers[receiver].receive(news); },
      [](bool any_sent) { return !any_sent; });
}

/// The largest distance between two robots' estimates of `target`, among the robots up.
double belief_spread(const std::vector<std::vector<Estimate>>& beliefs, std::span<const std::optional<Pose>> poses,
                     std::size_t target) {
  double spread = 0.0;
  for (std::size_t a = 0; a < beliefs.size(); ++a)
    for (std::size_t b = a + 1; b < beliefs.size(); ++b)
      if (poses[a] && poses[b]) spread = std::max(spread, (beliefs[a][target].mean - beliefs[b][target].mean).norm());
  return spread;
}

/// Links of the decentralized loop's graph per step, as recorded: the explicit links, else the
/// pairs within comm_range of robots spread uniformly over the world (all pairs at inf).
double expected_links(const Scenario& scenario) {
  const Communication& radio = scenario.communication->radio;
  if (radio.links) return static_cast<double>(radio.links->size());
  const double robots = static_cast<double>(scenario.robots.size()), pairs = robots * (robots - 1.0) / 2.0;
  const double disc = std::numbers::pi * radio.comm_range * radio.comm_range;  // inf at inf
  return pairs * std::min(1.0, disc / (scenario.world_width * scenario.world_height));
}

}  // namespace

/// The tracking core and the world it runs in: one target bank for the team, or (decentralized)
/// one tracker per robot.
struct Simulator::Loop {
  World world;
  TargetBank targets;
  Planner planner;
  std::vector<RobotTracker> trackers{};

  /// The banks the step predicts and checks: the team's, or every robot's.
  std::vector<TargetBank*> banks() {
    std::vector<TargetBank*> banks;
    if (trackers.empty()) banks.push_back(&targets);
    for (RobotTracker& tracker : trackers) banks.push_back(&tracker.bank());
    return banks;
  }
};

Simulator::Simulator(Scenario scenario, SimulationOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)) {
  World world(scenario_);  // validates
  TargetBank targets(tracker_models(scenario_), world.initial_estimates(), scenario_.sensor_noise, scenario_.dt);
  PlannerSettings settings = planner_settings(scenario_);
  settings.threads = options_.threads;
  settings.max_memory_bytes = options_.max_memory_bytes;
  settings.max_evaluations = options_.max_evaluations;
  settings.stop = options_.stop;
  std::vector<RobotTracker> trackers;
  if (scenario_.communication)
    for (std::size_t i = 0; i < scenario_.robots.size(); ++i)
      trackers.emplace_back(static_cast<int>(i), targets, scenario_.communication->radio.hops);
  loop_ = std::make_unique<Loop>(
      Loop{std::move(world), std::move(targets), Planner(planning_instance(scenario_), settings), std::move(trackers)});
  const World& w = loop_->world;
  for (const Pose& pose : w.robots()) current_.robots.push_back({pose, RobotStatus::idle, -1, -1});
  for (std::size_t j = 0; j < w.targets().size(); ++j)
    current_.targets.push_back({w.targets()[j], w.initial_estimates()[j], {}});
  if (scenario_.communication) current_.beliefs.assign(scenario_.robots.size(), w.initial_estimates());
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

const StepRecord& Simulator::step() {
  if (done()) return current_;
  Loop& loop = *loop_;
  StepRecord next;
  next.step = current_.step + 1;
  next.time = next.step * scenario_.dt;

  // Predict every target to the step's end, when the measurements are taken; plan with the
  // robots that are up.
  const bool decentralized = scenario_.communication.has_value();
  std::vector<std::vector<Estimate>> beliefs;  // decentralized: each robot's own
  for (TargetBank* bank : loop.banks()) {
    bank->predict_to(next.time);
    for (int j = 0; j < bank->size(); ++j) check_estimate(bank->estimate(j), next.step, static_cast<std::size_t>(j), "predicted");
    if (decentralized) beliefs.push_back(bank->estimates());
  }
  std::vector<std::optional<Pose>> poses(scenario_.robots.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!is_down(scenario_, static_cast<int>(i), next.step)) poses[i] = current_.robots[i].pose;
  std::vector<std::array<int, 2>> links;
  std::vector<std::vector<int>> graph;
  Communication radio;
  if (decentralized) {
    links = links_at(*scenario_.communication, poses, next.step);
    graph = neighbours_over(links, static_cast<int>(poses.size()));
    radio = scenario_.communication->radio;
    radio.links = links;
  }
  const Plan plan = decentralized ? loop.planner.plan(next.step, poses, beliefs, radio)
                                  : loop.planner.plan(next.step, poses, loop.targets.estimates());
  next.planning_seconds = plan.seconds;
  next.planned_value = plan.assignment.value;
  std::vector<RobotCommand> commands = plan.robots;
  for (const AdversarialFailure& attack : scenario_.adversarial_failures) {
    if (attack.step != next.step) continue;
    std::vector<Pose> now;
    for (const RobotRecord& robot : current_.robots) now.push_back(robot.pose);
    for (const int robot : worst_attack(scenario_, now, loop.targets.estimates(), plan.assignment, attack.attacks)) {
      scenario_.failures.push_back({robot, next.step});
      loop.world.add_failure({robot, next.step});
      commands[static_cast<std::size_t>(robot)] = {};
    }
  }

  // Act and move; each team measures its target; each target's filter takes the stacked measurements.
  std::vector<Action> actions(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (commands[i].action >= 0) actions[i] = loop.planner.action(static_cast<int>(i), commands[i].action);
  loop.world.advance(actions);
  const std::vector<TeamAssignment> teams =
      decentralized ? claiming_teams(plan.assignment, commands) : measuring_teams(plan.assignment);
  const std::vector<TargetObservation> observations = loop.world.observe(teams);
  detail::RoundAccount exchange;
  if (decentralized) {
    exchange = exchange_measurements(loop.trackers, graph, poses, radio, next.step, observations);
    for (std::size_t i = 0; i < poses.size(); ++i)
      if (poses[i]) loop.trackers[i].fuse();
    beliefs.clear();
    for (const RobotTracker& tracker : loop.trackers) beliefs.push_back(tracker.bank().estimates());
  } else {
    loop.targets.fuse(observations);
  }
  // The estimate a record shows: the team's, or (decentralized) the first robot up's.
  const auto shown = std::ranges::find_if(poses, [](const std::optional<Pose>& pose) { return pose.has_value(); });
  const TargetBank& bank =
      decentralized ? loop.trackers[shown == poses.end() ? 0 : static_cast<std::size_t>(shown - poses.begin())].bank() : loop.targets;

  for (std::size_t i = 0; i < poses.size(); ++i) {
    const RobotCommand& command = commands[i];
    next.robots.push_back({loop.world.robots()[i], command.status, command.action, command.target});
  }
  for (std::size_t j = 0; j < scenario_.targets.size(); ++j)
    next.targets.push_back({loop.world.targets()[j], bank.estimate(static_cast<int>(j)), {}});
  for (const TargetObservation& observation : observations)
    next.targets[static_cast<std::size_t>(observation.target)].measured = true;
  for (const TeamAssignment& team : teams) {
    next.targets[static_cast<std::size_t>(team.target)].robots = team.robots;
    for (const TargetBank* member : loop.banks())
      check_estimate(member->estimate(team.target), next.step, static_cast<std::size_t>(team.target), "updated");
  }
  if (decentralized) {
    for (std::size_t j = 0; j < next.targets.size(); ++j) next.targets[j].spread = belief_spread(beliefs, poses, j);
    RadioRecord record{.exchange_rounds = exchange.rounds, .exchange_bytes = exchange.bytes};
    if (plan.assignment.network) record.planning = *plan.assignment.network;
    for (const std::array<int, 2>& link : links)
      record.links.push_back({link[0], link[1], std::ranges::binary_search(plan.dropped_links, link) ||
                                                    std::ranges::binary_search(exchange.dropped_links, link)});
    next.radio = std::move(record);
    next.beliefs = std::move(beliefs);
  }
  current_ = std::move(next);
  return current_;
}

std::size_t simulation_bytes(const Scenario& scenario) {
  // Per step: the records, plus the text of the CSV tables and the replay page, all held at
  // once while the files are written: about 400 bytes per robot and per target (calibrated on
  // large.yaml: 8000 steps peak at 281 MB). The decentralized loop also records every robot's
  // own estimates and the step's links (a record, and a list of three in the replay page).
  const double robots = static_cast<double>(scenario.robots.size()), targets = static_cast<double>(scenario.targets.size());
  double per_step = static_cast<double>(sizeof(StepRecord)) + robots * (sizeof(RobotRecord) + 400.0) +
                    targets * (sizeof(TargetRecord) + sizeof(int) * scenario.tracker.team_size + 400.0);
  if (scenario.communication)
    per_step += robots * (sizeof(std::vector<Estimate>) + targets * sizeof(Estimate)) +
                expected_links(scenario) * (sizeof(LinkRecord) + 120.0);
  const double bytes = (static_cast<double>(std::max(scenario.steps, 0)) + 1.0) * per_step;
  return bytes >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes);
}

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options, std::exception_ptr* error) {
  check_memory_limit(static_cast<double>(simulation_bytes(scenario)), options.max_memory_bytes,
                     "the records and outputs of " + std::to_string(scenario.steps) + " steps of " +
                         std::to_string(scenario.robots.size()) + " robots and " + std::to_string(scenario.targets.size()) +
                         " targets",
                     "need about");
  Simulator simulator(scenario, options);
  SimulationResult result{simulator.scenario(), {simulator.current()}};
  result.steps.reserve(static_cast<std::size_t>(scenario.steps) + 1);
  while (!simulator.done() && !options.stop.stop_requested()) {
    try {
      result.steps.push_back(simulator.step());
    } catch (const Stopped&) {  // the step under way gave up: the result ends with the last one done
      break;
    } catch (...) {
      if (!error) throw;
      *error = std::current_exception();
      break;
    }
    if (options.progress) options.progress(simulator.current().step, scenario.steps);
  }
  return result;
}

double mean_estimation_error(const StepRecord& step) {
  double sum = 0.0;
  for (const TargetRecord& t : step.targets) sum += (t.estimate.mean - t.truth).norm();
  return step.targets.empty() ? 0.0 : sum / static_cast<double>(step.targets.size());
}

double mean_covariance_trace(const StepRecord& step) {
  double sum = 0.0;
  for (const TargetRecord& t : step.targets) sum += t.estimate.covariance.trace();
  return step.targets.empty() ? 0.0 : sum / static_cast<double>(step.targets.size());
}

SimulationSummary summarize(const SimulationResult& result) {
  SimulationSummary summary;
  if (result.steps.empty()) return summary;
  // Steps 1..T; a run of zero steps summarises its initial state.
  const auto first = result.steps.size() > 1 ? result.steps.begin() + 1 : result.steps.begin();
  const double count = static_cast<double>(result.steps.end() - first);
  std::vector<double> planning;
  for (auto it = first; it != result.steps.end(); ++it) {
    summary.mean_trace += mean_covariance_trace(*it) / count;
    summary.mean_error += mean_estimation_error(*it) / count;
    planning.push_back(it->planning_seconds);
    if (!it->radio) continue;
    const auto up = std::ranges::count_if(it->robots, [](const RobotRecord& r) { return r.status != RobotStatus::failed; });
    summary.mean_rounds += it->radio->planning.rounds / count;
    summary.max_rounds = std::max(summary.max_rounds, it->radio->planning.rounds);
    if (up > 0) summary.mean_bytes_per_robot += static_cast<double>(it->radio->bytes()) / static_cast<double>(up) / count;
    for (const TargetRecord& t : it->targets) summary.max_spread = std::max(summary.max_spread, t.spread);
  }
  summary.final_trace = mean_covariance_trace(result.steps.back());
  summary.final_error = mean_estimation_error(result.steps.back());
  std::sort(planning.begin(), planning.end());
  const std::size_t n = planning.size();
  summary.median_planning_seconds = n % 2 ? planning[n / 2] : 0.5 * (planning[n / 2 - 1] + planning[n / 2]);
  summary.max_planning_seconds = planning.back();
  return summary;
}

}  // namespace mrtt
