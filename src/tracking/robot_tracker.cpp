#include "mrtt/tracking/robot_tracker.hpp"

#include <algorithm>
#include <utility>

namespace mrtt {

RobotTracker::RobotTracker(int robot, TargetBank bank, std::optional<int> hops)
    : robot_(robot), bank_(std::move(bank)), hops_(hops) {}

void RobotTracker::begin_exchange(std::span<const TargetObservation> own) {
  held_.clear();
  sent_ = 0;
  for (const TargetObservation& observation : own)
    if (observation.robot == robot_) held_.push_back({observation, 0});
}

void RobotTracker::measured(const TargetObservation& own) {
  if (own.robot == robot_ && !holds(own)) held_.push_back({own, 0});
}

std::vector<SharedObservation> RobotTracker::outbox() {
  std::vector<SharedObservation> out;
  for (; sent_ < held_.size(); ++sent_)
    if (!hops_ || held_[sent_].hops < *hops_) out.push_back(held_[sent_]);
  return out;
}

void RobotTracker::receive(std::span<const SharedObservation> broadcast) {
  for (const SharedObservation& shared : broadcast) {
    if (!holds(shared.observation)) held_.push_back({shared.observation, shared.hops + 1});
  }
}

bool RobotTracker::holds(const TargetObservation& o) const {
  return std::ranges::any_of(held_, [&](const SharedObservation& h) {
    return h.observation.robot == o.robot && h.observation.target == o.target && h.observation.stamp == o.stamp;
  });
}

std::vector<FuseResult> RobotTracker::fuse() {
  std::vector<TargetObservation> observations;
  for (const SharedObservation& shared : held_) observations.push_back(shared.observation);
  return bank_.fuse(observations);
}

}  // namespace mrtt
