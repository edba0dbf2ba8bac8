#include "mrtt/assign/solve.hpp"

#include <chrono>

#include "mrtt/assign/greedy.hpp"

namespace mrtt {

std::string_view to_string(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::greedy: return "greedy";
  }
  return "unknown";
}

std::optional<Algorithm> parse_algorithm(std::string_view name) {
  if (name == "greedy") return Algorithm::greedy;
  return std::nullopt;
}

Assignment solve(const Instance& instance, const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const QualityTable table = build_quality_table(instance, {.threads = options.threads});
  Assignment result = greedy(table);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace mrtt
