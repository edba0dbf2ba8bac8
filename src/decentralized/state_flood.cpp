#include "decentralized/state_flood.hpp"

#include <algorithm>

namespace mrtt::detail {

StateFlood::StateFlood(RobotState own, int robots, std::optional<int> hops, bool lossy)
    : robots_(robots), hops_(hops), lossy_(lossy) {
  const int self = own.robot;
  own.hops = 0;
  states_.emplace(self, std::move(own));
  held_.emplace(self, Sending{});
}

void StateFlood::take(const Message& message, bool with_heard) {
  for (const RobotState& state : message.states) {
    const auto known = states_.find(state.robot);
    if (known != states_.end() && known->second.hops <= state.hops + 1) continue;
    RobotState& kept = known != states_.end() ? known->second : states_.emplace(state.robot, state).first->second;
    if (known == states_.end()) last_news_ = round_;
    kept = state;
    kept.hops = state.hops + 1;
    held_[state.robot].unsent = true;  // a shorter path reaches farther
  }
  const bool heard = with_heard && message.heard.size() == static_cast<std::size_t>(robots_);
  if (lossy_) {  // a neighbour past the flood asks nothing more
    if (heard) reported_[message.sender] = message.heard;
    else reported_.erase(message.sender);
    return;
  }
  if (!heard) return;
  // The sender made its message before this round's deliveries: a state sent this round may
  // be on its way to it, so only a state not sent since is resent.
  for (auto& [robot, sending] : held_)
    if (!message.heard[static_cast<std::size_t>(robot)] && sending.last_sent < round_) sending.lacked = true;
}

void StateFlood::put(Message& message, int round, bool with_heard) {
  round_ = round;
  for (auto& [robot, sending] : held_) {
    const std::size_t bit = static_cast<std::size_t>(robot);  // a structured binding, which a lambda may not capture
    const bool wanted = sending.unsent || sending.lacked ||
                        std::ranges::any_of(reported_, [bit](const auto& report) { return !report.second[bit]; });
    sending.unsent = sending.lacked = false;
    const RobotState& state = states_.at(robot);
    if (!wanted || !relays(state)) continue;
    message.states.push_back(state);
    sending.last_sent = round;
  }
  if (with_heard) {
    message.heard.assign(static_cast<std::size_t>(robots_), false);
    for (const auto& held : states_) message.heard[static_cast<std::size_t>(held.first)] = true;
  }
}

}  // namespace mrtt::detail
