#pragma once
/// Maximum-weight bipartite matching on a sparse graph: the LSAP for n = 1 when most weights are 0.

#include <span>
#include <vector>

namespace mrtt {

/// Edges of row r at [row_begin[r], row_begin[r + 1]) of `column` and `weight` (weights > 0).
struct SparseBipartite {
  int rows = 0;
  int columns = 0;
  std::vector<int> row_begin;
  std::vector<int> column;
  std::vector<double> weight;
};

/// A matching of maximum total weight: column of each row, -1 for a row left unmatched. The same
/// optimum as the dense LSAP on the matrix with zeros for the missing edges (a zero pair adds
/// nothing), without the rows × columns matrix.
///
/// Shortest augmenting paths with dual potentials (the dense solver's Jonker–Volgenant / Crouse
/// scheme) where each row also has a private zero-weight column, "unmatched", so every row is
/// matched; Dijkstra runs on a heap over the columns it reaches. Exact, deterministic;
/// O(R · E log E) in the worst case, and close to O(E log E) when augmenting paths stay local,
/// as they do on geometric graphs.
std::vector<int> max_weight_matching(const SparseBipartite& graph);

}  // namespace mrtt
