#include "mrtt/assign/lsap.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

/// The matrix as the solver sees it: rows ≤ cols, to be minimised. Transposing through strides
/// and negating on the fly leaves the caller's matrix uncopied; negation is exact, so maximising
/// is exactly minimising -cost.
struct CostView {
  const double* data;
  std::ptrdiff_t row_stride;
  std::ptrdiff_t col_stride;
  double sign;
  int rows;
  int cols;

  double operator()(int i, int j) const { return sign * data[i * row_stride + j * col_stride]; }
};

/// Column of each row in a minimum-cost assignment of `c` (rows ≤ cols).
///
/// Rows are added one at a time; each gets a Dijkstra search over reduced costs
/// c(i, j) - u[i] - v[j] for the cheapest alternating path to a free column, then the potentials
/// are shifted so that the assigned pairs stay tight and all reduced costs of assigned rows stay
/// ≥ 0. Free columns keep v = 0, which makes each partial matching optimal for its rows.
std::vector<int> shortest_augmenting_paths(const CostView& c) {
  constexpr double unreached = std::numeric_limits<double>::infinity();
  const auto num_cols = static_cast<std::size_t>(c.cols);

  std::vector<double> u(static_cast<std::size_t>(c.rows), 0.0);
  std::vector<double> v(num_cols, 0.0);
  std::vector<int> col4row(static_cast<std::size_t>(c.rows), -1);
  std::vector<int> row4col(num_cols, -1);
  // Per-search state, reset rather than reallocated: path length to each column, the row it was
  // reached from, and the columns, unscanned ones first, scanned ones at the back.
  std::vector<double> dist(num_cols);
  std::vector<int> pred(num_cols);
  std::vector<int> order(num_cols);

  // Among equally distant columns take a free one (the search ends sooner), then the lowest
  // index, so the result does not depend on the order of `order`.
  const auto preferred = [&](int j, int other) {
    const bool free_j = row4col[j] < 0;
    return free_j != (row4col[other] < 0) ? free_j : j < other;
  };

  for (int root = 0; root < c.rows; ++root) {
    std::fill(dist.begin(), dist.end(), unreached);
    std::iota(order.begin(), order.end(), 0);
    int unscanned = c.cols;
    double reach = 0.0;  // distance of the column scanned last
    int i = root;
    int sink = -1;
    while (sink < 0) {
      const double offset = reach - u[i];
      double lowest = unreached;
      int best = -1;  // set by the first column: entries are bounded, so every distance is finite
      for (int k = 0; k < unscanned; ++k) {
        const int j = order[k];
        const double d = offset + c(i, j) - v[j];
        if (d < dist[j]) {
          dist[j] = d;
          pred[j] = i;
        }
        if (dist[j] < lowest || (dist[j] == lowest && preferred(j, order[best]))) {
          lowest = dist[j];
          best = k;
        }
      }
      const int j = order[best];
      reach = lowest;
      std::swap(order[best], order[--unscanned]);
      if (row4col[j] < 0)
        sink = j;
      else
        i = row4col[j];
    }

    // Every scanned column is at most `reach` away; shifting by the slack keeps the assigned
    // pairs tight and makes the whole new path tight.
    u[root] += reach;
    for (int k = unscanned; k < c.cols; ++k) {
      const int j = order[k];
      if (j == sink) continue;
      const double slack = reach - dist[j];
      u[row4col[j]] += slack;
      v[j] -= slack;
    }

    // Flip the alternating path from the sink back to the root.
    for (int j = sink;;) {
      const int r = pred[j];
      row4col[j] = r;
      std::swap(col4row[r], j);
      if (r == root) break;
    }
  }
  return col4row;
}

/// With M the largest magnitude, |v| ≤ 2M, |u| ≤ 3M and path lengths lie in [-M, 3M], so no
/// intermediate value exceeds about 9M: this bound keeps them all finite.
constexpr double max_magnitude = DBL_MAX / 16;

void validate(std::span<const double> cost, int rows, int cols) {
  if (rows < 0 || cols < 0)
    throw InvalidInput("cost", "negative size " + std::to_string(rows) + " × " + std::to_string(cols));
  const auto expected = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (cost.size() != expected)
    throw InvalidInput("cost", "has " + std::to_string(cost.size()) + " entries, expected " + std::to_string(rows) +
                                   " × " + std::to_string(cols) + " = " + std::to_string(expected));
  for (std::size_t k = 0; k < cost.size(); ++k) {
    if (std::abs(cost[k]) <= max_magnitude) continue;
    const std::string entry = "entry at row " + std::to_string(k / static_cast<std::size_t>(cols)) + ", column " +
                              std::to_string(k % static_cast<std::size_t>(cols));
    throw InvalidInput("cost", std::isfinite(cost[k]) ? entry + " exceeds DBL_MAX / 16 in magnitude"
                                                      : entry + " is not finite");
  }
}

}  // namespace

LinearAssignment solve_linear_assignment(std::span<const double> cost, int rows, int cols, Sense sense) {
  validate(cost, rows, cols);
  LinearAssignment result{std::vector<int>(static_cast<std::size_t>(rows), -1), 0.0};
  if (cost.empty()) return result;

  const bool transposed = rows > cols;
  const CostView view{cost.data(),
                      transposed ? 1 : cols,
                      transposed ? cols : 1,
                      sense == Sense::maximize ? -1.0 : 1.0,
                      std::min(rows, cols),
                      std::max(rows, cols)};
  std::vector<int> matched = shortest_augmenting_paths(view);
  if (transposed) {
    for (int col = 0; col < cols; ++col) result.column_of_row[matched[col]] = col;
  } else {
    result.column_of_row = std::move(matched);
  }

  for (int row = 0; row < rows; ++row) {
    const int col = result.column_of_row[row];
    if (col >= 0) result.total += cost[static_cast<std::size_t>(row) * static_cast<std::size_t>(cols) + col];
  }
  return result;
}

}  // namespace mrtt
