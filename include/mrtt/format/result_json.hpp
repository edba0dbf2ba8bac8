#pragma once
/// The result objects of `mrtt solve --format json` (DESIGN.md §3).

#include <string>
#include <string_view>
#include <vector>

#include "mrtt/solve/solve.hpp"
#include "mrtt/solve/solve_result.hpp"

namespace mrtt {

/// Why a target is uncovered, as "uncovered_reasons" words it (DESIGN.md §7): "nothing in reach".
std::string_view to_string(UncoveredReason reason);

/// DESIGN.md §3's result object: the assignment with the reports beside it.
std::string result_to_json(const SolveResult& result);

/// `mrtt solve --algorithm all`: a JSON array of result objects, skipped algorithms as
/// {"algorithm": name, "skipped": reason}.
std::string results_to_json(const std::vector<AlgorithmRun>& runs);

}  // namespace mrtt
