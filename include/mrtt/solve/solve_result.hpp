#pragma once
/// What solve() returns: the assignment, with what the layer that planned it reports beside it.
/// Each report is the layer's own type; the assignment knows none of them.

#include <optional>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/decentralized/network_report.hpp"
#include "mrtt/resilient/robustness.hpp"

namespace mrtt {

struct SolveResult {
  Assignment assignment;
  std::optional<NetworkReport> network{};  ///< set by the decentralized algorithms (DESIGN.md §6)
  std::vector<Backup> backups{};           ///< robots beyond the primary teams (resilient algorithms), by target
  std::optional<Robustness> robustness{};  ///< set when attacks are given and the assignment is a plan (DESIGN.md §8)
};

}  // namespace mrtt
