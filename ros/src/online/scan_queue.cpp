#include "scan_queue.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt::online {

void require_supported_detections(const Scenario& scenario) {
  if (!tracks_detections(scenario)) return;
  if (scenario.fleet.measure == Measure::team)
    throw InvalidInput("measure", "the ROS nodes track detections of `measure: region` only, got `team`");
}

ScanQueue::ScanQueue(double dt) : dt_(dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw InvalidInput("dt", "must be > 0 and finite, got " + std::to_string(dt));
}

long ScanQueue::step_of(double stamp) const { return std::lround(stamp / dt_); }

ScanResult ScanQueue::receive(double stamp, Scan scan) {
  const long step = step_of(stamp);
  if (started_ && step <= fused_through_) {
    ++late_;
    return ScanResult::late;
  }
  ScanStep& pending = pending_[step];
  const auto place = std::ranges::lower_bound(pending.scans, scan.robot, {}, &Scan::robot);
  if (place != pending.scans.end() && place->robot == scan.robot) return ScanResult::duplicate;
  pending.stamp = pending.scans.empty() ? stamp : std::max(pending.stamp, stamp);
  pending.scans.insert(place, std::move(scan));
  return ScanResult::kept;
}

std::vector<ScanStep> ScanQueue::take_ready(std::span<const int> up, double now) {
  const auto complete = [&](const ScanStep& step) {
    return std::ranges::all_of(up, [&](int robot) {
      return std::ranges::binary_search(step.scans, robot, {}, &Scan::robot);
    });
  };
  auto last_ready = pending_.end();
  for (auto it = pending_.begin(); it != pending_.end(); ++it)
    if (complete(it->second) || it->second.stamp + dt_ <= now) last_ready = it;
  std::vector<ScanStep> ready;
  if (last_ready == pending_.end()) return ready;
  const auto end = std::next(last_ready);
  for (auto it = pending_.begin(); it != end; ++it) ready.push_back(std::move(it->second));
  fused_through_ = last_ready->first;
  started_ = true;
  pending_.erase(pending_.begin(), end);
  return ready;
}

void ScanQueue::start_at(double stamp) {
  const long step = step_of(stamp);
  const auto end = pending_.upper_bound(step);
  for (auto it = pending_.begin(); it != end; ++it) late_ += static_cast<int>(it->second.scans.size());
  pending_.erase(pending_.begin(), end);
  fused_through_ = started_ ? std::max(fused_through_, step) : step;
  started_ = true;
}

}  // namespace mrtt::online
