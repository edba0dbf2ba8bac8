#pragma once
/// One call from an instance to an assignment: builds the quality table and runs an algorithm.

#include <optional>
#include <string_view>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/assign/instance.hpp"

namespace mrtt {

enum class Algorithm { greedy };

/// The CLI spelling: "greedy".
std::string_view to_string(Algorithm algorithm);
std::optional<Algorithm> parse_algorithm(std::string_view name);

struct SolveOptions {
  Algorithm algorithm = Algorithm::greedy;
  int threads = 1;  ///< for the quality table; results do not depend on it
};

/// Validates the instance (throws InvalidInput), then assigns. `seconds` covers both steps.
Assignment solve(const Instance& instance, const SolveOptions& options = {});

}  // namespace mrtt
