#pragma once
/// A robot node's step with detections (`association: gnn | jpda`), without ROS (docs/ros.md
/// "Decentralized"): PacedRounds over a RobotScanAgent, its step begun by the robot's own scan.
/// Step `stamp`: the scan exchange rounds, the tracker's step on the scans held, then the
/// confirmed-first planning over the tracks predicted to stamp + dt in two phases. The phase rule
/// (every robot evaluates it alike, from the timing alone): the planning rounds that fit before
/// the deadline, P = ⌊step_deadline / round_period⌋ − exchange_rounds, split in two halves;
/// phase 2 begins with planning round second_phase_round() = max(2, ⌊P / 2⌋ + 1). The robot acts
/// once its phase-2 decision is in (out of phase 2: at once), else at the deadline on what it has
/// (undecided: the agent's idle command).

#include <optional>
#include <utility>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/robot_scan_agent.hpp"
#include "paced_rounds.hpp"

namespace mrtt::online {

/// The planning round with which phase 2 begins (the rule above).
int second_phase_round(const RoundTiming& timing);

class ScanRounds final : public PacedRounds {
 public:
  /// Robot `robot` of `scenario` (which tracks detections) with its agent's settings;
  /// InvalidInput for exchange_rounds < 1 or a scenario with `association: known`.
  ScanRounds(Scenario scenario, int robot, RobotAgentSettings settings, RoundTiming timing, Sink& sink);

  /// The targets' estimates its tracker's known tracks start from (validate_priors:
  /// InvalidInput); ignored once the tracker started.
  void set_priors(std::vector<Estimate> priors);
  bool has_priors() const { return !priors_.empty() || agent_.has_value(); }

  /// Its own scan taken at `stamp`, received at `now` (s, one clock), the scan's pose the robot's:
  /// ignored before the priors or when not later than the current step (counted: late_scans());
  /// else the current step
  /// finishes (out of time), the tracker starts at the first step, and the scan exchange begins.
  /// InvalidInput naming the field for a scan that is not this robot's or malformed.
  void scanned(double stamp, Scan own, double now);

  /// Own scans dropped since the start: their step had begun already.
  int late_scans() const { return late_scans_; }

  /// None before the first step.
  const RobotScanAgent* agent() const { return agent_ ? &*agent_ : nullptr; }
  /// The scans of the current step held (its own first).
  std::vector<Scan> held_scans() const;

 private:
  bool started() const override { return agent_.has_value(); }
  std::optional<std::vector<std::uint8_t>> outbox(RadioTraffic traffic) override;
  bool receive(const RadioPacket& packet) override;
  void start_planning() override;
  void before_planning_round(int round) override;
  bool ready_to_act() const override { return agent_->phase() == 2 && agent_->decided(); }
  std::pair<bool, int> decision_rounds() const override { return {agent_->decided(), planning_rounds_}; }

  Scenario scenario_;
  Instance fleet_;
  RobotAgentSettings settings_;
  int second_phase_round_;
  std::vector<Estimate> priors_{};  ///< for the tracker the first step starts
  std::optional<RobotScanAgent> agent_{};
  int planning_rounds_ = 0;  ///< begun this step, over both phases
  int late_scans_ = 0;
};

}  // namespace mrtt::online
