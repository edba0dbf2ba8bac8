#pragma once
/// The assignment algorithms and bounds by name, without what runs them (solve.hpp).

#include <optional>
#include <span>
#include <string_view>

namespace mrtt {

enum class Algorithm { greedy, optimal, exhaustive, relaxed_hungarian, lp_bound, random };

/// Every algorithm, in the order `solve_all` runs them.
std::span<const Algorithm> all_algorithms();

/// The CLI spelling: "greedy", "optimal", "exhaustive", "relaxed-hungarian", "lp-bound", "random".
std::string_view to_string(Algorithm algorithm);
std::optional<Algorithm> parse_algorithm(std::string_view name);

}  // namespace mrtt
