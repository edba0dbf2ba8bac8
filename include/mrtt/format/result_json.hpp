#pragma once
/// The result objects of `mrtt solve --format json` (DESIGN.md §3).

#include <string>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/solve/solve.hpp"

namespace mrtt {

/// DESIGN.md §3's result object.
std::string assignment_to_json(const Assignment& assignment);

/// `mrtt solve --algorithm all`: a JSON array of result objects, skipped algorithms as
/// {"algorithm": name, "skipped": reason}.
std::string comparison_to_json(const std::vector<AlgorithmRun>& runs);

}  // namespace mrtt
