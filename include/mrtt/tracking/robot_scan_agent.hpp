#pragma once
/// One robot of the decentralized closed loop of unlabelled detections on its own (DESIGN.md §6
/// "Closed loop", §9): its tracker of detections and, each step, the confirmed-first planning with
/// its own planner, for a robot that runs alone on its machine. Like RobotAgent it neither knows
/// how its broadcasts travel nor when a round ends: the caller carries the bytes and paces the
/// rounds and the switch to the second phase (a robot node by its clock; over a lossless
/// synchronous radio the agents reproduce the simulator's decentralized detection steps). A step,
/// planned on the tracks of the last one and ending at `end`:
///
///  1. begin_planning(pose, end): predicts the tracks to `end` and starts phase 1, the planner on
///     the confirmed tracks; rounds of planning_outbox() and receive_planning();
///  2. begin_second_phase(): a robot idle after phase 1 that knows every confirmed track covered
///     plans the tentative tracks with the others so; rounds again; command();
///  3. once the robots moved and scanned at `end`: begin_exchange(end, own scan); rounds of
///     exchange_outbox() and receive_exchange(); track(): the tracker's step on the scans held.
///
/// Each planning message goes in a PlanningEnvelope (planning_envelope.hpp) carrying the digest
/// of the robot's tracks and the phase; a robot ignores a message of another digest or phase, so
/// it plans only with the robots that hold exactly its tracks (docs/decentralized.md
/// "Detections"), and a message of another step (another digest: every track ages) is ignored.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/tracking/agent_planning.hpp"
#include "mrtt/tracking/robot_scan_tracker.hpp"

namespace mrtt {

class RobotScanAgent {
 public:
  /// Robot `robot` of `fleet` (the step's constants, as Planner takes them; poses and targets are
  /// not used), tracking with `tracker`. InvalidInput for a robot outside the fleet or settings
  /// out of range (RobotAgent's).
  RobotScanAgent(Instance fleet, int robot, Tracker tracker, RobotAgentSettings settings = {});

  int robot() const { return tracker_.robot(); }
  const Tracker& tracker() const { return tracker_.tracker(); }

  /// Starts the exchange of the scans taken at `stamp` with this robot's own (RobotScanTracker).
  void begin_exchange(double stamp, const Scan& own);
  /// The encoded ScanBroadcast of this round; none: nothing to pass on.
  std::optional<std::vector<std::uint8_t>> exchange_outbox();
  /// A neighbour's broadcast (its own is ignored). InvalidInput for bytes that are not one, or
  /// for a scan of another step (stamped other than the exchange's).
  void receive_exchange(std::span<const std::uint8_t> bytes);
  /// The scans held: its own and those relayed to it.
  std::span<const SharedScan> held() const { return tracker_.held(); }
  /// The tracker's step on every scan held, in order of robot (Tracker::step's refusals).
  TrackerStepReport track();

  /// Predicts the tracks to `end` (not before the tracker's time) and starts phase 1 with the
  /// robot at `pose`: its planner on the confirmed tracks, target k its k-th confirmed track.
  void begin_planning(const Pose& pose, double end);
  /// Ends phase 1 and starts phase 2 when this robot takes part: it is idle after phase 1 (or
  /// undecided), there are tentative tracks, and every confirmed track has a team it knows of
  /// (RobotPlanner::known_covered). Its planner then plans the tentative tracks (target k its
  /// k-th tentative track); the others stay out of phase 2, silent. Returns whether it takes
  /// part. InvalidInput before begin_planning or after the second phase began.
  bool begin_second_phase();
  /// 0 before the step's planning, else 1 or 2 (also for a robot that stays out of phase 2).
  int phase() const { return phase_; }

  /// The digest of the tracks this step is planned on (track_digest).
  std::uint64_t digest() const { return digest_; }
  /// The encoded PlanningEnvelope of the next round; none: stay silent (or out of the phase).
  std::optional<std::vector<std::uint8_t>> planning_outbox();
  /// A neighbour's envelope of the current round: taken when it carries this robot's digest and
  /// phase (and this robot plans in the phase), ignored otherwise (its own too); returns whether
  /// it was taken. InvalidInput before the step's planning began, for bytes that are not an
  /// envelope, or for a message naming robots or targets this step does not have.
  bool receive_planning(std::span<const std::uint8_t> bytes);

  /// Whether the planner of the current phase decided (a robot out of phase 2: true).
  bool decided() const;
  /// The planner's decision of the phase it was assigned in, its team and target naming the
  /// phase's robots and targets; idle if none.
  const Decision& decision() const;
  /// What the robot does this step, its target naming a track by its index in tracker().tracks():
  /// its phase-2 decision if it was assigned there, else its phase-1 decision, else (idle or
  /// undecided) idle_action on the confirmed tracks, given those it knows uncovered. Before the
  /// first begin_planning, none (failed, action -1).
  RobotCommand command() const;
  /// The live tracks' estimates at `end`, as planned on (one per track).
  const std::vector<Estimate>& predicted() const { return predicted_; }
  /// Planning rounds started in the current phase (planning_outbox calls).
  int planning_rounds() const { return planning_rounds_; }

 private:
  /// The planner of the current phase; null when out of it or before planning.
  AgentPlanning* current();

  Instance fleet_;
  RobotAgentSettings settings_;
  RobotScanTracker tracker_;
  Pose pose_{};
  std::vector<Estimate> predicted_{};
  std::uint64_t digest_ = 0;
  int phase_ = 0;
  std::vector<int> confirmed_{}, tentative_{};  ///< the phases' targets: indices into the tracks
  std::optional<AgentPlanning> first_{}, second_{};
  int planning_rounds_ = 0;
};

}  // namespace mrtt
