#pragma once
/// A robot node's radio inbox, without ROS. Robots pace their rounds by their own clocks, so a
/// neighbour's broadcast may arrive before this robot has entered that round (it waits for it) or
/// after the round has ended (it is late, and delivered at once: the planners take a message by
/// its phase, so a late one counts like one that came the long way round). What belongs to a
/// step or a phase (exchange, planning) that is over is stale, and dropped.

#include <compare>
#include <cstdint>
#include <tuple>
#include <vector>

#include "mrtt/decentralized/communication.hpp"

namespace mrtt::online {

/// Where a broadcast belongs: a step, then its measurement exchange before its planning, then
/// the round.
struct RadioRound {
  std::int64_t step = 0;
  RadioTraffic traffic = RadioTraffic::measurements;
  int round = 0;
  auto operator<=>(const RadioRound& other) const {
    const auto key = [](const RadioRound& r) { return std::tuple(r.step, r.traffic == RadioTraffic::planning, r.round); };
    return key(*this) <=> key(other);
  }
  bool operator==(const RadioRound& other) const { return (*this <=> other) == 0; }
};

struct RadioPacket {
  RadioRound round{};
  int sender = 0;
  std::vector<std::uint8_t> data{};
};

class RadioInbox {
 public:
  enum class Arrival {
    now,    ///< for the current round: the caller delivers it
    late,   ///< for an earlier round of the current phase: the caller delivers it too
    held,   ///< for a later round of this step or the next: kept for enter()
    stale,  ///< for a step or phase that is over, or beyond the next step: dropped
  };

  Arrival arrive(RadioPacket packet);

  /// Leaves the current round for `round` (which must not be earlier): returns what was held for
  /// it or for a round of the same phase before it, in arrival order; drops what was held for a
  /// phase now over.
  std::vector<RadioPacket> enter(const RadioRound& round);

  /// Packets late or stale since the last call.
  int take_late();

 private:
  RadioRound current_{};
  std::vector<RadioPacket> held_{};
  int late_ = 0;
};

}  // namespace mrtt::online
