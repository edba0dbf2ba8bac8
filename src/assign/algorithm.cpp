#include "mrtt/assign/algorithm.hpp"

#include <array>

#include "enum_names.hpp"

namespace mrtt {

namespace {

constexpr detail::EnumNames<Algorithm, 13> algorithm_names{{
    {Algorithm::greedy, "greedy"},
    {Algorithm::optimal, "optimal"},
    {Algorithm::exhaustive, "exhaustive"},
    {Algorithm::relaxed_hungarian, "relaxed-hungarian"},
    {Algorithm::lp_bound, "lp-bound"},
    {Algorithm::random, "random"},
    {Algorithm::gather, "gather"},
    {Algorithm::distributed_greedy, "distributed-greedy"},
    {Algorithm::auction, "auction"},
    {Algorithm::resilient_greedy, "resilient-greedy"},
    {Algorithm::backup_greedy, "backup-greedy"},
    {Algorithm::robust_local_search, "robust-local-search"},
    {Algorithm::robust_optimal, "robust-optimal"},
}};
constexpr std::array<Algorithm, algorithm_names.size()> algorithms = [] {
  std::array<Algorithm, algorithm_names.size()> list{};
  for (std::size_t k = 0; k < list.size(); ++k) list[k] = algorithm_names[k].first;
  return list;
}();
constexpr std::array centralized{Algorithm::greedy,           Algorithm::optimal,  Algorithm::exhaustive,
                                 Algorithm::relaxed_hungarian, Algorithm::lp_bound, Algorithm::random};

}  // namespace

std::span<const Algorithm> all_algorithms() { return algorithms; }

std::span<const Algorithm> centralized_algorithms() { return centralized; }

bool is_decentralized(Algorithm algorithm) {
  return algorithm == Algorithm::gather || algorithm == Algorithm::distributed_greedy || algorithm == Algorithm::auction;
}

bool is_resilient(Algorithm algorithm) {
  return algorithm == Algorithm::resilient_greedy || algorithm == Algorithm::backup_greedy ||
         algorithm == Algorithm::robust_local_search || algorithm == Algorithm::robust_optimal;
}

bool is_bound(Algorithm algorithm) { return algorithm == Algorithm::relaxed_hungarian || algorithm == Algorithm::lp_bound; }

std::string_view to_string(Algorithm algorithm) { return detail::name_of(algorithm_names, algorithm); }

std::optional<Algorithm> parse_algorithm(std::string_view name) { return detail::value_named(algorithm_names, name); }

}  // namespace mrtt
