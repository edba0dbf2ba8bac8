#pragma once
/// One planning step of a tracking loop, from what the tracker knows: the poses of the robots
/// that are up and the targets' predicted estimates. Shared by the simulator and the ROS
/// planner, so both plan alike: the same algorithm, seeds, idle policy and time limit.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/execution_settings.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/solve/solve_result.hpp"
#include "mrtt/tracking/search_map.hpp"

namespace mrtt {

struct PlannerSettings {
  Algorithm algorithm = Algorithm::greedy;  ///< one that yields an assignment (not a bound)
  /// Each step's solve() or network runs with these (SolveOptions::execution): plans do not
  /// depend on the threads; once the stop is requested, a plan under way throws Stopped.
  ExecutionSettings execution{};
  std::uint64_t seed = 1;                   ///< step k plans with seed + k (the random algorithm)
  std::optional<int> attacks{};             ///< the failures a resilient algorithm plans for (none: 0)
};

enum class RobotStatus {
  assigned,  ///< in a team: executes its planned action and measures its target
  idle,      ///< in no team: the idle policy (idle_action)
  failed,    ///< down: does not move, measure or plan
};

struct RobotCommand {
  RobotStatus status = RobotStatus::failed;
  int action = -1;  ///< index into the robot's action set; -1 when down
  int target = -1;  ///< the target of its team; -1: none
};

struct Plan {
  /// Robot indices are the fleet's, not those of the robots up. A resilient algorithm's backups
  /// are assigned robots too: they execute their action and measure their target.
  SolveResult result{};
  /// Per fleet robot. Decentralized (plan_over_radio): each robot's own decision, which may claim
  /// a target whose team the assignment left out (a duplicate claim); idle only when it has none.
  std::vector<RobotCommand> robots{};
  double seconds = 0.0;                ///< quality table, assignment and idle policy
};

/// The command of robot `robot` (as `decision.team` names it) carrying out `decision`: its action
/// in the team; failed (no command) when the decision is idle.
RobotCommand command_of(const Decision& decision, int robot);

/// A planning step's instance: the fleet's constants, the robots up (a pose; none: down) at their
/// poses, and the targets' a priori estimates.
struct StepInstance {
  Instance instance{};
  std::vector<int> fleet_index{};  ///< instance robot r is fleet robot fleet_index[r]
};

StepInstance step_instance(const Instance& fleet, std::span<const std::optional<Pose>> poses,
                           std::span<const Estimate> targets);

/// The assignment of a step with fewer robots up than one team needs: every robot idle, every
/// target uncovered (in the step instance's indices).
Assignment no_team(const StepInstance& step, Algorithm algorithm);

/// Renames every robot `result` names (teams, idle robots, backups, the attack, the network
/// report's robots) from the step instance's indices to the fleet's.
void remap_robots(SolveResult& result, std::span<const int> fleet_index);

/// The action of a robot in no team: the one with the best single-robot quality for any target,
/// so that it heads where it will be useful (the first such action on ties). With sensing limits
/// (DESIGN.md §7) a robot may have nothing in reach that needs it: no action ends with the mean
/// of a target of `uncovered_targets` (of any target, when that is empty) inside its sensing
/// region. It goes looking instead: it heads for the nearest of those targets (ties: the largest
/// covariance trace), taking the action that ends closest to its mean, ties to the one that
/// faces it best. Without limits every target is in reach, and only the first rule applies.
int idle_action(const Instance& instance, int robot, std::span<const int> uncovered_targets);

/// The action of robot `robot` that ends closest to `goal`; among those ending equally close
/// (turning in place, or the same translation with different turns), the one that leaves the goal
/// most nearly ahead, so that a field of view comes round to it.
int action_towards(const Instance& instance, int robot, const Eigen::Vector2d& goal);

class Planner {
 public:
  /// `fleet` holds the step's constants: team size, dt, metric, shared actions, sensor noise,
  /// and every robot's sensor and own actions (its poses and targets are not used). Throws
  /// InvalidInput for settings.execution out of range (validate(ExecutionSettings)).
  Planner(Instance fleet, PlannerSettings settings = {});

  const Instance& fleet() const { return fleet_; }
  const PlannerSettings& settings() const { return settings_; }
  /// The command of robot `robot`'s action number `action`.
  const Action& action(int robot, int action) const;

  /// Plans step `step` for the robots with a pose (none: down) and the targets' a priori
  /// estimates. With fewer robots up than one team needs, every robot up is idle. The idle robots
  /// search `search` (search_actions) when it is given, else each takes its idle_action; with the
  /// map's find_value, so do the assigned robots worth more searching (switch_to_search). The
  /// quality table's buffers are reused from call to call.
  Plan plan(int step, std::span<const std::optional<Pose>> poses, std::span<const Estimate> targets,
            const SearchMap* search = nullptr);

 private:
  Instance fleet_;
  PlannerSettings settings_;
  QualityTable table_{};
};

}  // namespace mrtt
