#pragma once
/// The robust value of a plan (DESIGN.md §8): its summed quality after the α robot failures that
/// cost it most, exactly by trying every removal set, or bounded from above by a greedy attacker.

#include <stop_token>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "mrtt/resilient/robustness.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// Robots removed and the plan's summed quality without them.
struct Attack {
  std::vector<int> robots{};  ///< increasing
  double value = 0.0;
};

/// Each function takes a plan with its backups: `{assignment}` for a plan without any.

/// The exact worst case: the removal set A of min(α, robots in the plan) robots of the plan
/// (removing a robot outside it changes nothing; removing more never raises the value) that
/// minimises the summed quality; ties go to the lexicographically first set. Throws
/// LimitExceeded (Limit::assignments) when there are more than `max_combinations` such sets,
/// InvalidInput for α < 0 or a limit not > 0.
Attack robust_value(const Instance& instance, const ResilientPlan& plan, int attacks, double max_combinations = 1e9);

/// α times, removes the plan's robot whose loss lowers the summed quality most (ties: the lower
/// robot index). Its value is an upper bound on the robust value, in O(α · robots in the plan)
/// target evaluations.
Attack greedy_attack(const Instance& instance, const ResilientPlan& plan, int attacks);

/// The robust value when at most `max_removal_sets` removal sets exist, else the greedy attack's
/// bound (attack_exact = false). The default keeps the exact attack within about a second: each
/// set costs a sum over the targets (C(40, 10) = 8.5·10⁸ sets took 110 s). Throws InvalidInput
/// for a limit not > 0, Stopped once `stop` is requested.
Robustness evaluate_robustness(const Instance& instance, const ResilientPlan& plan, int attacks,
                               double max_removal_sets = 1e6, std::stop_token stop = {});

}  // namespace mrtt
