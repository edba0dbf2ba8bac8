#pragma once
/// Human-readable rendering of assignments and comparisons.

#include <ostream>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/solve/solve.hpp"

namespace mrtt::cli {

/// A table (target, robots, actions as [v, ω], quality) followed by the total, idle robots
/// and uncovered targets; then the network accounting of a decentralized assignment.
void print_text_report(std::ostream& out, const Instance& instance, const Assignment& assignment);

/// One line per algorithm: value, ratio to the optimum, proven / bound / skipped, seconds.
void print_comparison(std::ostream& out, const std::vector<AlgorithmRun>& runs);

}  // namespace mrtt::cli
