#include "mrtt/tracking/robot_agent.hpp"

#include <string>
#include <utility>

#include "mrtt/decentralized/message.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

RobotAgent::RobotAgent(Instance fleet, int robot, TargetBank bank, RobotAgentSettings settings)
    : fleet_(std::move(fleet)),
      settings_(settings),
      tracker_(checked_agent(fleet_, robot, settings_), std::move(bank), settings.hops) {
  if (tracker_.bank().size() != static_cast<int>(fleet_.targets.size()) && !fleet_.targets.empty())
    throw InvalidInput("bank", std::to_string(tracker_.bank().size()) + " targets, the fleet has " +
                                   std::to_string(fleet_.targets.size()));
}

void RobotAgent::begin_exchange(double time, std::span<const TargetObservation> own) {
  time_ = time;
  planning_.reset();
  planning_rounds_ = 0;
  tracker_.begin_exchange(own);
}

std::optional<std::vector<std::uint8_t>> RobotAgent::exchange_outbox() {
  MeasurementBroadcast broadcast{robot(), tracker_.outbox()};
  if (broadcast.observations.empty()) return std::nullopt;
  return encode(broadcast);
}

void RobotAgent::receive_exchange(std::span<const std::uint8_t> bytes) {
  const MeasurementBroadcast broadcast = decode_broadcast(bytes);
  if (broadcast.sender == robot()) return;
  for (std::size_t k = 0; k < broadcast.observations.size(); ++k)
    if (broadcast.observations[k].observation.stamp != time_)
      throw InvalidInput("broadcast.observations[" + std::to_string(k) + "].stamp",
                         std::to_string(broadcast.observations[k].observation.stamp) + " is not this step's " + std::to_string(time_));
  tracker_.receive(broadcast.observations);
}

std::vector<FuseResult> RobotAgent::begin_planning(const Pose& pose) {
  std::vector<FuseResult> fused = tracker_.fuse();
  tracker_.bank().predict_to(time_);
  fused_ = tracker_.bank().estimates();
  tracker_.bank().predict_to(time_ + fleet_.dt);
  planning_.emplace(fleet_, robot(), pose, tracker_.bank().estimates(), settings_);
  return fused;
}

std::optional<std::vector<std::uint8_t>> RobotAgent::planning_outbox() {
  if (!planning_) return std::nullopt;
  ++planning_rounds_;
  const std::optional<Message> message = planning_->planner().outbox();
  if (!message) return std::nullopt;
  return encode(*message);
}

void RobotAgent::receive_planning(std::span<const std::uint8_t> bytes) {
  if (!planning_) throw InvalidInput("message", "received before the step's planning began");
  const Message message = decode(bytes);
  if (message.sender != robot()) planning_->planner().receive(message);
}

const Decision& RobotAgent::decision() const {
  static const Decision idle{};
  return planning_ ? planning_->planner().decision() : idle;
}

RobotCommand RobotAgent::command() const {
  if (!planning_) return {};  // before the first plan: no command
  return planning_->command({});
}

}  // namespace mrtt
