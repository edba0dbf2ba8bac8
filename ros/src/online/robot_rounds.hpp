#pragma once
/// A robot node's step with labelled measurements, without ROS (docs/ros.md "Decentralized"):
/// PacedRounds over a RobotAgent, its step begun by the robot's odometry. The node feeds it
/// odometry, the robot's own measurements, radio packets and the time, and carries out what it
/// asks of its Sink.

#include <optional>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/robot_agent.hpp"
#include "paced_rounds.hpp"

namespace mrtt::online {

class RobotRounds final : public PacedRounds {
 public:
  /// Robot `robot` of `scenario` with its agent's settings; InvalidInput for exchange_rounds < 1.
  RobotRounds(Scenario scenario, int robot, RobotAgentSettings settings, RoundTiming timing, Sink& sink);

  /// The targets' estimates its bank starts from (validate_priors: InvalidInput); ignored once
  /// the bank started.
  void set_priors(std::vector<Estimate> priors);
  bool has_priors() const { return !priors_.empty() || agent_.has_value(); }

  /// Its odometry stamped `stamp`, received at `now` (s, one clock); ignored before the priors.
  /// A later step than the current one begins: the current one finishes first (out of time),
  /// the targets' clock starts with the first step, and the exchange begins with the robot's own
  /// measurements of `stamp`.
  void odometry(double stamp, const Pose& pose, double now);
  /// One of its own measurements: for the exchange under way, or kept for a later step.
  void measured(const TargetObservation& own);

  /// None before the first step.
  const RobotAgent* agent() const { return agent_ ? &*agent_ : nullptr; }

 private:
  bool started() const override { return agent_.has_value(); }
  std::optional<std::vector<std::uint8_t>> outbox(RadioTraffic traffic) override;
  bool receive(const RadioPacket& packet) override;
  void start_planning() override;
  bool ready_to_act() const override { return agent_->decided(); }
  std::pair<bool, int> decision_rounds() const override;

  Scenario scenario_;
  Instance fleet_;
  RobotAgentSettings settings_;
  std::vector<Estimate> priors_{};  ///< for the bank the first step starts
  std::optional<RobotAgent> agent_{};
  std::vector<TargetObservation> pending_{};  ///< own measurements for a step not begun
  bool exchanging_ = false;                   ///< own measurements of the step go to the agent
};

}  // namespace mrtt::online
