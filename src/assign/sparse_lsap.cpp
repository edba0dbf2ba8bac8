#include "mrtt/assign/sparse_lsap.hpp"

#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace mrtt {

std::vector<int> max_weight_matching(const SparseBipartite& graph) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const int R = graph.rows, C = graph.columns;
  // Minimise −w; column C + r is row r's private "unmatched" column of cost 0.
  const std::size_t columns = static_cast<std::size_t>(C) + static_cast<std::size_t>(R);
  std::vector<double> u(static_cast<std::size_t>(R), 0.0), v(columns, 0.0), shortest(columns, inf);
  std::vector<int> row_of_column(columns, -1), column_of_row(static_cast<std::size_t>(R), -1), path(columns, -1);
  std::vector<char> scanned(columns, 0);
  std::vector<int> touched, visited_rows;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  for (int current = 0; current < R; ++current) {
    double min_value = 0.0;
    int row = current, sink = -1;
    while (sink < 0) {
      visited_rows.push_back(row);
      const auto relax = [&](int j, double cost) {
        const std::size_t c = static_cast<std::size_t>(j);
        if (scanned[c]) return;
        const double reduced = min_value + cost - u[static_cast<std::size_t>(row)] - v[c];
        if (reduced < shortest[c]) {
          if (shortest[c] == inf) touched.push_back(j);
          shortest[c] = reduced, path[c] = row;
          heap.emplace(reduced, j);
        }
      };
      for (int e = graph.row_begin[static_cast<std::size_t>(row)]; e < graph.row_begin[static_cast<std::size_t>(row) + 1]; ++e)
        relax(graph.column[static_cast<std::size_t>(e)], -graph.weight[static_cast<std::size_t>(e)]);
      relax(C + row, 0.0);
      while (scanned[static_cast<std::size_t>(heap.top().second)] || heap.top().first != shortest[static_cast<std::size_t>(heap.top().second)])
        heap.pop();
      const auto [distance, j] = heap.top();
      heap.pop();
      min_value = distance;
      scanned[static_cast<std::size_t>(j)] = 1;
      if (row_of_column[static_cast<std::size_t>(j)] < 0)
        sink = j;
      else
        row = row_of_column[static_cast<std::size_t>(j)];
    }
    u[static_cast<std::size_t>(current)] += min_value;
    for (const int r : visited_rows)
      if (r != current) u[static_cast<std::size_t>(r)] += min_value - shortest[static_cast<std::size_t>(column_of_row[static_cast<std::size_t>(r)])];
    for (const int j : touched) {
      const std::size_t c = static_cast<std::size_t>(j);
      if (scanned[c]) v[c] -= min_value - shortest[c];
      shortest[c] = inf, scanned[c] = 0;
    }
    for (int j = sink;;) {  // augment along the path
      const int r = path[static_cast<std::size_t>(j)];
      row_of_column[static_cast<std::size_t>(j)] = r;
      std::swap(column_of_row[static_cast<std::size_t>(r)], j);
      if (r == current) break;
    }
    touched.clear(), visited_rows.clear();
    heap = {};
  }
  for (int& column : column_of_row)
    if (column >= C) column = -1;
  return column_of_row;
}

}  // namespace mrtt
