#pragma once
/// The assignment algorithms and bounds by name, without what runs them (solve.hpp).

#include <optional>
#include <span>
#include <string_view>

namespace mrtt {

enum class Algorithm {
  greedy, optimal, exhaustive, relaxed_hungarian, lp_bound, random,
  gather, distributed_greedy, auction,  ///< decentralized (DESIGN.md §6): the robots plan over a radio
  resilient_greedy, backup_greedy, robust_local_search, robust_optimal,  ///< resilient (DESIGN.md §8): plans for α failures
};

/// Every algorithm, in declaration order.
std::span<const Algorithm> all_algorithms();

/// The algorithms that plan with one view of the whole step, in the order `solve_all` and
/// `mrtt compare` run them by default: every algorithm but the decentralized and resilient ones,
/// which run when named (they answer other questions: what a radio costs, what failures cost).
std::span<const Algorithm> centralized_algorithms();

/// Whether the robots plan for themselves over the communication graph (gather,
/// distributed-greedy, auction); the result then carries Assignment::network.
bool is_decentralized(Algorithm algorithm);

/// Whether the algorithm plans for SolveOptions::attacks failures with backups (resilient-greedy,
/// backup-greedy, robust-local-search, robust-optimal).
bool is_resilient(Algorithm algorithm);

/// Whether it computes an upper bound (relaxed-hungarian, lp-bound), not a plan robots can execute.
bool is_bound(Algorithm algorithm);

/// The CLI spelling: "greedy", "optimal", "exhaustive", "relaxed-hungarian", "lp-bound", "random",
/// "gather", "distributed-greedy", "auction", "resilient-greedy", "backup-greedy",
/// "robust-local-search", "robust-optimal".
std::string_view to_string(Algorithm algorithm);
std::optional<Algorithm> parse_algorithm(std::string_view name);

}  // namespace mrtt
