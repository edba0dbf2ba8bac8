#pragma once
/// The radio between the robots of one planning step (DESIGN.md §6): who hears whom, how often a
/// delivery is lost, how far a message is relayed, and how many rounds the planners may take.

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <span>
#include <vector>

#include "mrtt/model/robot.hpp"

namespace mrtt {

struct Communication {
  /// Robots at most this far apart (poses before the step's actions) are neighbours; inf: all.
  double comm_range = std::numeric_limits<double>::infinity();
  double drop_probability = 0.0;  ///< each (sender, receiver) delivery is lost with this probability
  std::optional<int> hops{};      ///< how far a message is relayed (≥ 1); none: unlimited
  std::optional<int> max_rounds{};  ///< rounds before undecided robots go idle; none: the algorithm's own bound
  /// When given, exactly these symmetric pairs are neighbours and comm_range is not used.
  std::optional<std::vector<std::array<int, 2>>> links{};
  std::uint64_t seed = 1;  ///< the drop stream: one draw per (seed, step, round, sender, receiver)
};

/// From step `from_step` until the step before `to_step`, no link joins two robots of different
/// groups, whatever their distance; a robot in no group keeps its links.
struct CommunicationPartition {
  int from_step = 1;
  int to_step = 2;
  std::vector<std::vector<int>> groups{};
};

/// The radio of a decentralized tracker over a run (DESIGN.md §6 "Closed loop"): every robot
/// keeps its own target bank and plans with its own planner; the planners' messages and the
/// measurements travel over this graph (the range at the poses before each step's actions,
/// minus the partitions in force).
struct ScenarioCommunication {
  Communication radio{};
  std::vector<CommunicationPartition> partitions{};
};

/// Whether the partitions in force at step `step` cut the link between robots `a` and `b`.
bool partitioned(std::span<const CommunicationPartition> partitions, int a, int b, int step);

/// Who hears whom at step `step`, the one rule of the simulated network, the simulator and the
/// ROS radio: every pair of robots that are up (a pose; none: down) and linked, when explicit
/// links are given, otherwise at most comm_range apart, unless a partition cuts them. Calls
/// visit(a, b) once per such pair, a < b, in the order of the explicit links, else increasing.
void for_each_link(const Communication& radio, std::span<const CommunicationPartition> partitions,
                   std::span<const std::optional<Pose>> poses, int step, const std::function<void(int, int)>& visit);

/// for_each_link's pairs (lower robot first), increasing, each once.
std::vector<std::array<int, 2>> links_at(const Communication& radio, std::span<const CommunicationPartition> partitions,
                                         std::span<const std::optional<Pose>> poses, int step);
inline std::vector<std::array<int, 2>> links_at(const ScenarioCommunication& communication,
                                                std::span<const std::optional<Pose>> poses, int step) {
  return links_at(communication.radio, communication.partitions, poses, step);
}

/// Each of `robots` robots' neighbours over `links`, increasing.
std::vector<std::vector<int>> neighbours_over(std::span<const std::array<int, 2>> links, int robots);

/// What a broadcast carries: a planner's message, or measurements of the closed loop's exchange.
/// Each has a drop stream of its own.
enum class RadioTraffic { planning, measurements };

/// Whether the delivery of `sender`'s broadcast in round `round` of step `step` to `receiver` is
/// lost: a draw keyed by (seed, step, round, sender, receiver, traffic) below drop_probability,
/// so that it depends on nothing else (not the order of deliveries, nor the thread).
bool delivery_lost(const Communication& communication, RadioTraffic traffic, std::uint64_t step, int round, int sender,
                   int receiver);

/// The one check of a hop limit or a round limit, wherever one is given (Communication, a robot
/// planner's or agent's settings, a comparison's hop limits, a file, a flag): none (unlimited) or
/// at least 1. Throws InvalidInput(where, "must be >= 1, got 0") otherwise.
void check_hop_or_round_limit(std::optional<int> limit, const std::string& where);

/// Throws InvalidInput naming the field (`communication.comm_range`, `communication.links[2]`,
/// ...): comm_range not ≥ 0 (inf is), drop_probability outside [0, 1], hops or max_rounds < 1,
/// a link naming a robot outside [0, robots) or a robot and itself.
void validate(const Communication& communication, int robots);

}  // namespace mrtt
