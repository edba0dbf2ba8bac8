#pragma once
/// Human-readable rendering of assignments and comparisons.

#include <ostream>
#include <vector>

#include "mrtt/problem/instance.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/solve/solve_result.hpp"

namespace mrtt::cli {

/// A table (target, robots, actions as [v, ω], quality) followed by the total, idle robots
/// and uncovered targets; then the network accounting of a decentralized assignment, the backups
/// and the robustness.
void print_text_report(std::ostream& out, const Instance& instance, const SolveResult& result);

/// One line per algorithm: value, ratio to the optimum, proven / bound / skipped, seconds.
void print_comparison(std::ostream& out, const std::vector<AlgorithmRun>& runs);

}  // namespace mrtt::cli
