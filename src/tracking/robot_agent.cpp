#include "mrtt/tracking/robot_agent.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "mrtt/decentralized/communication.hpp"
#include "mrtt/decentralized/message.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

namespace {

int checked_robot(const Instance& fleet, int robot) {
  if (robot < 0 || robot >= static_cast<int>(fleet.robots.size()))
    throw InvalidInput("robot", std::to_string(robot) + " is not in [0, " + std::to_string(fleet.robots.size()) + ")");
  return robot;
}

}  // namespace

RobotAgent::RobotAgent(Instance fleet, int robot, TargetBank bank, RobotAgentSettings settings)
    : fleet_(std::move(fleet)), settings_(settings), tracker_(checked_robot(fleet_, robot), std::move(bank), settings.hops) {
  if (tracker_.bank().size() != static_cast<int>(fleet_.targets.size()) && !fleet_.targets.empty())
    throw InvalidInput("bank", std::to_string(tracker_.bank().size()) + " targets, the fleet has " +
                                   std::to_string(fleet_.targets.size()));
  if (!is_decentralized(settings_.algorithm))
    throw InvalidInput("algorithm", std::string(to_string(settings_.algorithm)) + " is not a decentralized algorithm");
  check_hop_or_round_limit(settings_.hops, "hops");
  check_hop_or_round_limit(settings_.max_rounds, "max_rounds");
  if (!(settings_.drop_probability >= 0.0 && settings_.drop_probability <= 1.0))  // NaN fails too
    throw InvalidInput("drop_probability", std::to_string(settings_.drop_probability) + " is not in [0, 1]");
}

void RobotAgent::begin_exchange(double time, std::span<const TargetObservation> own) {
  time_ = time;
  planner_.reset();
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
  RobotView view = robot_view(fleet_, robot());
  view.self.pose = pose;
  view.targets = tracker_.bank().estimates();
  own_ = step_of(view.settings, {view.self}, view.targets);
  planner_.emplace(settings_.algorithm, std::move(view),
                   RobotPlannerSettings{.hops = settings_.hops,
                                        .max_rounds = settings_.max_rounds,
                                        .drop_probability = settings_.drop_probability});
  return fused;
}

std::optional<std::vector<std::uint8_t>> RobotAgent::planning_outbox() {
  if (!planner_) return std::nullopt;
  ++planning_rounds_;
  const std::optional<Message> message = planner_->outbox();
  if (!message) return std::nullopt;
  return encode(*message);
}

void RobotAgent::receive_planning(std::span<const std::uint8_t> bytes) {
  if (!planner_) throw InvalidInput("message", "received before the step's planning began");
  const Message message = decode(bytes);
  if (message.sender != robot()) planner_->receive(message);
}

const Decision& RobotAgent::decision() const {
  static const Decision idle{};
  return planner_ ? planner_->decision() : idle;
}

RobotCommand RobotAgent::command() const {
  const Decision& chosen = decision();
  if (!chosen.idle()) return command_of(chosen, robot());
  if (own_.robots.empty()) return {};  // before the first plan: no command
  return {RobotStatus::idle, idle_action(own_, 0, {}), -1};
}

}  // namespace mrtt
