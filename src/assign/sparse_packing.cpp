// The set packing written on the sparse table's entries: its optimum, one conflict component at
// a time (optimal.hpp says why that is exact), and its LP relaxation (bounds.hpp).

#include <algorithm>
#include <numeric>
#include <optional>

#include "assign/conflict_components.hpp"
#include "assign/milp.hpp"
#include "assign/sparse_assignment.hpp"
#include "mrtt/assign/bounds.hpp"
#include "mrtt/assign/optimal.hpp"
#include "mrtt/assign/sparse_lsap.hpp"
#include "mrtt/error.hpp"
#include "parallel.hpp"
#include "stop_request.hpp"

namespace mrtt {

namespace {

/// Union-find over robots [0, N) and targets [N, N + M).
class Components {
 public:
  explicit Components(std::size_t nodes) : parent_(nodes) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int x) {
    while (parent_[static_cast<std::size_t>(x)] != x)
      x = parent_[static_cast<std::size_t>(x)] = parent_[static_cast<std::size_t>(parent_[static_cast<std::size_t>(x)])];
    return x;
  }
  void join(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent_[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }

 private:
  std::vector<int> parent_;
};

/// One component's optimum: its entry per target (targets of the component, in its order).
struct Part {
  std::vector<int> entries;
  double value = 0.0;
  double bound = 0.0;
  bool proven = true;
};

/// n = 1: rows are the component's targets, columns its robots.
Part matching_part(const SparseQualityTable& table, const std::vector<int>& targets) {
  SparseBipartite graph;
  graph.rows = static_cast<int>(targets.size());
  std::vector<int> local(static_cast<std::size_t>(table.num_robots), -1), robot_of;
  graph.row_begin.push_back(0);
  for (const int j : targets) {
    for (int e = table.entry_begin[static_cast<std::size_t>(j)]; e < table.entry_begin[static_cast<std::size_t>(j) + 1]; ++e) {
      const int r = table.sensing(e)[0];
      if (local[static_cast<std::size_t>(r)] < 0) local[static_cast<std::size_t>(r)] = static_cast<int>(robot_of.size()), robot_of.push_back(r);
      graph.column.push_back(local[static_cast<std::size_t>(r)]);
      graph.weight.push_back(table.quality[static_cast<std::size_t>(e)]);
    }
    graph.row_begin.push_back(static_cast<int>(graph.column.size()));
  }
  graph.columns = static_cast<int>(robot_of.size());
  const std::vector<int> column_of_row = max_weight_matching(graph);
  Part part;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    int chosen = -1;
    for (int e = graph.row_begin[k]; e < graph.row_begin[k + 1]; ++e)
      if (graph.column[static_cast<std::size_t>(e)] == column_of_row[k]) chosen = table.entry_begin[static_cast<std::size_t>(targets[k])] + (e - graph.row_begin[k]);
    part.entries.push_back(chosen);
    if (chosen >= 0) part.value += table.quality[static_cast<std::size_t>(chosen)];
  }
  part.bound = part.value;
  return part;
}

/// The set-packing model on the entries of `targets`: one binary per entry (their indices in
/// `columns`); a row per sensing robot and per target (≤ 1), and, when `most_entries` is set,
/// one for the number of entries (the robots to fill them).
OsiClpSolverInterface entry_model(const SparseQualityTable& table, const std::vector<int>& targets,
                                  std::optional<double> most_entries, std::vector<int>& columns) {
  for (const int j : targets)
    for (int e = table.entry_begin[static_cast<std::size_t>(j)]; e < table.entry_begin[static_cast<std::size_t>(j) + 1]; ++e)
      columns.push_back(e);
  std::vector<int> robot_row(static_cast<std::size_t>(table.num_robots), -1), target_row(static_cast<std::size_t>(table.num_targets), -1);
  int rows = 0;
  for (const int e : columns)
    for (const int r : table.sensing(e))
      if (robot_row[static_cast<std::size_t>(r)] < 0) robot_row[static_cast<std::size_t>(r)] = rows++;
  for (const int j : targets) target_row[static_cast<std::size_t>(j)] = rows++;
  const int count_row = most_entries ? rows++ : -1;
  detail::ColumnModel model;
  for (const int e : columns) {
    for (const int r : table.sensing(e)) model.add_entry(robot_row[static_cast<std::size_t>(r)], 1.0);
    model.add_entry(target_row[static_cast<std::size_t>(table.entry_target[static_cast<std::size_t>(e)])], 1.0);
    if (count_row >= 0) model.add_entry(count_row, 1.0);
    model.end_column(-table.quality[static_cast<std::size_t>(e)]);
  }
  model.row_lower.assign(static_cast<std::size_t>(rows), -COIN_DBL_MAX);
  model.row_upper.assign(static_cast<std::size_t>(rows), 1.0);
  if (count_row >= 0) model.row_upper[static_cast<std::size_t>(count_row)] = *most_entries;
  return detail::load_unit_box(model);
}

/// n ≥ 2: the entry model of one component with CBC, searched for the seconds left of the
/// call's time limit (none: until proven). A component reached after the limit is left empty and
/// unproven, bounded by its targets' best entries, so that the time limit bounds the whole call
/// rather than each component.
Part packing_part(const SparseQualityTable& table, const std::vector<int>& targets, std::optional<int> most_entries,
                  const detail::StopCondition& stop) {
  Part part;
  part.entries.assign(targets.size(), -1);
  if (targets.size() == 1 && !most_entries) {  // one target: its best entry
    const int first = table.entry_begin[static_cast<std::size_t>(targets[0])];
    const auto begin = table.quality.begin() + first, end = table.quality.begin() + table.entry_begin[static_cast<std::size_t>(targets[0]) + 1];
    const auto best = std::max_element(begin, end);
    part.entries[0] = first + static_cast<int>(best - begin);
    part.value = part.bound = *best;
    return part;
  }
  const std::optional<double> seconds = stop.seconds_left();
  if (seconds == 0.0) {
    part.proven = false;
    for (int j : targets) {
      double best = 0.0;
      for (int e = table.entry_begin[static_cast<std::size_t>(j)]; e < table.entry_begin[static_cast<std::size_t>(j) + 1]; ++e)
        best = std::max(best, table.quality[static_cast<std::size_t>(e)]);
      part.bound += best;
    }
    return part;
  }
  std::vector<int> columns;
  OsiClpSolverInterface solver = entry_model(table, targets, most_entries, columns);
  const int cols = static_cast<int>(columns.size());
  for (int c = 0; c < cols; ++c) solver.setInteger(c);
  CbcModel model(solver);
  detail::configure_cbc(model, {.seconds = seconds});
  detail::branch_and_bound(model, "sparse set packing");
  part.proven = model.isProvenOptimal();
  if (const double* x = model.bestSolution())
    for (int c = 0; c < cols; ++c)
      if (x[c] > 0.5) {
        const int e = columns[static_cast<std::size_t>(c)];
        const auto at = std::lower_bound(targets.begin(), targets.end(), table.entry_target[static_cast<std::size_t>(e)]);
        part.entries[static_cast<std::size_t>(at - targets.begin())] = e;
        part.value += table.quality[static_cast<std::size_t>(e)];
      }
  part.bound = part.proven ? part.value : std::max(part.value, -model.getBestPossibleObjValue());
  return part;
}

/// Above this many filler variables lp_bound pools the fillers.
constexpr double max_filler_variables = 2e5;

/// Filler variables the exact LP would need: one per (entry short of n, robot out of its reach).
double filler_variables(const SparseQualityTable& table) {
  double count = 0.0;
  for (int e = 0; e < table.num_entries(); ++e)
    if (static_cast<int>(table.sensing(e).size()) < table.team_size)
      count += table.num_robots - static_cast<double>(table.in_reach(table.entry_target[static_cast<std::size_t>(e)]).size());
  return count;
}

/// The LP of the dense packing written on entries: y_e per entry, and z_{e,r} for the share of
/// robot r (out of e's reach) filling e, with Σ_r z_{e,r} = (n − |T_e|) y_e, z_{e,r} ≤ y_e and each
/// robot's sensing and filling ≤ 1. A dense LP solution projects onto it (T = S ∩ R_j,
/// X = S \ R_j) and every solution splits back into teams T ∪ X of the same weight, so the
/// optima are equal.
double filler_lp_value(const SparseQualityTable& table) {
  const int N = table.num_robots, M = table.num_targets, n = table.team_size;
  detail::ColumnModel model;
  model.row_lower.assign(static_cast<std::size_t>(N + M), -COIN_DBL_MAX);
  model.row_upper.assign(static_cast<std::size_t>(N + M), 1.0);
  const auto add_row = [&](double lower, double upper) {
    model.row_lower.push_back(lower), model.row_upper.push_back(upper);
    return model.rows() - 1;
  };
  std::vector<int> fill_row(static_cast<std::size_t>(table.num_entries()), -1);
  for (int e = 0; e < table.num_entries(); ++e)
    if (static_cast<int>(table.sensing(e).size()) < n) fill_row[static_cast<std::size_t>(e)] = add_row(0.0, 0.0);
  std::vector<std::vector<int>> bound_rows_of_y(static_cast<std::size_t>(table.num_entries()));
  struct Filler { int entry, robot, bound_row; };
  std::vector<Filler> fillers;
  for (int e = 0; e < table.num_entries(); ++e) {
    const int missing = n - static_cast<int>(table.sensing(e).size());
    if (missing == 0) continue;
    const auto reach = table.in_reach(table.entry_target[static_cast<std::size_t>(e)]);
    for (int r = 0; r < N; ++r) {
      if (std::binary_search(reach.begin(), reach.end(), r)) continue;
      int bound_row = -1;
      if (missing > 1) {  // z ≤ y; implied when one robot fills the entry
        bound_row = add_row(-COIN_DBL_MAX, 0.0);
        bound_rows_of_y[static_cast<std::size_t>(e)].push_back(bound_row);
      }
      fillers.push_back({e, r, bound_row});
    }
  }
  for (int e = 0; e < table.num_entries(); ++e) {
    for (const int r : table.sensing(e)) model.add_entry(r, 1.0);
    model.add_entry(N + table.entry_target[static_cast<std::size_t>(e)], 1.0);
    if (const int f = fill_row[static_cast<std::size_t>(e)]; f >= 0)
      model.add_entry(f, -(n - static_cast<double>(table.sensing(e).size())));
    for (const int row : bound_rows_of_y[static_cast<std::size_t>(e)]) model.add_entry(row, -1.0);
    model.end_column(-table.quality[static_cast<std::size_t>(e)]);
  }
  for (const Filler& f : fillers) {
    model.add_entry(f.robot, 1.0);
    model.add_entry(fill_row[static_cast<std::size_t>(f.entry)], 1.0);
    if (f.bound_row >= 0) model.add_entry(f.bound_row, 1.0);
    model.end_column(0.0);
  }
  OsiClpSolverInterface solver = detail::load_unit_box(model);
  solver.initialSolve();
  if (!solver.isProvenOptimal()) throw SolverError("sparse LP bound: Clp did not reach an optimum");
  return -solver.getObjValue();
}

}  // namespace

Assignment lp_bound(const SparseQualityTable& table) {
  Assignment result;
  result.algorithm = Algorithm::lp_bound;
  result.team_size = table.team_size;
  result.status = AssignmentStatus::upper_bound;
  result.table_kind = TableKind::sparse;
  if (table.num_entries() == 0) return result;
  if (filler_variables(table) <= max_filler_variables) {
    result.value = filler_lp_value(table);
    return result;
  }
  // Fillers pooled: n robots per entry in all, fractionally (what the robot rows imply).
  std::vector<int> targets, columns;
  for (int j = 0; j < table.num_targets; ++j)
    if (table.entry_begin[static_cast<std::size_t>(j)] < table.entry_begin[static_cast<std::size_t>(j) + 1]) targets.push_back(j);
  OsiClpSolverInterface solver = entry_model(table, targets, static_cast<double>(table.num_robots) / table.team_size, columns);
  solver.initialSolve();
  if (!solver.isProvenOptimal()) throw SolverError("sparse LP bound: Clp did not reach an optimum");
  result.value = -solver.getObjValue();
  return result;
}

std::vector<std::vector<int>> detail::conflict_components(const SparseQualityTable& table) {
  const int N = table.num_robots;
  Components graph(static_cast<std::size_t>(N) + static_cast<std::size_t>(table.num_targets));
  for (int e = 0; e < table.num_entries(); ++e)
    for (const int r : table.sensing(e)) graph.join(r, N + table.entry_target[static_cast<std::size_t>(e)]);
  std::vector<int> component_of_root(static_cast<std::size_t>(N) + static_cast<std::size_t>(table.num_targets), -1);
  std::vector<std::vector<int>> components;
  for (int j = 0; j < table.num_targets; ++j) {
    if (table.entry_begin[static_cast<std::size_t>(j)] == table.entry_begin[static_cast<std::size_t>(j) + 1]) continue;
    int& c = component_of_root[static_cast<std::size_t>(graph.find(N + j))];
    if (c < 0) c = static_cast<int>(components.size()), components.emplace_back();
    components[static_cast<std::size_t>(c)].push_back(j);
  }
  return components;
}

Assignment optimal(const SparseQualityTable& table, const OptimalOptions& options) {
  validate(options);
  const auto stop = detail::StopCondition::time_limit(options.time_limit_seconds);
  std::vector<std::vector<int>> components = detail::conflict_components(table);
  const int n = table.team_size;
  std::optional<int> most_entries;
  if (n > 1) {
    std::size_t covered = 0;
    for (const auto& c : components) covered += c.size();
    if (covered * static_cast<std::size_t>(n) > static_cast<std::size_t>(table.num_robots)) {
      // Too few robots to fill every entry: the components share the robot count, one problem.
      most_entries = table.num_robots / n;
      std::vector<int> all;
      for (const auto& c : components) all.insert(all.end(), c.begin(), c.end());
      std::sort(all.begin(), all.end());
      components.assign(1, all);
    }
  }
  std::vector<Part> parts(components.size());
  detail::parallel_for(parts.size(), options.threads, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
      parts[c] = n == 1 ? matching_part(table, components[c]) : packing_part(table, components[c], most_entries, stop);
  });
  std::vector<int> entry_of_target(static_cast<std::size_t>(table.num_targets), -1);
  double value = 0.0, bound = 0.0;
  bool proven = true;
  for (std::size_t c = 0; c < parts.size(); ++c) {
    for (std::size_t k = 0; k < components[c].size(); ++k)
      entry_of_target[static_cast<std::size_t>(components[c][k])] = parts[c].entries[k];
    value += parts[c].value, bound += parts[c].bound, proven = proven && parts[c].proven;
  }
  Assignment result = detail::assignment_from_entries(table, entry_of_target, detail::lowest_fillers(table, entry_of_target));
  result.algorithm = Algorithm::optimal;
  result.status = proven ? AssignmentStatus::proven_optimal : AssignmentStatus::time_limited;
  result.gap = proven ? 0.0 : detail::relative_gap(value, bound);
  return result;
}

}  // namespace mrtt
