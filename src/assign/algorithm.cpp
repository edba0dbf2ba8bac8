#include "mrtt/assign/algorithm.hpp"

#include <array>

#include "enum_names.hpp"

namespace mrtt {

namespace {

constexpr detail::EnumNames<Algorithm, 6> algorithm_names{{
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

std::string_view to_string(Algorithm algorithm) { return detail::name_of(algorithm_names, algorithm); }

std::optional<Algorithm> parse_algorithm(std::string_view name) { return detail::value_named(algorithm_names, name); }

}  // namespace mrtt
