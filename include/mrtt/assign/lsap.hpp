#pragma once
/// Rectangular linear sum assignment: the exact solver behind one-robot-per-target matching.

#include <span>
#include <vector>

namespace mrtt {

enum class Sense { minimize, maximize };

/// Result of a rectangular linear sum assignment: min(rows, cols) pairs.
struct LinearAssignment {
  std::vector<int> column_of_row;  ///< column assigned to each row, -1 when the row is left out (rows > cols)
  double total = 0.0;              ///< sum of the chosen entries
};

/// Optimal assignment on a dense row-major rows×cols matrix: every row of the smaller side is
/// matched to a distinct one of the larger side so that the summed entries are minimal (maximal).
///
/// Shortest augmenting paths with dual potentials (Jonker–Volgenant, rectangular form of Crouse
/// 2016): exact, no tolerances, O(min·max·min) time — O(r²c) for r ≤ c — and O(rows + cols)
/// memory besides the matrix, which is never copied. A 0-row or 0-column matrix gives no pairs
/// (every row -1) and total 0.
///
/// Throws mrtt::InvalidInput on a size mismatch or on an entry, named by
/// row and column, that is not finite or exceeds DBL_MAX / 16 in magnitude (where the potentials
/// could overflow).
LinearAssignment solve_linear_assignment(std::span<const double> cost, int rows, int cols,
                                         Sense sense = Sense::minimize);

}  // namespace mrtt
