#include "decentralized/state_flood.hpp"

namespace mrtt::detail {

StateFlood::StateFlood(RobotState own, int robots, std::optional<int> hops)
    : states_(static_cast<std::size_t>(robots)),
      hops_(hops),
      unsent_(static_cast<std::size_t>(robots), false),
      lacked_(static_cast<std::size_t>(robots), false),
      last_sent_(static_cast<std::size_t>(robots), 0) {
  const std::size_t self = static_cast<std::size_t>(own.robot);
  own.hops = 0;
  states_[self] = std::move(own);
  unsent_[self] = true;
}

void StateFlood::take(const Message& message, bool with_heard) {
  for (const RobotState& state : message.states) {
    std::optional<RobotState>& known = states_[static_cast<std::size_t>(state.robot)];
    if (known && known->hops <= state.hops + 1) continue;
    if (!known) ++known_, last_news_ = round_;
    known = state;
    known->hops = state.hops + 1;
    unsent_[static_cast<std::size_t>(state.robot)] = true;  // a shorter path reaches farther
  }
  // The sender made its message before this round's deliveries: a state sent this round may
  // be on its way to it, so only a state not sent since is resent.
  if (with_heard && message.heard.size() == states_.size())
    for (std::size_t r = 0; r < states_.size(); ++r)
      if (!message.heard[r] && last_sent_[r] < round_) lacked_[r] = true;
}

void StateFlood::put(Message& message, int round, bool with_heard) {
  round_ = round;
  const std::size_t N = states_.size();
  for (std::size_t r = 0; r < N; ++r) {
    const bool wanted = unsent_[r] || lacked_[r];
    unsent_[r] = lacked_[r] = false;
    if (!wanted || !states_[r] || !relays(*states_[r])) continue;
    message.states.push_back(*states_[r]);
    last_sent_[r] = round;
  }
  if (with_heard) {
    message.heard.assign(N, false);
    for (std::size_t r = 0; r < N; ++r) message.heard[r] = states_[r].has_value();
  }
}

}  // namespace mrtt::detail
