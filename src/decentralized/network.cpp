#include "mrtt/decentralized/network.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <string>

#include "binomial.hpp"
#include "decentralized/broadcast_rounds.hpp"
#include "decentralized/greedy_order.hpp"
#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"

namespace mrtt {

namespace {

/// A robot's team as the network formed it: every member committed to the same decision.
struct FormedTeam {
  Decision decision;
  bool kept = true;
};

std::vector<FormedTeam> formed_teams(std::span<const RobotPlanner> planners, NetworkReport& report) {
  std::vector<FormedTeam> teams;
  for (const RobotPlanner& planner : planners) {
    if (planner.timed_out()) {
      report.undecided_robots.push_back(planner.robot());
      continue;
    }
    const Decision& d = planner.decision();
    if (d.idle() || d.quality <= 0.0) continue;  // no team of quality 0 is formed, as in assignment_from_teams
    const bool agreed = std::ranges::all_of(d.team, [&](int member) {
      const RobotPlanner& other = planners[static_cast<std::size_t>(member)];
      return other.decided() && other.decision().target == d.target && other.decision().team == d.team &&
             other.decision().actions == d.actions;
    });
    if (!agreed) report.unmatched_robots.push_back(planner.robot());
    else if (d.team.front() == planner.robot()) teams.push_back({d});  // once, by its first member
  }
  // Of the teams claiming one target, the first in greedy order counts.
  for (FormedTeam& team : teams)
    for (const FormedTeam& other : teams) {
      const Decision &a = team.decision, &b = other.decision;
      if (&team != &other && a.target == b.target &&
          detail::greedy_precedes(b.quality, b.team, b.target, a.quality, a.team, a.target))
        team.kept = false;
    }
  return teams;
}

/// Per robot, the robots of its component of the graph (itself included): all it can ever hear
/// of. The links are counted on the way, so neither needs the graph built.
struct Components {
  std::vector<int> size_of;
  double links = 0.0;
};

/// Every robot of the instance at its pose: all are up.
std::vector<std::optional<Pose>> poses_of(const Instance& instance) {
  std::vector<std::optional<Pose>> poses;
  for (const RobotSpec& robot : instance.robots) poses.emplace_back(robot.pose);
  return poses;
}

Components components(const Instance& instance, const Communication& communication) {
  const std::size_t N = instance.robots.size();
  std::vector<std::size_t> parent(N);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t r) {
    while (parent[r] != r) r = parent[r] = parent[parent[r]];
    return r;
  };
  Components result;
  for_each_link(communication, {}, poses_of(instance), 0, [&](int a, int b) {
    parent[root(static_cast<std::size_t>(a))] = root(static_cast<std::size_t>(b)), ++result.links;
  });
  std::vector<int> members(N, 0);
  for (std::size_t r = 0; r < N; ++r) ++members[root(r)];
  result.size_of.resize(N);
  for (std::size_t r = 0; r < N; ++r) result.size_of[r] = members[root(r)];
  return result;
}

/// About what the simulated network holds at once, as the protocols keep it: in every robot's
/// planner its estimates of the targets and a bid per target, the states and bids of the robots
/// it hears of (at most its component) and the quality rows it computes, a bit or two per fleet
/// robot; the round's messages, each with a bit per robot and what it relays; the graph.
/// Gather's planners build their tables one at a time per thread. Against the peaks measured
/// (above the process's own 11 MB): 2000 robots that hear nobody (n = 1, M = 50) 0.9 to 1.9 of
/// them, 150 that all hear each other (n = 2, M = 30) 1.2 to 1.4, 500 (n = 1, M = 50) 1.5 to 2.2:
/// it errs above where the messages are many.
double network_bytes(const Instance& instance, Algorithm algorithm, const Components& reach, int threads, bool lossy) {
  const double N = static_cast<double>(instance.robots.size()), M = static_cast<double>(instance.targets.size());
  const int n = instance.team_size;
  const bool gather = algorithm == Algorithm::gather, auction = algorithm == Algorithm::auction;
  constexpr double node = 56.0;  // a std::map or std::set node's links, key and allocation
  double actions = 0.0;          // a robot's action set, on average, with its allocation
  for (std::size_t r = 0; r < instance.robots.size(); ++r) actions += static_cast<double>(robot_actions(instance, static_cast<int>(r)).size());
  actions = actions / N * sizeof(Action) + 16.0;
  const double state = sizeof(RobotState) + actions, bid = sizeof(Bid) + 2.0 * (16.0 + 4.0 * n);  // with what they point to
  // Per fleet robot: distributed-greedy's bits of whom it heard and which robots are taken.
  // Per target: the robot's estimate; distributed-greedy's best pair, held and relayed, or the
  // auction's best claim on it. Per robot heard of: its local step's robot; the state held and
  // relayed; distributed-greedy's best pair and acceptance, or the auction's word and best claim
  // holding it, each with its mark of change, and one relayed.
  constexpr double planner = 4096.0;  // the planner itself, its view and buffers (measured)
  double per_robot = 0.0, per_target = sizeof(Estimate), per_heard = sizeof(RobotSpec) + actions + sizeof(int);
  if (gather || n > 1) per_heard += node + state + node + 3.0 * sizeof(int) + state;
  if (algorithm == Algorithm::distributed_greedy)
    per_robot += 2.0 / 8.0, per_target += node + 2.0 * bid, per_heard += 2.0 * (node + bid + node) + bid;
  if (auction) per_target += sizeof(const Bid*), per_heard += node + bid + node + node + sizeof(const Bid*) + bid;
  const double row = 4.0 * n + M * (sizeof(double) + 4.0 * n);  // a team's members and its weights and actions per target
  double total = 0.0, largest_table = 0.0;
  for (const int heard : reach.size_of) {
    total += planner + N * per_robot + M * per_target + heard * per_heard;
    // On a lossy radio distributed-greedy's round message carries all its slots (encoded and
    // decoded); the auction keeps when it learned each word, or its own messages of two epochs.
    if (lossy && algorithm == Algorithm::distributed_greedy) total += (M + 2.0 * heard) * (bid + 20.0 + 8.0 * n + 8.0);
    if (lossy && auction) total += heard * node + 2.0 * (node + sizeof(Message) + 2.0 * bid);
    if (gather)
      largest_table = std::max(largest_table, detail::binomial<double>(heard, n) * row);
    else  // the teams with it among those it hears of, of which it owns about 1/n
      total += detail::binomial<double>(heard - 1, n - 1) * (4.0 * n + row / n);
  }
  total += std::min(static_cast<double>(std::max(threads, 1)), N) * largest_table;
  // And per link end, on a lossy radio: what a robot keeps of the neighbour's newest message (its
  // heard bits, where the state flood runs; the auction's epoch report and two epochs' messages).
  if (lossy && auction) total += 2.0 * reach.links * (N / 8.0 + 4.0 * node + 2.0 * (sizeof(Message) + 2.0 * bid));
  else if (lossy) total += 2.0 * reach.links * ((gather || n > 1 ? N / 8.0 + 2.0 * node : 0.0) + node);
  total += N * (sizeof(std::optional<Message>) + N / 8.0);
  return total + 2.0 * reach.links * sizeof(int) + N * sizeof(std::vector<int>);
}

}  // namespace

std::vector<std::vector<int>> communication_graph(const Instance& instance, const Communication& communication) {
  return neighbours_over(links_at(communication, {}, poses_of(instance), 0), static_cast<int>(instance.robots.size()));
}

int graph_diameter(const std::vector<std::vector<int>>& neighbours) {
  const std::size_t N = neighbours.size();
  int diameter = 0;
  for (std::size_t source = 0; source < N; ++source) {
    std::vector<int> distance(N, -1);
    std::queue<int> frontier;
    distance[source] = 0, frontier.push(static_cast<int>(source));
    std::size_t reached = 1;
    while (!frontier.empty()) {
      const int at = frontier.front();
      frontier.pop();
      for (int next : neighbours[static_cast<std::size_t>(at)])
        if (distance[static_cast<std::size_t>(next)] < 0) {
          distance[static_cast<std::size_t>(next)] = distance[static_cast<std::size_t>(at)] + 1, ++reached;
          diameter = std::max(diameter, distance[static_cast<std::size_t>(next)]);
          frontier.push(next);
        }
    }
    if (reached < N) return -1;
  }
  return diameter;
}

NetworkRun simulate_network(const Instance& instance, Algorithm algorithm, const Communication& communication,
                            const NetworkOptions& options) {
  validate(instance);
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  validate(communication, N);
  validate(options.execution);
  check_memory_limit(network_bytes(instance, algorithm, components(instance, communication), options.execution.threads,
                                   communication.drop_probability > 0.0),
                     options.execution.max_memory_bytes,
                     "the " + std::string(to_string(algorithm)) + " network of " + std::to_string(N) + " robots and " +
                         std::to_string(M) + " targets");
  const std::vector<std::vector<int>> neighbours = communication_graph(instance, communication);
  const RobotPlannerSettings settings{
      .hops = communication.hops,
      .max_rounds = communication.max_rounds,
      .patience = options.patience,
      .drop_probability = communication.drop_probability};

  if (!options.beliefs.empty() && options.beliefs.size() != static_cast<std::size_t>(N))
    throw InvalidInput("beliefs", std::to_string(options.beliefs.size()) + " robots' beliefs for " + std::to_string(N) + " robots");
  std::vector<RobotPlanner> planners;
  for (int i = 0; i < N; ++i) {
    RobotView view = robot_view(instance, i);
    if (!options.beliefs.empty()) {
      const std::vector<Estimate>& own = options.beliefs[static_cast<std::size_t>(i)];
      if (own.size() != instance.targets.size())
        throw InvalidInput("beliefs[" + std::to_string(i) + "]", std::to_string(own.size()) + " estimates for " +
                                                                     std::to_string(M) + " targets");
      view.targets = own;
    }
    planners.emplace_back(algorithm, std::move(view), settings);
  }

  NetworkReport report;
  report.diameter = graph_diameter(neighbours);
  // Round max_rounds + 1 has no broadcast and gives every robot still undecided the idle
  // decision (RobotPlanner::timed_out), so the rounds end there at the latest. Each broadcast
  // goes through its encoding, as over any real transport.
  const detail::RoundAccount account = detail::run_rounds<Message>(
      communication, neighbours,
      {.traffic = RadioTraffic::planning,
       .step = options.step,
       .partitions = options.partitions,
       .threads = options.execution.threads,
       .stop = options.execution.stop},
      [&](std::size_t i) -> std::optional<detail::Broadcast<Message>> {
        const std::optional<Message> message = planners[i].outbox();
        if (!message) return std::nullopt;
        const std::vector<std::uint8_t> encoded = encode(*message);
        return detail::Broadcast<Message>{decode(encoded), static_cast<std::int64_t>(encoded.size())};
      },
      [&](std::size_t receiver, const Message& message) { planners[receiver].receive(message); },
      [&](bool) { return std::ranges::all_of(planners, [](const RobotPlanner& p) { return p.decided(); }); });
  report.broadcasts = account.broadcasts, report.bytes = account.bytes, report.deliveries = account.deliveries;

  for (const RobotPlanner& planner : planners) {
    report.rounds = std::max(report.rounds, planner.decided_round());
    report.evaluations_total += planner.evaluations();
    report.evaluations_max = std::max(report.evaluations_max, planner.evaluations());
  }
  std::vector<FormedTeam> teams = formed_teams(planners, report);
  Assignment result;
  result.algorithm = algorithm;
  result.team_size = instance.team_size;
  std::vector<bool> busy(static_cast<std::size_t>(N), false);
  std::vector<bool> covered(static_cast<std::size_t>(M), false);
  std::ranges::sort(teams, {}, [](const FormedTeam& team) { return team.decision.target; });
  for (const FormedTeam& team : teams) {
    const Decision& d = team.decision;
    if (!team.kept) {
      report.duplicated_robots.insert(report.duplicated_robots.end(), d.team.begin(), d.team.end());
      continue;
    }
    result.teams.push_back({d.target, d.team, d.actions, d.quality});
    result.value += d.quality;
    covered[static_cast<std::size_t>(d.target)] = true;
    for (int r : d.team) busy[static_cast<std::size_t>(r)] = true;
  }
  std::ranges::sort(report.duplicated_robots);
  for (int i = 0; i < N; ++i)
    if (!busy[static_cast<std::size_t>(i)]) result.idle_robots.push_back(i);
  for (int j = 0; j < M; ++j)
    if (!covered[static_cast<std::size_t>(j)]) result.uncovered_targets.push_back(j);
  NetworkRun run{std::move(result), std::move(report), {}, {}, account.dropped_links};
  for (const RobotPlanner& planner : planners) {
    run.decisions.push_back(planner.decision());
    run.decided.push_back(!planner.timed_out());
    run.known_covered.push_back(planner.known_covered());
  }
  return run;
}
}  // namespace mrtt
