#pragma once
/// One robot's tracking core in the decentralized closed loop (DESIGN.md §6 "Closed loop"): its
/// own target bank, and the measurements of the current step that it holds (those it took and
/// those relayed to it), which it passes on within the hop limit and fuses together. It does not
/// know how broadcasts travel: the simulator runs one per robot over its simulated radio, and a
/// robot's own node can run one over a real one.

#include <optional>
#include <span>
#include <vector>

#include "mrtt/tracking/measurement_broadcast.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

class RobotTracker {
 public:
  /// Robot `robot`'s tracker; `hops`: deliveries a measurement travels (≥ 1), none: unlimited.
  RobotTracker(int robot, TargetBank bank, std::optional<int> hops = {});

  int robot() const { return robot_; }
  const TargetBank& bank() const { return bank_; }
  TargetBank& bank() { return bank_; }

  /// Starts a step's exchange with the measurements this robot took (those of other robots are
  /// ignored); what the last exchange held is forgotten.
  void begin_exchange(std::span<const TargetObservation> own);
  /// A measurement this robot took that arrived after the exchange began (ignored when another
  /// robot took it, or when it is held already); it goes out with the next outbox.
  void measured(const TargetObservation& own);
  /// What to broadcast this round: the measurements taken or received since the last broadcast
  /// that may travel further (fewer hops than the limit). Empty: nothing to say.
  std::vector<SharedObservation> outbox();
  /// A neighbour's broadcast: keeps every measurement not yet held, one delivery further.
  void receive(std::span<const SharedObservation> broadcast);
  /// The measurements held, in the order they were taken or arrived.
  std::span<const SharedObservation> held() const { return held_; }

  /// Fuses every measurement held into the bank: one stacked update per target and stamp, rows
  /// ordered by robot (TargetBank::fuse), so that whatever the order of arrival, robots holding
  /// the same measurements end with the same estimates. Returns one result per held measurement.
  std::vector<FuseResult> fuse();

 private:
  bool holds(const TargetObservation& observation) const;  ///< one of the same robot, target and stamp

  int robot_;
  TargetBank bank_;
  std::optional<int> hops_;
  std::vector<SharedObservation> held_{};
  std::size_t sent_ = 0;  ///< held_[sent_..] are not broadcast yet
};

}  // namespace mrtt
