#pragma once
/// The simulated radio (DESIGN.md §6): runs the N robots' planners of one instance in
/// synchronous rounds over the communication graph, drops deliveries from a keyed stream, and
/// assembles what the robots committed to into an Assignment beside its network accounting.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/assign/assignment.hpp"
#include "mrtt/decentralized/communication.hpp"
#include "mrtt/decentralized/network_report.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/execution_settings.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// Each robot's neighbours, increasing: the explicit links when given, otherwise the robots
/// within comm_range at the poses before the step's actions.
std::vector<std::vector<int>> communication_graph(const Instance& instance, const Communication& communication);

/// Largest hop distance between two robots; -1 when the graph is disconnected.
int graph_diameter(const std::vector<std::vector<int>>& neighbours);

struct NetworkOptions {
  /// Its threads plan robots in parallel (the result does not depend on them); simulate_network
  /// refuses (LimitExceeded, Limit::memory_bytes) a network whose planners, messages and graph
  /// would need more than its max_memory_bytes, before allocating them; once its stop is
  /// requested, the next round throws Stopped. The time limit and max_evaluations are not used.
  ExecutionSettings execution{};
  std::uint64_t step = 0;   ///< the planning step, part of the drop stream's key
  /// Robot i's own a priori estimates of the targets (the closed loop, DESIGN.md §6), one list
  /// per robot, each as long as instance.targets; empty: every robot plans on instance.targets.
  std::span<const std::vector<Estimate>> beliefs{};
  /// Links cut during the step: a partition's from_step / to_step count this step's rounds
  /// (from round from_step until the round before to_step). The planners are not told.
  std::span<const CommunicationPartition> partitions{};
  /// Every robot's RobotPlannerSettings::patience: a partition of up to patience − 3 rounds
  /// costs rounds only (docs/decentralized.md "Partitions").
  int patience = RobotPlannerSettings{}.patience;
};

/// What every robot ended with, beside the assignment assembled from it.
struct NetworkRun {
  Assignment assignment;
  NetworkReport network;
  std::vector<Decision> decisions;  ///< per robot; idle when undecided
  std::vector<bool> decided;        ///< per robot: decided within max_rounds
  /// The links (lower robot first, increasing) over which a broadcast was dropped.
  std::vector<std::array<int, 2>> dropped_links{};
  /// Per robot: the targets it knows a team worth something for (RobotPlanner::known_covered).
  std::vector<std::vector<int>> known_covered{};
};

/// Validates the instance and the communication (InvalidInput), refuses a network above
/// options.execution.max_memory_bytes (LimitExceeded: every robot's planner keeps a few slots per fleet
/// robot, what it hears of its part of the graph and the rows it computes), then runs `algorithm` (gather,
/// distributed_greedy or auction) until every robot decided or max_rounds. A team enters the
/// assignment only when all its members committed to it; of the teams claiming one target the
/// best (greedy order) is kept and the others' robots are reported as duplicated.
NetworkRun simulate_network(const Instance& instance, Algorithm algorithm, const Communication& communication,
                            const NetworkOptions& options = {});

}  // namespace mrtt
