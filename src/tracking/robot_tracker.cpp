#include "mrtt/tracking/robot_tracker.hpp"

#include <algorithm>
#include <utility>

namespace mrtt {

std::int64_t broadcast_bytes(std::span<const SharedObservation> observations) {
  std::int64_t bytes = 2 * 4;  // sender, count
  for (const SharedObservation& shared : observations)
    bytes += 4 * 4 + 4 * 8 + 8 * static_cast<std::int64_t>(shared.observation.observation.value.size());
  return bytes;
}

RobotTracker::RobotTracker(int robot, TargetBank bank, std::optional<int> hops)
    : robot_(robot), bank_(std::move(bank)), hops_(hops) {}

void RobotTracker::begin_exchange(std::span<const TargetObservation> own) {
  held_.clear();
  sent_ = 0;
  for (const TargetObservation& observation : own)
    if (observation.robot == robot_) held_.push_back({observation, 0});
}

std::vector<SharedObservation> RobotTracker::outbox() {
  std::vector<SharedObservation> out;
  for (; sent_ < held_.size(); ++sent_)
    if (!hops_ || held_[sent_].hops < *hops_) out.push_back(held_[sent_]);
  return out;
}

void RobotTracker::receive(std::span<const SharedObservation> broadcast) {
  for (const SharedObservation& shared : broadcast) {
    const TargetObservation& o = shared.observation;
    const bool known = std::ranges::any_of(held_, [&](const SharedObservation& h) {
      return h.observation.robot == o.robot && h.observation.target == o.target && h.observation.stamp == o.stamp;
    });
    if (!known) held_.push_back({o, shared.hops + 1});
  }
}

std::vector<FuseResult> RobotTracker::fuse() {
  std::vector<TargetObservation> observations;
  for (const SharedObservation& shared : held_) observations.push_back(shared.observation);
  return bank_.fuse(observations);
}

}  // namespace mrtt
