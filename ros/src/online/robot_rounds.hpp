#pragma once
/// A robot node's step, without ROS (docs/ros.md "Decentralized"): the measurement exchange, then
/// the planning, in rounds paced by the clock, and the command once the robot decided or the
/// step's deadline came. Round k of a step begins round_period · (k − 1) after the step's origin,
/// its stamp plus the smallest delay with which this robot has received odometry (of the last 20
/// steps), so robots whose odometry arrives at different moments still keep the same rounds.
/// The node feeds it odometry, the robot's own measurements, radio packets and the time, and
/// carries out what it asks of its Sink.

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/robot_agent.hpp"
#include "radio_inbox.hpp"

namespace mrtt::online {

struct RoundTiming {
  double round_period = 0.008;  ///< s from one round's start to the next
  double step_deadline = 0.4;   ///< s past the step's origin: the robot acts on what it has decided
  int exchange_rounds = 1;      ///< measurement exchange rounds before the planning (≥ 1)
};

/// What one robot's step cost and carried (the node's RobotDiagnostics, but the latency).
struct StepDiagnostics {
  int exchange_rounds = 0;
  int planning_rounds = 0;  ///< until it decided, or until the deadline
  bool decided = false;
  std::uint64_t bytes_sent = 0;
  int late_messages = 0;
  int unfused = 0;  ///< measurements held but not fused (late or malformed)
  std::vector<std::uint32_t> heard_exchange{}, heard_planning{};  ///< broadcasts delivered, per sender
  std::vector<std::uint32_t> fused_taken_by{}, fused_target{};    ///< per measurement fused
};

class RobotRounds {
 public:
  /// What the node does for it, in the order the rounds ask.
  class Sink {
   public:
    virtual ~Sink() = default;
    /// A step began (stamp(), pose()), after the last one finished.
    virtual void began() = 0;
    virtual void broadcast(const RadioPacket& packet) = 0;
    /// The robot acts: agent().command() is its command for the step.
    virtual void act() = 0;
    /// The step is over (its deadline, or a later step began).
    virtual void finish(const StepDiagnostics& diagnostics) = 0;
    /// A packet from `sender` that the agent refused.
    virtual void refused(int sender, const std::string& why) = 0;
  };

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
  /// A neighbour's broadcast: delivered now when it belongs to this round or an earlier one of
  /// this phase, held for a later round, dropped when stale.
  void arrive(RadioPacket packet);
  /// Begins every round due by `now` (more than one when the caller was kept waiting); acts once
  /// the robot decided; at the deadline acts (if it has not) and finishes the step.
  void tick(double now);

  /// None before the first step.
  const RobotAgent* agent() const { return agent_ ? &*agent_ : nullptr; }
  std::int64_t step() const { return step_; }
  double stamp() const { return stamp_; }
  const Pose& pose() const { return pose_; }

 private:
  enum class Phase { waiting, exchanging, planning };
  void start_planning();
  void next_round();
  void deliver(const RadioPacket& packet);
  void act();
  void finish_step();

  Scenario scenario_;
  Instance fleet_;
  int robot_;
  RobotAgentSettings settings_;
  RoundTiming timing_;
  Sink& sink_;
  std::vector<Estimate> priors_{};  ///< for the bank the first step starts
  std::optional<RobotAgent> agent_{};
  RadioInbox inbox_{};
  std::vector<TargetObservation> pending_{};  ///< own measurements for a step not begun
  Phase phase_ = Phase::waiting;
  std::int64_t step_ = std::numeric_limits<std::int64_t>::min();
  double stamp_ = 0.0;
  double origin_ = 0.0;           ///< the step's rounds are counted from here
  std::deque<double> delays_{};   ///< odometry delays of the last steps
  Pose pose_{};
  int rounds_begun_ = 0;
  int round_ = 0;
  bool acted_ = false;
  StepDiagnostics diagnostics_{};  ///< this step's, filled as it goes
};

}  // namespace mrtt::online
