#pragma once
/// A robot node's radio inbox, without ROS. Robots pace their rounds by their own clocks, so a
/// neighbour's broadcast may arrive before this robot has entered that round (it waits) or after
/// the round has ended (it is late, and dropped like a lost delivery: the planners tolerate losses,
/// but not a message of a round they have left).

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
  enum class Arrival { now, held, late };

  /// A packet arrives: `now` when it is for the current round (the caller delivers it at once),
  /// `held` for a later round (kept for enter()), `late` for a round already left (dropped).
  Arrival arrive(RadioPacket packet);

  /// Leaves the current round for `round` (which must not be earlier): drops what was held for
  /// the rounds in between and returns what was held for `round`, in arrival order.
  std::vector<RadioPacket> enter(const RadioRound& round);

  const RadioRound& current() const { return current_; }
  /// Packets dropped as late, or skipped over by enter(), since the last call.
  int take_late();

 private:
  RadioRound current_{};
  std::vector<RadioPacket> held_{};
  int late_ = 0;
};

}  // namespace mrtt::online
