#include "robot_rounds.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mrtt/error.hpp"
#include "priors.hpp"

namespace mrtt::online {

RobotRounds::RobotRounds(Scenario scenario, int robot, RobotAgentSettings settings, RoundTiming timing, Sink& sink)
    : scenario_(std::move(scenario)), fleet_(planning_instance(scenario_)), robot_(robot), settings_(settings),
      timing_(timing), sink_(sink) {
  validate(scenario_);
  if (timing_.exchange_rounds < 1)
    throw InvalidInput("exchange_rounds", "must be ≥ 1, got " + std::to_string(timing_.exchange_rounds));
}

void RobotRounds::set_priors(std::vector<Estimate> priors) {
  validate_priors(priors, scenario_.world.targets.size());
  priors_ = std::move(priors);
}

void RobotRounds::odometry(double stamp, const Pose& pose, double now) {
  const std::int64_t step = std::llround(stamp / scenario_.dt);
  if (step <= step_ || !has_priors()) return;
  if (phase_ != Phase::waiting) finish_step();  // the last step ran out of time
  if (!agent_) {  // the targets' clock starts with the first step this robot sees
    const TargetBank bank(tracker_models(scenario_), std::move(priors_), scenario_.fleet.sensor_noise, scenario_.dt, stamp);
    agent_.emplace(fleet_, robot_, bank, settings_);
  }
  step_ = step;
  stamp_ = stamp;
  delays_.push_back(now - stamp);
  if (delays_.size() > 20) delays_.pop_front();
  origin_ = stamp + *std::min_element(delays_.begin(), delays_.end());
  pose_ = pose;
  acted_ = false;
  diagnostics_ = {};
  diagnostics_.heard_exchange.assign(fleet_.robots.size(), 0);
  diagnostics_.heard_planning.assign(fleet_.robots.size(), 0);
  std::vector<TargetObservation> own;
  std::erase_if(pending_, [&](const TargetObservation& o) {
    if (o.stamp == stamp_) own.push_back(o);
    return o.stamp <= stamp_;
  });
  agent_->begin_exchange(stamp_, own);
  phase_ = Phase::exchanging;
  round_ = rounds_begun_ = 0;
  sink_.began();
  tick(now);
}

void RobotRounds::measured(const TargetObservation& own) {
  if (phase_ == Phase::exchanging && own.stamp == stamp_) agent_->measured(own);
  else if (own.stamp > stamp_) pending_.push_back(own);
}

void RobotRounds::arrive(RadioPacket packet) {
  if (packet.sender == robot_ || !agent_) return;  // between two steps, the next one's early broadcasts wait
  const RadioInbox::Arrival arrival = inbox_.arrive(packet);
  if (arrival == RadioInbox::Arrival::now || arrival == RadioInbox::Arrival::late) deliver(packet);
}

void RobotRounds::tick(double now) {
  if (phase_ == Phase::waiting) return;
  const double since_origin = now - origin_;
  if (since_origin >= timing_.step_deadline) return finish_step();
  for (const int due = 1 + static_cast<int>(std::floor(since_origin / timing_.round_period)); rounds_begun_ < due; ++rounds_begun_) {
    if (phase_ == Phase::exchanging && round_ == timing_.exchange_rounds) start_planning();
    next_round();
    if (phase_ == Phase::planning && agent_->decided() && !acted_) act();
  }
}

void RobotRounds::start_planning() {
  const std::vector<FuseResult> results = agent_->begin_planning(pose_);
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (results[k] != FuseResult::fused) {
      ++diagnostics_.unfused;
      continue;
    }
    const TargetObservation& fused = agent_->held()[k].observation;
    diagnostics_.fused_taken_by.push_back(static_cast<std::uint32_t>(fused.robot));
    diagnostics_.fused_target.push_back(static_cast<std::uint32_t>(fused.target));
  }
  diagnostics_.exchange_rounds = round_;
  phase_ = Phase::planning;
  round_ = 0;
}

// Starts the next round of the current phase: what arrived early for it, then this robot's broadcast.
void RobotRounds::next_round() {
  ++round_;
  const RadioTraffic traffic = phase_ == Phase::exchanging ? RadioTraffic::measurements : RadioTraffic::planning;
  std::optional<std::vector<std::uint8_t>> data =
      phase_ == Phase::exchanging ? agent_->exchange_outbox() : agent_->planning_outbox();
  for (const RadioPacket& packet : inbox_.enter({step_, traffic, round_})) deliver(packet);
  if (!data) return;
  diagnostics_.bytes_sent += data->size();
  sink_.broadcast({{step_, traffic, round_}, robot_, std::move(*data)});
}

void RobotRounds::deliver(const RadioPacket& packet) {
  if (packet.sender >= 0 && packet.sender < static_cast<int>(fleet_.robots.size()))
    ++(packet.round.traffic == RadioTraffic::measurements ? diagnostics_.heard_exchange
                                                           : diagnostics_.heard_planning)[static_cast<std::size_t>(packet.sender)];
  try {
    if (packet.round.traffic == RadioTraffic::measurements) agent_->receive_exchange(packet.data);
    else agent_->receive_planning(packet.data);
  } catch (const InvalidInput& error) {
    sink_.refused(packet.sender, error.what());
  }
}

// Acts on the robot's own decision, or the idle policy's action.
void RobotRounds::act() {
  acted_ = true;
  if (phase_ == Phase::exchanging) start_planning();  // out of time before planning: on what it has, alone
  sink_.act();
}

void RobotRounds::finish_step() {
  if (!acted_) act();
  diagnostics_.planning_rounds = agent_->decided() ? agent_->decided_round() : agent_->planning_rounds();
  diagnostics_.decided = agent_->decided();
  diagnostics_.late_messages = inbox_.take_late();
  phase_ = Phase::waiting;
  sink_.finish(diagnostics_);
}

}  // namespace mrtt::online
