#pragma once
/// The MILP plumbing of the exact solvers (set_packing.cpp, sparse_optimal.cpp): a model of 0/1
/// columns loaded into Clp, CBC set up alike for both, and the relative gap they report.

#include <optional>
#include <vector>

#include <CbcModel.hpp>
#include <OsiClpSolverInterface.hpp>

namespace mrtt::detail {

/// A model by columns, minimising `objective`: column c has `element[k]` in row `index[k]` for k
/// in [start[c], start[c + 1]); each row r is bounded by [row_lower[r], row_upper[r]].
struct ColumnModel {
  std::vector<CoinBigIndex> start{0};
  std::vector<int> index;
  std::vector<double> element;
  std::vector<double> objective;
  std::vector<double> row_lower, row_upper;

  int rows() const { return static_cast<int>(row_lower.size()); }
  /// Opens column c = objective.size(): its entries are those added until the next call of end_column.
  void add_entry(int row, double value) { index.push_back(row), element.push_back(value); }
  void end_column(double cost) {
    objective.push_back(cost);
    start.push_back(static_cast<CoinBigIndex>(index.size()));
  }
};

/// The model with 0 ≤ x ≤ 1 on every column, in a silent Clp.
OsiClpSolverInterface load_unit_box(const ColumnModel& model);

struct CbcSettings {
  std::optional<double> seconds{};  ///< wall-clock limit; none: until proven
  int threads = 1;
  bool zero_half_cuts = false;      ///< as well as the probing and clique cuts
};

/// CBC on a copy of `solver`, silent and optimal up to LP tolerances (its default cutoff
/// increment, 1e-5, would discard strictly better solutions that differ by less), with the cuts
/// at the root only: re-separating at every node costs more than the nodes it saves here.
/// Threads, when CBC has them, run its deterministic parallel tree search.
void configure_cbc(CbcModel& model, const CbcSettings& settings);

/// model.branchAndBound(); throws SolverError naming `what` when CBC abandons the search.
void branch_and_bound(CbcModel& model, const char* what);

/// (bound − value) / max(|value|, tiny), never negative: how far an unproven value may be from the optimum.
double relative_gap(double value, double bound);

}  // namespace mrtt::detail
