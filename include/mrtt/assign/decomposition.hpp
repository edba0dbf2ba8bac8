#pragma once
/// The conflict graph of the sparse table, and the exact optimum solved one component at a time.
///
/// Robots and targets are linked through the table's entries (a target to each of an entry's
/// sensing members). Two components share no robot and no target, so with enough robots to fill
/// every entry (n · (targets with an entry) ≤ N, always for n = 1) the optimum is the union of
/// the components' optima. Otherwise the fillers couple the components through the robot count,
/// and the components are solved as one problem with a row for it.

#include <optional>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/assign/optimal.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"

namespace mrtt {

/// Connected components that hold an entry, each a list of its targets (increasing), the
/// components in order of their first target: the same for every thread count.
std::vector<std::vector<int>> conflict_components(const SparseQualityTable& table);

/// n = 1: a maximum-weight matching per component (max_weight_matching). n ≥ 2: the set-packing
/// MILP per component (one binary per entry, a row per sensing robot and per target) with CBC.
/// Components run in parallel on `options.threads`; the result does not depend on the count.
/// With a time limit each component gets it whole; proven_optimal holds when every component
/// was proven, and the gap is the summed bounds' over the summed values.
/// Equal in value to optimal() on the dense table.
Assignment optimal(const SparseQualityTable& table, const OptimalOptions& options = {});

/// The LP relaxation of the dense packing, written on the entries: relaxed = true. Up to
/// `max_filler_variables` filler variables (one per entry short of n and robot out of its reach)
/// it is the dense lp_bound exactly; above, the fillers are pooled (n · (entries) ≤ N, as the
/// robot rows imply), which is never below the dense bound and equal to it unless filling is
/// short of robots that are not the entry's own.
Assignment lp_bound(const SparseQualityTable& table);

/// Above this many filler variables lp_bound pools the fillers.
inline constexpr double max_filler_variables = 2e5;

}  // namespace mrtt
