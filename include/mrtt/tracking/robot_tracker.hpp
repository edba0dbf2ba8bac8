#pragma once
/// One robot's tracking core in the decentralized closed loop (DESIGN.md §6 "Closed loop"): its
/// own target bank, and the measurements of the current step that it holds (those it took and
/// those relayed to it), which it passes on within the hop limit and fuses together. It does not
/// know how broadcasts travel: the simulator runs one per robot over its simulated radio, and a
/// robot's own node can run one over a real one.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

/// A measurement as the robots pass it on: the observation (the robot that took it, its pose and
/// sensor, the value) and the deliveries it has travelled since.
struct SharedObservation {
  TargetObservation observation{};
  int hops = 0;
};

/// Bytes of one broadcast of `observations`, in the conventions of the planners' messages
/// (message.hpp: little-endian, int32 indices and counts, float64 numbers): int32 sender,
/// int32 count, per measurement int32 robot, target, hops, sensor (0 range, 1 bearing,
/// 2 range_bearing), float64 stamp, x, y, theta, then its 1 or 2 float64 values.
std::int64_t broadcast_bytes(std::span<const SharedObservation> observations);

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
  int robot_;
  TargetBank bank_;
  std::optional<int> hops_;
  std::vector<SharedObservation> held_{};
  std::size_t sent_ = 0;  ///< held_[sent_..] are not broadcast yet
};

}  // namespace mrtt
