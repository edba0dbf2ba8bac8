#pragma once
/// A feasible random assignment: the floor any planner should beat.

#include <cstdint>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// Random disjoint teams, each with a random joint action, on a random set of
/// min(M, ⌊N/n⌋) targets. The same seed gives the same assignment on every platform.
Assignment random_assignment(const Instance& instance, std::uint64_t seed = 1);

}  // namespace mrtt
