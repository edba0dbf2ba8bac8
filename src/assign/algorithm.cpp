#include "mrtt/assign/algorithm.hpp"

#include <array>
#include <utility>

namespace mrtt {

namespace {

constexpr std::array<std::pair<Algorithm, std::string_view>, 6> algorithm_names{{
    {Algorithm::greedy, "greedy"},
    {Algorithm::optimal, "optimal"},
    {Algorithm::exhaustive, "exhaustive"},
    {Algorithm::relaxed_hungarian, "relaxed-hungarian"},
    {Algorithm::lp_bound, "lp-bound"},
    {Algorithm::random, "random"},
}};
constexpr std::array<Algorithm, algorithm_names.size()> algorithms = [] {
  std::array<Algorithm, algorithm_names.size()> list{};
  for (std::size_t k = 0; k < list.size(); ++k) list[k] = algorithm_names[k].first;
  return list;
}();

}  // namespace

std::span<const Algorithm> all_algorithms() { return algorithms; }

std::string_view to_string(Algorithm algorithm) {
  for (const auto& [a, name] : algorithm_names)
    if (a == algorithm) return name;
  return "unknown";
}

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  for (const auto& [a, n] : algorithm_names)
    if (n == name) return a;
  return std::nullopt;
}

}  // namespace mrtt
