#pragma once
/// What every decentralized algorithm's planner shares: the robot's view, the round count, the
/// decision and the evaluation count. RobotPlanner holds one Protocol; each algorithm is one
/// subclass, called once per round and message (no virtual call in an inner loop).

#include <memory>
#include <optional>
#include <vector>

#include "mrtt/decentralized/robot_planner.hpp"

namespace mrtt::detail {

class Protocol {
 public:
  Protocol(RobotView view, const RobotPlannerSettings& settings);
  virtual ~Protocol() = default;

  /// None after max_rounds; the first call after it makes a robot still undecided take the idle
  /// decision (timed_out), so that a caller's "until every robot decided" loop ends.
  std::optional<Message> outbox() {
    if (round_ >= max_rounds_) {
      time_out();
      return std::nullopt;
    }
    ++round_;
    return next_message();
  }
  void receive(const Message& message);

  bool decided() const { return decided_round_ > 0; }
  const Decision& decision() const { return decision_; }
  int decided_round() const { return decided_round_; }
  bool timed_out() const { return timed_out_; }
  std::int64_t evaluations() const { return evaluations_; }
  int robot() const { return view_.robot; }
  /// RobotPlanner::known_covered.
  virtual std::vector<int> known_covered() const = 0;

 protected:
  /// The message of round `round_` (rounds count from 1), after what arrived before it.
  virtual std::optional<Message> next_message() = 0;
  /// A message already checked against the step's sizes.
  virtual void take(const Message& message) = 0;

  void decide(Decision decision);
  /// An undecided robot takes the idle decision and says it ran out of rounds.
  void time_out() {
    if (decided()) return;
    timed_out_ = true;
    decide(Decision{});
  }
  /// Whether the radio may lose deliveries: the planner repairs and waits for them.
  bool lossy() const { return settings_.drop_probability > 0.0; }
  /// Whether something that has travelled `hops` deliveries to this robot may be relayed.
  bool relays(int hops) const { return !settings_.hops || hops < *settings_.hops; }
  Message blank_message() const;

  RobotView view_;
  RobotPlannerSettings settings_;
  int robots_, targets_, team_size_;
  int max_rounds_ = 1;  ///< set once the view and settings are checked
  int round_ = 0;
  /// Rounds without news before a robot stops waiting for robots it has not heard of:
  /// patience, plus on a lossy radio 2 · loss_wait (a request, repeated until its answer starts,
  /// and the answer, repeated until the next request shows it arrived).
  int wait_ = 1;
  /// patience + loss_wait: the rounds a broadcast repeated every round takes to cross a link
  /// but with probability 10⁻⁶ (patience on a lossless radio).
  int repeat_wait_ = 1;
  int hop_rounds_ = 1;  ///< rounds a delivery takes, in expectation: ⌈1 / (1 − p)⌉ (p capped)
  std::int64_t evaluations_ = 0;

 private:
  Decision decision_{};
  int decided_round_ = 0;
  bool timed_out_ = false;
};

/// ⌈1 / (1 − p)⌉ for p capped at largest_planned_drop: the rounds a delivery takes, in expectation.
int rounds_per_delivery(double drop_probability);

std::unique_ptr<Protocol> make_gather(RobotView view, const RobotPlannerSettings& settings);
std::unique_ptr<Protocol> make_distributed_greedy(RobotView view, const RobotPlannerSettings& settings);
std::unique_ptr<Protocol> make_auction(RobotView view, const RobotPlannerSettings& settings);
/// Runs `lossless` (a planner told drop probability 0) over a lossy radio in epochs, one of its
/// rounds each, so that it sends and decides exactly what it does over a lossless one
/// (synchronizer.cpp); `settings` are the radio's.
std::unique_ptr<Protocol> make_synchronized(std::unique_ptr<Protocol> lossless, RobotView view,
                                            const RobotPlannerSettings& settings);

}  // namespace mrtt::detail
