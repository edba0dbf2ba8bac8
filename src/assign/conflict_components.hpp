#pragma once
/// The conflict graph of the sparse table, by which the sparse optimum splits (sparse_packing.cpp).

#include <vector>

#include "mrtt/quality/sparse_quality_table.hpp"

namespace mrtt::detail {

/// Connected components of robots and targets linked through the table's entries (a target to
/// each of an entry's sensing members) that hold an entry, each a list of its targets
/// (increasing), the components in order of their first target.
std::vector<std::vector<int>> conflict_components(const SparseQualityTable& table);

}  // namespace mrtt::detail
