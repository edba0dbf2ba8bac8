#pragma once
/// One robot's planner of a decentralized assignment (DESIGN.md §6). It knows only its own view
/// of the step and what arrives in messages, and it does not know how they travel: each round,
/// `outbox()` gives what to broadcast to the neighbours, `receive()` takes what one of them
/// broadcast, and `decided()` / `decision()` say whether the robot has settled on a team, a
/// target and an action, or on staying idle. network.hpp runs N of them over a simulated radio.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/decentralized/message.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// The fleet's settings of a step, which every robot knows: an instance's all but its robots,
/// targets and shared action set.
struct StepSettings {
  int team_size = 1;
  double dt = 0.5;
  Metric metric = Metric::trace;
  SensorNoise sensor_noise{};
  SensingRegion sensing{};
  UnicycleOrder unicycle = UnicycleOrder::move_then_turn;
};

/// What one robot knows before any message: its index among `num_robots`, itself (its action
/// set spelled out), every target's a priori estimate and the fleet's settings. The other robots
/// it learns of from their messages.
struct RobotView {
  int robot = 0;
  int num_robots = 1;
  RobotSpec self{};
  std::vector<Estimate> targets{};
  StepSettings settings{};
};

/// Robot `robot`'s view of the instance.
RobotView robot_view(const Instance& instance, int robot);

/// The instance of `settings` with `robots` and `targets` (no shared action set: each robot
/// spells out its own).
Instance step_of(const StepSettings& settings, std::vector<RobotSpec> robots, std::vector<Estimate> targets);

struct RobotPlannerSettings {
  std::optional<int> hops{};  ///< deliveries a message is relayed over (≥ 1); none: unlimited
  /// The last round: a robot undecided after it takes the idle decision (RobotPlanner::timed_out).
  /// None: default_max_rounds.
  std::optional<int> max_rounds{};
  /// Rounds without news after which a robot stops waiting for robots it has not heard of
  /// (disconnected graphs, hop limits, losses). On a connected lossless graph news arrives every
  /// round until everyone is heard, so this never cuts a phase short there.
  int patience = 3;
  /// The radio's probability of losing a delivery, as far as the caller knows it (in [0, 1]).
  /// 0: the lossless protocol, message for message. Above 0 the planner repairs losses: it keeps
  /// saying what a neighbour may lack, relays the pairs a phase settled to a neighbour behind,
  /// and waits patience + 2 · loss_wait(drop_probability) rounds of silence before it gives up
  /// on a robot it has not heard (docs/decentralized.md "Losses").
  double drop_probability = 0.0;
};

/// Rounds in which a link losing each delivery with probability p (capped at
/// largest_planned_drop) delivers none of a broadcast repeated every round with probability at
/// most 10⁻⁶: ⌈ln 10⁻⁶ / ln p⌉; 0 for p = 0. 6 at p = 0.1, 12 at 0.3, 20 at 0.5, 39 at 0.7, 132 at 0.9.
int loss_wait(double drop_probability);

/// Above this drop probability the planners wait as for it: the rounds stay bounded (a default
/// call finishes in seconds) at the price of exactness, which then is likely but not near-certain.
inline constexpr double largest_planned_drop = 0.95;

/// (min(M, ⌊N/n⌋) + 2) · (2N + 4): enough for every phase of distributed-greedy (and for gather
/// and auction) on any connected graph without losses. With losses each of those rounds becomes
/// 2 · loss_wait(p) + 1 (p capped at largest_planned_drop): what one of the auction's epochs takes
/// but with probability 2·10⁻⁶ per link, the dearest any planner pays for a lossless round. INT_MAX
/// when the product is larger (from about 33 000 robots and targets; no run gets that far).
int default_max_rounds(int robots, int targets, int team_size, double drop_probability = 0.0);

/// A robot's choice: its team (increasing robot indices, itself among them), their actions
/// (aligned with the team), the target and w; target -1 means idle.
struct Decision {
  int target = -1;
  std::vector<int> team{};
  std::vector<int> actions{};
  double quality = 0.0;
  bool idle() const { return target < 0; }
};

namespace detail {
class Protocol;
}

class RobotPlanner {
 public:
  /// `algorithm` is gather, distributed_greedy or auction (InvalidInput otherwise, or for a
  /// view or settings out of range).
  RobotPlanner(Algorithm algorithm, RobotView view, RobotPlannerSettings settings = {});
  RobotPlanner(RobotPlanner&&) noexcept;
  RobotPlanner& operator=(RobotPlanner&&) noexcept;
  ~RobotPlanner();

  /// Starts the next round: takes in what was received in the previous one, then returns what
  /// to broadcast to every neighbour (none: stay silent this round).
  std::optional<Message> outbox();
  /// A neighbour's broadcast of the current round. Throws InvalidInput for a message that cannot
  /// be from this step (a robot or target index out of range, a team of the wrong size).
  void receive(const Message& message);

  /// Whether the robot settled, on a team or on staying idle. Past max_rounds it always has: the
  /// first outbox() call after the last round gives an undecided robot the idle decision.
  bool decided() const;
  /// The robot's choice once decided(); idle before.
  const Decision& decision() const;
  /// Rounds started (outbox calls) when the robot decided, max_rounds when it timed out; 0 while
  /// undecided.
  int decided_round() const;
  /// The robot was still undecided after max_rounds and took the idle decision (DESIGN.md §6:
  /// reported as undecided, NetworkReport::undecided_robots).
  bool timed_out() const;
  /// Quality evaluations (joint actions × targets) this robot has computed.
  std::int64_t evaluations() const;
  int robot() const;
  /// The targets this robot knows a team worth something (w > 0) for, increasing: gather's
  /// greedy on its holdings, distributed-greedy's pairs taken so far, the auction's winning claims
  /// once decided. On a connected lossless graph without hop limit a robot that decided idle
  /// knows every team of the assignment (distributed-greedy decides idle only once its greedy is
  /// over), so the other targets are exactly the assignment's uncovered ones (test_network.cpp);
  /// a robot in a team may not have seen the later phases yet; elsewhere, what its view holds.
  std::vector<int> known_covered() const;

 private:
  std::unique_ptr<detail::Protocol> protocol_;
};

}  // namespace mrtt
