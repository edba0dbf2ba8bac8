#include "mrtt/tracking/robot_scan_tracker.hpp"

#include <algorithm>
#include <string>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt {

RobotScanTracker::RobotScanTracker(int robot, Tracker tracker, std::optional<int> hops)
    : robot_(robot), tracker_(std::move(tracker)), hops_(hops), stamp_(tracker_.time()) {}

void RobotScanTracker::begin_exchange(double stamp, const Scan& own) {
  stamp_ = stamp;
  held_.clear();
  sent_ = 0;
  if (own.robot == robot_) held_.push_back({own, stamp, 0});
}

std::vector<SharedScan> RobotScanTracker::outbox() {
  std::vector<SharedScan> out;
  for (; sent_ < held_.size(); ++sent_)
    if (!hops_ || held_[sent_].hops < *hops_) out.push_back(held_[sent_]);
  return out;
}

void RobotScanTracker::receive(std::span<const SharedScan> broadcast) {
  for (std::size_t k = 0; k < broadcast.size(); ++k)
    if (broadcast[k].stamp != stamp_)
      throw InvalidInput("broadcast[" + std::to_string(k) + "].stamp",
                         "a scan of " + std::to_string(broadcast[k].stamp) + " s in the exchange of " + std::to_string(stamp_) + " s");
  for (const SharedScan& shared : broadcast)
    if (std::ranges::none_of(held_, [&](const SharedScan& h) { return h.scan.robot == shared.scan.robot; }))
      held_.push_back({shared.scan, shared.stamp, shared.hops + 1});
}

TrackerStepReport RobotScanTracker::step() {
  std::vector<const SharedScan*> order;
  for (const SharedScan& shared : held_) order.push_back(&shared);
  std::ranges::sort(order, {}, [](const SharedScan* s) { return s->scan.robot; });
  std::vector<Scan> scans;
  for (const SharedScan* shared : order) scans.push_back(shared->scan);
  return tracker_.step(stamp_, scans);
}

}  // namespace mrtt
