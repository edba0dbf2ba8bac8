#pragma once
/// One robot of the decentralized closed loop on its own (DESIGN.md §6 "Closed loop"): its
/// tracker and, each step, its own planner, for a robot that runs alone on its machine. The agent
/// neither knows how its broadcasts travel nor when a round ends: the caller carries the bytes and
/// paces the rounds (ros/'s robot node by its clock; over a lossless synchronous radio the agents
/// reproduce the simulator's decentralized steps). A step, starting at `time`:
///
///  1. begin_exchange(time, own measurements); rounds of exchange_outbox() and receive_exchange();
///  2. begin_planning(pose): fuses what the exchange brought, predicts to time + dt, and starts the
///     planner on those estimates; rounds of planning_outbox() and receive_planning() until
///     decided() or the caller's deadline;
///  3. command(): the robot's own decision, or the idle policy on its own estimates.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/tracking/agent_planning.hpp"
#include "mrtt/tracking/planner.hpp"
#include "mrtt/tracking/robot_tracker.hpp"

namespace mrtt {

class RobotAgent {
 public:
  /// Robot `robot` of `fleet` (the step's constants, as Planner takes them: team size, dt, metric,
  /// noise and every robot's sensor and actions; poses and targets are not used), tracking with
  /// `bank`. Throws InvalidInput for a robot outside the fleet, a bank of another target count
  /// than the fleet's (when the fleet lists its targets), or an algorithm that is not decentralized.
  RobotAgent(Instance fleet, int robot, TargetBank bank, RobotAgentSettings settings = {});

  int robot() const { return tracker_.robot(); }
  const TargetBank& bank() const { return tracker_.bank(); }

  /// Starts step `time`'s exchange with the measurements this robot took (stamped `time`).
  void begin_exchange(double time, std::span<const TargetObservation> own);
  /// One of its own that arrived after the exchange began.
  void measured(const TargetObservation& own) { tracker_.measured(own); }
  /// The encoded MeasurementBroadcast of this round; none: nothing to pass on.
  std::optional<std::vector<std::uint8_t>> exchange_outbox();
  /// A neighbour's broadcast (its own is ignored). InvalidInput for bytes that are not one, or
  /// for a measurement of another step (stamped other than `time`), which would block its
  /// target's filter with a stamp from the future.
  void receive_exchange(std::span<const std::uint8_t> bytes);

  /// The measurements of the step this robot holds: its own and those relayed to it, in the
  /// order of begin_planning's results once planning began.
  std::span<const SharedObservation> held() const { return tracker_.held(); }

  /// Fuses what the exchange holds, predicts every target to time + dt and starts this step's
  /// planner with the robot at `pose`. Returns one result per measurement fused.
  std::vector<FuseResult> begin_planning(const Pose& pose);
  /// The encoded planner Message of the next round (message.hpp); none: stay silent.
  std::optional<std::vector<std::uint8_t>> planning_outbox();
  /// A neighbour's message of the current round (its own is ignored). InvalidInput for bytes
  /// that are not a message, or name robots or targets this fleet does not have.
  void receive_planning(std::span<const std::uint8_t> bytes);

  bool decided() const { return planning_ && planning_->planner().decided(); }
  /// The planner's decision; idle before it decided.
  const Decision& decision() const;
  /// What the robot does this step: its decision's action and target, or (idle, or undecided so
  /// far) idle_action on its own estimates. It knows no team's uncovered targets, so with
  /// sensing limits an idle robot with nothing in reach looks for the nearest target of any.
  /// Before the first begin_planning, none (failed, action -1).
  RobotCommand command() const;
  /// Every target's estimate after the step's fusion, at the step's start (the bank holds them
  /// predicted to time + dt).
  const std::vector<Estimate>& fused() const { return fused_; }
  /// Planning rounds started this step (planning_outbox calls).
  int planning_rounds() const { return planning_rounds_; }
  /// The planning round in which the robot decided; 0 while undecided.
  int decided_round() const { return planning_ ? planning_->planner().decided_round() : 0; }

 private:
  Instance fleet_;
  RobotAgentSettings settings_;
  RobotTracker tracker_;
  double time_ = 0.0;
  std::vector<Estimate> fused_{};
  std::optional<AgentPlanning> planning_{};
  int planning_rounds_ = 0;
};

}  // namespace mrtt
