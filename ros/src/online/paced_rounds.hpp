#pragma once
/// What a robot node's step has in common whatever its agent tracks (docs/ros.md "Decentralized"):
/// the exchange of what the robots observed, then the planning, in rounds paced by the clock,
/// and the command once the robot is ready to act or the step's deadline came. Round k of a
/// step begins round_period · (k − 1) after the step's origin, its stamp plus the smallest delay
/// with which this robot has received the observations that begin a step (of the last 20 steps),
/// so robots whose observations arrive at different moments still keep the same rounds.
/// RobotRounds (labelled measurements) and ScanRounds (detections) give it their agent.

#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "mrtt/model/robot.hpp"
#include "radio_inbox.hpp"

namespace mrtt::online {

struct RoundTiming {
  double round_period = 0.008;  ///< s from one round's start to the next
  double step_deadline = 0.4;   ///< s past the step's origin: the robot acts on what it has decided
  int exchange_rounds = 1;      ///< exchange rounds before the planning (≥ 1)
};

/// What one robot's step cost and carried (the node's RobotDiagnostics, but the latency).
struct StepDiagnostics {
  int exchange_rounds = 0;
  int planning_rounds = 0;  ///< until it decided, or until the deadline
  bool decided = false;
  std::uint64_t bytes_sent = 0;
  int late_messages = 0;     ///< broadcasts of a round over: of this phase (delivered) or stale (dropped)
  int ignored_messages = 0;  ///< planning broadcasts the agent did not take (another belief or phase)
  int unfused = 0;           ///< measurements held but not fused (late or malformed)
  std::vector<std::uint32_t> heard_exchange{}, heard_planning{};  ///< broadcasts delivered, per sender
  std::vector<std::uint32_t> fused_taken_by{}, fused_target{};    ///< per measurement fused
};

class PacedRounds {
 public:
  /// What the node does for it, in the order the rounds ask.
  class Sink {
   public:
    virtual ~Sink() = default;
    /// A step began (stamp(), pose()), after the last one finished.
    virtual void began() = 0;
    virtual void broadcast(const RadioPacket& packet) = 0;
    /// The robot acts: its agent's command() is its command for the step.
    virtual void act() = 0;
    /// The step is over (its deadline, or a later step began).
    virtual void finish(const StepDiagnostics& diagnostics) = 0;
    /// A packet from `sender` that the agent refused.
    virtual void refused(int sender, const std::string& why) = 0;
  };

  /// A neighbour's broadcast: delivered now when it belongs to this round or an earlier one of
  /// this phase, held for a later round, dropped when stale.
  void arrive(RadioPacket packet);
  /// Begins every round due by `now` (more than one when the caller was kept waiting); acts once
  /// the robot is ready to; at the deadline acts (if it has not) and finishes the step.
  void tick(double now);

  std::int64_t step() const { return step_; }
  double stamp() const { return stamp_; }
  const Pose& pose() const { return pose_; }

 protected:
  /// Robot `robot` of `robots`; InvalidInput for exchange_rounds < 1.
  PacedRounds(int robot, int robots, double dt, RoundTiming timing, Sink& sink);
  ~PacedRounds() = default;

  /// Step `stamp` (s) with the robot at `pose`, its observations received at `now`: false when
  /// it is not later than the current step. Finishes the current step first (out of time); the
  /// caller then starts its agent's exchange and calls start_rounds(now).
  bool next_step(double stamp, const Pose& pose, double now);
  /// Tells the sink the step began and runs the rounds due by `now`.
  void start_rounds(double now);
  /// The agent has begun (a step may run).
  virtual bool started() const = 0;
  /// This round's broadcast of `traffic`; none: silent.
  virtual std::optional<std::vector<std::uint8_t>> outbox(RadioTraffic traffic) = 0;
  /// Hands a delivered broadcast to the agent: false when the agent ignored it. InvalidInput for
  /// one it refuses.
  virtual bool receive(const RadioPacket& packet) = 0;
  /// The exchange is over: the agent fuses what it holds and starts planning.
  virtual void start_planning() = 0;
  /// Planning round `round` (from 1) is about to begin.
  virtual void before_planning_round(int round) { (void)round; }
  /// The agent's command is final before the deadline.
  virtual bool ready_to_act() const = 0;
  /// Whether the agent decided, and in how many planning rounds (or how many ran).
  virtual std::pair<bool, int> decision_rounds() const = 0;

  int robot_;
  StepDiagnostics diagnostics_{};  ///< this step's, filled as it goes

 private:
  enum class Phase { waiting, exchanging, planning };
  void begin_planning();
  void next_round();
  void deliver(const RadioPacket& packet);
  void act();
  void finish_step();

  int robots_;
  double dt_;
  RoundTiming timing_;
  Sink& sink_;
  RadioInbox inbox_{};
  Phase phase_ = Phase::waiting;
  std::int64_t step_ = std::numeric_limits<std::int64_t>::min();
  double stamp_ = 0.0;
  double origin_ = 0.0;          ///< the step's rounds are counted from here
  std::deque<double> delays_{};  ///< delays of the last steps' observations
  Pose pose_{};
  int rounds_begun_ = 0;
  int round_ = 0;
  bool acted_ = false;
};

}  // namespace mrtt::online
