#include "paced_rounds.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt::online {

PacedRounds::PacedRounds(int robot, int robots, double dt, RoundTiming timing, Sink& sink)
    : robot_(robot), robots_(robots), dt_(dt), timing_(timing), sink_(sink) {
  if (timing_.exchange_rounds < 1)
    throw InvalidInput("exchange_rounds", "must be ≥ 1, got " + std::to_string(timing_.exchange_rounds));
}

bool PacedRounds::next_step(double stamp, const Pose& pose, double now) {
  const std::int64_t step = std::llround(stamp / dt_);
  if (step <= step_) return false;
  if (phase_ != Phase::waiting) finish_step();  // the last step ran out of time
  step_ = step;
  stamp_ = stamp;
  delays_.push_back(now - stamp);
  if (delays_.size() > 20) delays_.pop_front();
  origin_ = stamp + *std::min_element(delays_.begin(), delays_.end());
  pose_ = pose;
  acted_ = false;
  diagnostics_ = {};
  diagnostics_.heard_exchange.assign(static_cast<std::size_t>(robots_), 0);
  diagnostics_.heard_planning.assign(static_cast<std::size_t>(robots_), 0);
  return true;
}

void PacedRounds::start_rounds(double now) {
  phase_ = Phase::exchanging;
  round_ = rounds_begun_ = 0;
  sink_.began();
  tick(now);
}

void PacedRounds::arrive(RadioPacket packet) {
  if (packet.sender == robot_ || !started()) return;  // between two steps, the next one's early broadcasts wait
  const RadioInbox::Arrival arrival = inbox_.arrive(packet);
  if (arrival == RadioInbox::Arrival::now || arrival == RadioInbox::Arrival::late) deliver(packet);
}

void PacedRounds::tick(double now) {
  if (phase_ == Phase::waiting) return;
  const double since_origin = now - origin_;
  if (since_origin >= timing_.step_deadline) return finish_step();
  for (const int due = 1 + static_cast<int>(std::floor(since_origin / timing_.round_period)); rounds_begun_ < due; ++rounds_begun_) {
    if (phase_ == Phase::exchanging && round_ == timing_.exchange_rounds) begin_planning();
    if (phase_ == Phase::planning) before_planning_round(round_ + 1);
    next_round();
    if (phase_ == Phase::planning && ready_to_act() && !acted_) act();
  }
}

void PacedRounds::begin_planning() {
  diagnostics_.exchange_rounds = round_;
  start_planning();
  phase_ = Phase::planning;
  round_ = 0;
}

// Starts the next round of the current phase: what arrived early for it, then this robot's broadcast.
void PacedRounds::next_round() {
  ++round_;
  const RadioTraffic traffic = phase_ == Phase::exchanging ? RadioTraffic::measurements : RadioTraffic::planning;
  std::optional<std::vector<std::uint8_t>> data = outbox(traffic);
  for (const RadioPacket& packet : inbox_.enter({step_, traffic, round_})) deliver(packet);
  if (!data) return;
  diagnostics_.bytes_sent += data->size();
  sink_.broadcast({{step_, traffic, round_}, robot_, std::move(*data)});
}

void PacedRounds::deliver(const RadioPacket& packet) {
  if (packet.sender >= 0 && packet.sender < robots_)
    ++(packet.round.traffic == RadioTraffic::measurements ? diagnostics_.heard_exchange
                                                           : diagnostics_.heard_planning)[static_cast<std::size_t>(packet.sender)];
  try {
    if (!receive(packet)) ++diagnostics_.ignored_messages;
  } catch (const InvalidInput& error) {
    sink_.refused(packet.sender, error.what());
  }
}

// Acts on the robot's own decision, or the idle policy's action.
void PacedRounds::act() {
  acted_ = true;
  if (phase_ == Phase::exchanging) begin_planning();  // out of time before planning: on what it has, alone
  sink_.act();
}

void PacedRounds::finish_step() {
  if (!acted_) act();
  std::tie(diagnostics_.decided, diagnostics_.planning_rounds) = decision_rounds();
  diagnostics_.late_messages = inbox_.take_late();
  phase_ = Phase::waiting;
  sink_.finish(diagnostics_);
}

}  // namespace mrtt::online
