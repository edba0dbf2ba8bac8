#pragma once
/// Flooding the robots' states (pose, sensor, actions) through the network, within the hop
/// limit: gather's whole protocol, and distributed-greedy's first phase for teams of n ≥ 2.
/// Every message carries the sender's `heard` bits (whose states it holds), so a robot resends
/// a state only to repair a neighbour that said, after the last resend, that it still lacks it.
/// Only the states it holds take room: a robot that hears few robots keeps few. On a lossy radio
/// one report is not enough (the resend may be lost too): a state is resent every round until
/// the neighbour's newest heard bits have it.

#include <map>
#include <optional>
#include <vector>

#include "mrtt/decentralized/message.hpp"

namespace mrtt::detail {

class StateFlood {
 public:
  StateFlood(RobotState own, int robots, std::optional<int> hops, bool lossy);

  /// Takes the message's states; `with_heard`: its heard bits are the sender's states.
  void take(const Message& message, bool with_heard);
  /// Adds to `message` the states to send in round `round`: those new since the last call, and
  /// those a neighbour still lacks; sets its heard bits when `with_heard`.
  void put(Message& message, int round, bool with_heard);

  bool complete() const { return static_cast<int>(held_.size()) == robots_; }
  /// Round in which the last new state arrived (0: only its own so far).
  int last_news() const { return last_news_; }
  /// The states held, by robot.
  const std::map<int, RobotState>& states() const { return states_; }

 private:
  bool relays(const RobotState& state) const { return !hops_ || state.hops < *hops_; }

  /// What the flood knows of a state it holds.
  struct Sending {
    bool unsent = true;   ///< learned (or reached by a shorter path) since the last put
    bool lacked = false;  ///< a neighbour said it lacks it, after its last send
    int last_sent = 0;    ///< round of its last send; 0: never
  };

  int robots_;
  std::map<int, RobotState> states_;
  std::map<int, Sending> held_;  ///< the same keys as states_
  std::optional<int> hops_;
  bool lossy_;
  std::map<int, std::vector<bool>> reported_;  ///< a lossy radio's: per neighbour, its newest heard bits
  int round_ = 0;  ///< the last put's round
  int last_news_ = 0;
};

}  // namespace mrtt::detail
