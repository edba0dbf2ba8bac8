#pragma once
/// One robot's tracker of unlabelled detections in the decentralized closed loop (DESIGN.md §6
/// "Closed loop", §9): its own Tracker, and the scans of the current step that it holds (its own
/// and those relayed to it), which it passes on within the hop limit and then associates all at
/// once. The scans go to Tracker::step in order of robot whatever the order they arrived in, so
/// robots holding the same scans hold the same tracks, ids and estimates bit for bit: with full
/// delivery, the central tracker's. Like RobotTracker it does not know how broadcasts travel.

#include <optional>
#include <span>
#include <vector>

#include "mrtt/tracking/scan_broadcast.hpp"
#include "mrtt/tracking/tracker.hpp"

namespace mrtt {

class RobotScanTracker {
 public:
  /// Robot `robot`'s tracker; `hops`: deliveries a scan travels (≥ 1), none: unlimited.
  RobotScanTracker(int robot, Tracker tracker, std::optional<int> hops = {});

  int robot() const { return robot_; }
  const Tracker& tracker() const { return tracker_; }

  /// Starts the exchange of the step at `stamp` with this robot's own scan (ignored when another
  /// robot's); what the last exchange held is forgotten.
  void begin_exchange(double stamp, const Scan& own);
  /// What to broadcast this round: the scans taken or received since the last broadcast that may
  /// travel further (fewer hops than the limit). Empty: nothing to say.
  std::vector<SharedScan> outbox();
  /// A neighbour's broadcast: keeps every scan of a robot not yet held, one delivery further.
  /// InvalidInput naming `broadcast[k].stamp` for a scan of another step; nothing is kept then.
  void receive(std::span<const SharedScan> broadcast);
  /// The scans held, in the order they were taken or arrived.
  std::span<const SharedScan> held() const { return held_; }

  /// Runs the tracker's step on every scan held, in order of robot (Tracker::step, and its
  /// refusals).
  TrackerStepReport step();

 private:
  int robot_;
  Tracker tracker_;
  std::optional<int> hops_;
  double stamp_ = 0.0;  ///< of the exchange under way
  std::vector<SharedScan> held_{};
  std::size_t sent_ = 0;  ///< held_[sent_..] are not broadcast yet
};

}  // namespace mrtt
