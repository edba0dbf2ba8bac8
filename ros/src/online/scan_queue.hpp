#pragma once
/// The planner node's scans between the tracker's steps, without ROS. Scans arrive one robot at a
/// time and not in step; the tracker fuses one step's scans at once (Tracker::step), and only
/// forward in time. Scans whose stamps round to the same multiple of dt are one step. A step is
/// fused once it holds a scan of every robot up, or once it is overdue (dt after its latest
/// stamp), and every step before it with it. A scan of a step fused already is late: dropped and
/// counted (the library's tracker cannot go back; fusing it would mean re-running every step
/// after it). docs/ros.md gives the rule.

#include <map>
#include <span>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/scan.hpp"

namespace mrtt::online {

/// What the nodes carry of detections so far: the scans of sensors that see their whole region
/// (`measure: region`), to the central planner. A sensor pointed at a track (`measure: team`)
/// would need the planner's track in its scan: InvalidInput naming `measure` for such a scenario
/// with detections. With a `communication` section the robot nodes take them (mrtt_robot).
void require_supported_detections(const Scenario& scenario);

/// One step's scans, ordered by robot, to fuse at `stamp` (the latest of theirs).
struct ScanStep {
  double stamp = 0.0;
  std::vector<Scan> scans{};
};

enum class ScanResult { kept, late, duplicate };

class ScanQueue {
 public:
  /// InvalidInput unless dt > 0.
  explicit ScanQueue(double dt);

  /// Keeps `scan`, taken at `stamp`, for its step; `late` (dropped) when that step was fused
  /// already, `duplicate` (dropped) when the step holds a scan of the robot already.
  ScanResult receive(double stamp, Scan scan);

  /// Removes and returns, in stamp order, the steps ready at `now`: every step up to the newest
  /// one that holds a scan of each robot of `up` (increasing), or whose latest stamp is at least
  /// dt before `now`. Any scan of them that arrives later is late.
  std::vector<ScanStep> take_ready(std::span<const int> up, double now);

  /// Drops the steps at or before `stamp` (counted as late scans) and makes later scans of them
  /// late: the tracker starts at `stamp`.
  void start_at(double stamp);

  int late() const { return late_; }

 private:
  long step_of(double stamp) const;

  double dt_;
  std::map<long, ScanStep> pending_{};
  long fused_through_ = 0;  ///< the newest step fused (or started at); valid once `started_`
  bool started_ = false;
  int late_ = 0;
};

}  // namespace mrtt::online
