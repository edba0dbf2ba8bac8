#include "radio_inbox.hpp"

#include <utility>

namespace mrtt::online {

RadioInbox::Arrival RadioInbox::arrive(RadioPacket packet) {
  if (packet.round < current_) return ++late_, Arrival::late;
  if (packet.round == current_) return Arrival::now;
  held_.push_back(std::move(packet));
  return Arrival::held;
}

std::vector<RadioPacket> RadioInbox::enter(const RadioRound& round) {
  current_ = round;
  std::vector<RadioPacket> now, later;
  for (RadioPacket& packet : held_) {
    if (packet.round < round) ++late_;
    else (packet.round == round ? now : later).push_back(std::move(packet));
  }
  held_ = std::move(later);
  return now;
}

int RadioInbox::take_late() { return std::exchange(late_, 0); }

}  // namespace mrtt::online
