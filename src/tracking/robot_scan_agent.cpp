#include "mrtt/tracking/robot_scan_agent.hpp"

#include <algorithm>
#include <utility>

#include "mrtt/error.hpp"
#include "mrtt/tracking/planning_envelope.hpp"

namespace mrtt {

namespace {

/// `chosen`'s estimates among `estimates`.
std::vector<Estimate> estimates_of(const std::vector<Estimate>& estimates, const std::vector<int>& chosen) {
  std::vector<Estimate> out;
  for (const int k : chosen) out.push_back(estimates[static_cast<std::size_t>(k)]);
  return out;
}

/// `command` with its target, an index into `chosen`, renamed to the track it names.
RobotCommand renamed(RobotCommand command, const std::vector<int>& chosen) {
  if (command.target >= 0) command.target = chosen[static_cast<std::size_t>(command.target)];
  return command;
}

}  // namespace

RobotScanAgent::RobotScanAgent(Instance fleet, int robot, Tracker tracker, RobotAgentSettings settings)
    : fleet_(std::move(fleet)), settings_(settings), tracker_(checked_agent(fleet_, robot, settings_), std::move(tracker), settings.hops) {}

void RobotScanAgent::begin_exchange(double stamp, const Scan& own) { tracker_.begin_exchange(stamp, own); }

std::optional<std::vector<std::uint8_t>> RobotScanAgent::exchange_outbox() {
  ScanBroadcast broadcast{robot(), tracker_.outbox()};
  if (broadcast.scans.empty()) return std::nullopt;
  return encode(broadcast);
}

void RobotScanAgent::receive_exchange(std::span<const std::uint8_t> bytes) {
  const ScanBroadcast broadcast = decode_scan_broadcast(bytes);
  if (broadcast.sender != robot()) tracker_.receive(broadcast.scans);
}

TrackerStepReport RobotScanAgent::track() { return tracker_.step(); }

void RobotScanAgent::begin_planning(const Pose& pose, double end) {
  const std::vector<Track>& tracks = tracker().tracks();
  predicted_ = tracker().predicted(end);
  digest_ = track_digest(tracks);
  pose_ = pose;
  confirmed_.clear(), tentative_.clear();
  for (std::size_t k = 0; k < tracks.size(); ++k)
    (tracks[k].status == TrackStatus::confirmed ? confirmed_ : tentative_).push_back(static_cast<int>(k));
  second_.reset();
  first_.emplace(fleet_, robot(), pose_, estimates_of(predicted_, confirmed_), settings_);
  phase_ = 1;
  planning_rounds_ = 0;
}

bool RobotScanAgent::begin_second_phase() {
  if (phase_ != 1) throw InvalidInput("phase", phase_ == 0 ? "the second phase before the step's planning" : "the second phase began already");
  phase_ = 2;
  planning_rounds_ = 0;
  const std::vector<int> covered = first_->planner().known_covered();
  if (!first_->planner().decision().idle() || tentative_.empty() || covered.size() != confirmed_.size()) return false;
  second_.emplace(fleet_, robot(), pose_, estimates_of(predicted_, tentative_), settings_);
  return true;
}

AgentPlanning* RobotScanAgent::current() {
  std::optional<AgentPlanning>& planning = phase_ == 1 ? first_ : second_;
  return planning ? &*planning : nullptr;
}

std::optional<std::vector<std::uint8_t>> RobotScanAgent::planning_outbox() {
  AgentPlanning* planning = current();
  if (!planning) return std::nullopt;
  ++planning_rounds_;
  std::optional<Message> message = planning->planner().outbox();
  if (!message) return std::nullopt;
  return encode(PlanningEnvelope{digest_, phase_, std::move(*message)});
}

bool RobotScanAgent::receive_planning(std::span<const std::uint8_t> bytes) {
  if (phase_ == 0) throw InvalidInput("envelope", "received before the step's planning began");
  const PlanningEnvelope envelope = decode_envelope(bytes);
  AgentPlanning* planning = current();
  if (envelope.digest != digest_ || envelope.phase != phase_ || !planning || envelope.message.sender == robot()) return false;
  planning->planner().receive(envelope.message);
  return true;
}

bool RobotScanAgent::decided() const {
  if (phase_ == 2) return !second_ || second_->planner().decided();
  return first_ && first_->planner().decided();
}

const Decision& RobotScanAgent::decision() const {
  static const Decision idle{};
  if (second_ && !second_->planner().decision().idle()) return second_->planner().decision();
  return first_ ? first_->planner().decision() : idle;
}

RobotCommand RobotScanAgent::command() const {
  if (!first_) return {};  // before the first plan: no command
  if (second_ && !second_->planner().decision().idle()) return renamed(second_->command({}), tentative_);
  std::vector<int> uncovered;  // the confirmed tracks (phase 1's targets) without a team it knows of
  const std::vector<int> covered = first_->planner().known_covered();
  for (int k = 0; k < static_cast<int>(confirmed_.size()); ++k)
    if (!std::ranges::binary_search(covered, k)) uncovered.push_back(k);
  return renamed(first_->command(uncovered), confirmed_);
}

}  // namespace mrtt
