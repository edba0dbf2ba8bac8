#pragma once
/// The radio between the robots of one planning step (DESIGN.md §6): who hears whom, how often a
/// delivery is lost, how far a message is relayed, and how many rounds the planners may take.

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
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

/// Whether robots `a` at `pa` and `b` at `pb` hear each other: linked, when explicit links are
/// given, otherwise at most comm_range apart.
bool in_radio_range(const Communication& communication, int a, const Pose& pa, int b, const Pose& pb);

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
