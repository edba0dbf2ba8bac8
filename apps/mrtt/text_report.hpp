#pragma once
/// Human-readable rendering of an assignment.

#include <ostream>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/assign/instance.hpp"

namespace mrtt::cli {

/// A table (target, robots, actions as [v, ω], quality) followed by the total, idle robots
/// and uncovered targets.
void print_text_report(std::ostream& out, const Instance& instance, const Assignment& assignment);

}  // namespace mrtt::cli
