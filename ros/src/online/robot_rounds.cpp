#include "robot_rounds.hpp"

#include <utility>

#include "priors.hpp"

namespace mrtt::online {

RobotRounds::RobotRounds(Scenario scenario, int robot, RobotAgentSettings settings, RoundTiming timing, Sink& sink)
    : PacedRounds(robot, static_cast<int>(scenario.fleet.robots.size()), scenario.dt, timing, sink),
      scenario_(std::move(scenario)), fleet_(planning_instance(scenario_)), settings_(settings) {
  validate(scenario_);
}

void RobotRounds::set_priors(std::vector<Estimate> priors) {
  validate_priors(priors, scenario_.world.targets.size());
  priors_ = std::move(priors);
}

void RobotRounds::odometry(double stamp, const Pose& pose, double now) {
  if (!has_priors() || !next_step(stamp, pose, now)) return;
  if (!agent_) {  // the targets' clock starts with the first step this robot sees
    const TargetBank bank(tracker_models(scenario_), std::move(priors_), scenario_.fleet.sensor_noise, scenario_.dt, stamp);
    agent_.emplace(fleet_, robot_, bank, settings_);
  }
  std::vector<TargetObservation> own;
  std::erase_if(pending_, [&](const TargetObservation& o) {
    if (o.stamp == stamp) own.push_back(o);
    return o.stamp <= stamp;
  });
  agent_->begin_exchange(stamp, own);
  exchanging_ = true;
  start_rounds(now);
}

void RobotRounds::measured(const TargetObservation& own) {
  if (exchanging_ && own.stamp == stamp()) agent_->measured(own);
  else if (own.stamp > stamp()) pending_.push_back(own);
}

std::optional<std::vector<std::uint8_t>> RobotRounds::outbox(RadioTraffic traffic) {
  return traffic == RadioTraffic::measurements ? agent_->exchange_outbox() : agent_->planning_outbox();
}

bool RobotRounds::receive(const RadioPacket& packet) {
  if (packet.round.traffic == RadioTraffic::measurements) agent_->receive_exchange(packet.data);
  else agent_->receive_planning(packet.data);
  return true;
}

void RobotRounds::start_planning() {
  exchanging_ = false;
  const std::vector<FuseResult> results = agent_->begin_planning(pose());
  for (std::size_t k = 0; k < results.size(); ++k) {
    if (results[k] != FuseResult::fused) {
      ++diagnostics_.unfused;
      continue;
    }
    const TargetObservation& fused = agent_->held()[k].observation;
    diagnostics_.fused_taken_by.push_back(static_cast<std::uint32_t>(fused.robot));
    diagnostics_.fused_target.push_back(static_cast<std::uint32_t>(fused.target));
  }
}

std::pair<bool, int> RobotRounds::decision_rounds() const {
  return {agent_->decided(), agent_->decided() ? agent_->decided_round() : agent_->planning_rounds()};
}

}  // namespace mrtt::online
