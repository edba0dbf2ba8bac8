#include "radio_inbox.hpp"

#include <utility>

namespace mrtt::online {

namespace {

bool same_phase(const RadioRound& a, const RadioRound& b) { return a.step == b.step && a.traffic == b.traffic; }

}  // namespace

RadioInbox::Arrival RadioInbox::arrive(RadioPacket packet) {
  if (packet.round == current_) return Arrival::now;
  if (same_phase(packet.round, current_) && packet.round < current_) return ++late_, Arrival::late;
  if (packet.round < current_ || packet.round.step > current_.step + 1) return ++late_, Arrival::stale;
  held_.push_back(std::move(packet));
  return Arrival::held;
}

std::vector<RadioPacket> RadioInbox::enter(const RadioRound& round) {
  current_ = round;
  std::vector<RadioPacket> now, later;
  for (RadioPacket& packet : held_) {
    if (packet.round > round) later.push_back(std::move(packet));
    else if (same_phase(packet.round, round)) now.push_back(std::move(packet));
    else ++late_;
  }
  held_ = std::move(later);
  return now;
}

int RadioInbox::take_late() { return std::exchange(late_, 0); }

}  // namespace mrtt::online
