#include "mrtt/assign/set_packing.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <numeric>
#include <string>

#include <CbcHeuristic.hpp>
#include <CoinPackedVector.hpp>

#include "assign/greedy_order.hpp"
#include "assign/greedy_teams.hpp"
#include "assign/milp.hpp"
#include "mrtt/error.hpp"
#include "stop_request.hpp"

// Model: one binary per (team, target) pair, a row per robot and per target (≤ 1) and one
// cardinality row (= K). Pairs are named by their row-major index team · num_targets + target.
//
// CBC on the whole model is slow (unfinished after 14 min for 100 robots in pairs on 50
// targets): the LP optimum is highly degenerate, and every root and node solve runs over all
// columns. Instead, in steps that each keep an optimum:
//  1. drop pairs dominated per target (combinatorial argument);
//  2. solve the LP once and bound, per column, the weight of any packing using it;
//  3. build a packing greedily, improve it by local search, and drop every column whose bound
//     is below it;
//  4. branch and bound on a core of the best-bounded columns, which in practice holds an
//     optimum;
//  5. if columns outside the core could still beat that, branch and bound on all survivors
//     with at least one outside column and a cutoff at the core optimum.
namespace mrtt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Columns in the core, per model row: large enough to hold an optimum of the degenerate LP
// face in practice, small enough for CBC to search quickly.
constexpr int kCoreColumnsPerRow = 8;

int required_pairs(const SetPackingProblem& p) {
  return std::min(p.num_targets, p.num_robots / p.team_size);
}

void validate(const SetPackingProblem& p) {
  if (p.num_robots < 0 || p.num_targets < 0) throw InvalidInput("set packing", "negative number of robots or targets");
  if (p.team_size < 1) throw InvalidInput("set packing: team_size", "must be >= 1");
  const auto n = static_cast<std::size_t>(p.team_size);
  if (p.team_members.size() % n != 0) {
    throw InvalidInput("set packing: team_members", "size is not a multiple of team_size");
  }
  const std::size_t teams = p.team_members.size() / n;
  if (p.weight.size() != teams * static_cast<std::size_t>(p.num_targets)) {
    throw InvalidInput("set packing: weight", "size is not teams × num_targets");
  }
  if (p.weight.size() > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InvalidInput("set packing: weight", "more than INT_MAX (team, target) pairs");
  }
  for (std::size_t t = 0; t < teams; ++t) {
    const auto team = p.team_members.subspan(t * n, n);
    const std::string where = "set packing: team " + std::to_string(t);
    for (std::size_t a = 0; a < n; ++a) {
      if (team[a] < 0 || team[a] >= p.num_robots) throw InvalidInput(where, "robot index out of range");
      if (std::find(team.begin(), team.begin() + a, team[a]) != team.begin() + a) {
        throw InvalidInput(where, "repeated robot");
      }
    }
  }
  if (!std::all_of(p.weight.begin(), p.weight.end(), [](double w) { return std::isfinite(w); })) {
    throw InvalidInput("set packing: weight", "not finite");
  }
}

std::span<const int> members(const SetPackingProblem& p, int team) {
  return p.team_members.subspan(static_cast<std::size_t>(team) * p.team_size, p.team_size);
}

double weight(const SetPackingProblem& p, int team, int target) {
  return p.weight[static_cast<std::size_t>(team) * p.num_targets + target];
}

double packing_weight(const SetPackingProblem& p, std::span<const int> packing) {
  double sum = 0.0;
  for (const int pair : packing) sum += p.weight[pair];
  return sum;
}

// All pairs in greedy order.
std::vector<int> pairs_by_weight(const SetPackingProblem& p) {
  std::vector<int> order(p.weight.size());
  std::iota(order.begin(), order.end(), 0);
  const int m = p.num_targets;
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return detail::greedy_precedes(p.weight[a], a / m, a % m, p.weight[b], b / m, b % m);
  });
  return order;
}

// The greedy assignment's k pairs, or nothing when it gets stuck before k.
std::vector<int> greedy_packing(const SetPackingProblem& p, int k) {
  const std::vector<int> team_of_target =
      detail::greedy_teams(p.num_robots, p.num_targets, p.team_size, p.team_members, p.weight, k);
  std::vector<int> taken;
  for (int j = 0; j < p.num_targets; ++j) {
    if (team_of_target[j] >= 0) taken.push_back(team_of_target[j] * p.num_targets + j);
  }
  if (static_cast<int>(taken.size()) < k) taken.clear();
  return taken;
}

// First-improvement local search over allowed pairs until no move gains:
//  - give a chosen target, or an uncovered one instead, another team built from its own and
//    free robots;
//  - re-split the robots of two chosen teams into two other teams, in either target order.
void improve_packing(const SetPackingProblem& p, std::span<const char> allowed,
                     std::vector<int>& packing) {
  const int n = p.team_size;
  const int m = p.num_targets;
  const int teams = static_cast<int>(p.team_members.size()) / n;
  std::map<std::vector<int>, int> team_id;  // sorted members → lowest team index
  for (int t = 0; t < teams; ++t) {
    std::vector<int> key(members(p, t).begin(), members(p, t).end());
    std::sort(key.begin(), key.end());
    team_id.try_emplace(std::move(key), t);
  }
  const auto allowed_pair = [&](int team, int target) {
    return allowed[static_cast<std::size_t>(team) * m + target] != 0;
  };
  constexpr double min_gain = 1e-12;  // strict gains only, so the search terminates

  std::vector<int> team_at(m, -1);
  std::vector<int> owner(p.num_robots, -1);  // target whose team holds the robot
  const auto set = [&](int target, int team) {
    team_at[target] = team;
    for (const int r : members(p, team)) owner[r] = target;
  };
  const auto unset = [&](int target) {
    for (const int r : members(p, team_at[target])) owner[r] = -1;
    team_at[target] = -1;
  };
  for (const int pair : packing) set(pair % m, pair / m);

  const auto retarget = [&](int j) {
    for (int t = 0; t < teams; ++t) {
      const auto team = members(p, t);
      if (std::any_of(team.begin(), team.end(),
                      [&](int r) { return owner[r] >= 0 && owner[r] != j; })) {
        continue;
      }
      const double now = weight(p, team_at[j], j);
      for (int j2 = 0; j2 < m; ++j2) {
        if ((j2 == j || team_at[j2] < 0) && allowed_pair(t, j2) &&
            weight(p, t, j2) > now + min_gain) {
          unset(j);
          set(j2, t);
          return true;
        }
      }
    }
    return false;
  };
  std::vector<int> pool(2 * n);
  std::vector<char> pick(2 * n);
  std::vector<int> half[2];
  const auto resplit = [&](int j1, int j2) {
    const int t1 = team_at[j1];
    const int t2 = team_at[j2];
    std::copy(members(p, t1).begin(), members(p, t1).end(), pool.begin());
    std::copy(members(p, t2).begin(), members(p, t2).end(), pool.begin() + n);
    std::sort(pool.begin(), pool.end());
    const double now = weight(p, t1, j1) + weight(p, t2, j2);
    // Each split into two n-sets once: pool[0] always goes to the first half.
    std::fill(pick.begin(), pick.end(), 0);
    std::fill(pick.begin(), pick.begin() + n, 1);
    do {
      half[0].clear();
      half[1].clear();
      for (int i = 0; i < 2 * n; ++i) half[pick[i] ? 0 : 1].push_back(pool[i]);
      const auto a = team_id.find(half[0]);
      const auto b = team_id.find(half[1]);
      if (a == team_id.end() || b == team_id.end()) continue;
      for (const auto& [x, y] : {std::pair(a->second, b->second), std::pair(b->second, a->second)}) {
        if (allowed_pair(x, j1) && allowed_pair(y, j2) &&
            weight(p, x, j1) + weight(p, y, j2) > now + min_gain) {
          unset(j1);
          unset(j2);
          set(j1, x);
          set(j2, y);
          return true;
        }
      }
    } while (std::prev_permutation(pick.begin() + 1, pick.end()));
    return false;
  };

  for (bool improved = true; improved;) {
    improved = false;
    for (int j = 0; j < m; ++j) {
      if (team_at[j] >= 0) improved |= retarget(j);
    }
    for (int j1 = 0; j1 < m; ++j1) {
      for (int j2 = j1 + 1; j2 < m; ++j2) {
        if (team_at[j1] >= 0 && team_at[j2] >= 0) improved |= resplit(j1, j2);
      }
    }
  }
  packing.clear();
  for (int j = 0; j < m; ++j) {
    if (team_at[j] >= 0) packing.push_back(team_at[j] * m + j);
  }
}

// The pairs of `order` that some optimum needs, in index order (Clp's dual simplex runs
// markedly faster on them than in weight order).
//
// Per target j, walk its pairs best first and collect a family F of pairwise robot-disjoint
// teams; once |F| = (k-1)·n + 1, every later pair (t, j) is dropped. Proof: take an optimum
// using a dropped (t, j). Its other k-1 teams cover a set S of (k-1)·n robots, and each robot
// of S meets at most one member of F, so some t' ∈ F avoids S; t' comes before t, so
// w(t', j) ≥ w(t, j), and (t', j) replaces (t, j) feasibly without losing weight. Repeating
// over targets yields an optimum of kept pairs only. The greedy packing also survives (greedy
// visits pairs in this same order): when it takes (t, j) at most (k-1)·n robots are used, so
// some member of F was still free and would have been taken instead, earlier in the order.
std::vector<int> prune_dominated(const SetPackingProblem& p, int k, std::vector<int> order) {
  const long long family_size = static_cast<long long>(k - 1) * p.team_size + 1;
  if (family_size * p.team_size <= p.num_robots) {  // else no family can fill up
    std::vector<char> in_family(static_cast<std::size_t>(p.num_targets) * p.num_robots, 0);
    std::vector<long long> found(p.num_targets, 0);
    std::erase_if(order, [&](int pair) {
      const int target = pair % p.num_targets;
      if (found[target] == family_size) return true;
      char* used = &in_family[static_cast<std::size_t>(target) * p.num_robots];
      const auto team = members(p, pair / p.num_targets);
      if (std::none_of(team.begin(), team.end(), [&](int r) { return used[r]; })) {
        for (const int r : team) used[r] = 1;
        ++found[target];
      }
      return false;
    });
  }
  std::sort(order.begin(), order.end());
  return order;
}

// Rows: robots [0, N), targets [N, N + M), then the cardinality row; column c is pairs[c].
// CBC minimises, so the objective is the negated weight.
OsiClpSolverInterface build_model(const SetPackingProblem& p, int k, std::span<const int> pairs) {
  detail::ColumnModel model;
  const int rows = p.num_robots + p.num_targets + 1;
  for (const int pair : pairs) {
    for (const int r : members(p, pair / p.num_targets)) model.add_entry(r, 1.0);
    model.add_entry(p.num_robots + pair % p.num_targets, 1.0);
    model.add_entry(rows - 1, 1.0);
    model.end_column(-p.weight[pair]);
  }
  // No lower bound on the packing rows, so their duals have one sign (used by column_bounds).
  model.row_lower.assign(static_cast<std::size_t>(rows), -COIN_DBL_MAX);
  model.row_upper.assign(static_cast<std::size_t>(rows), 1.0);
  model.row_lower.back() = model.row_upper.back() = k;
  OsiClpSolverInterface solver = detail::load_unit_box(model);
  // Clp's presolve finds little here and costs a third of the LP time.
  solver.setHintParam(OsiDoPresolveInInitial, false, OsiHintDo);
  for (int c = 0; c < static_cast<int>(pairs.size()); ++c) solver.setInteger(c);
  return solver;
}

// Upper bound, per model column, on the weight of any packing that uses it.
//
// For any duals y ≥ 0 on the robot and target rows and any y_k on the cardinality row, a
// packing x satisfies w·x = yᵀAx + dᵀx ≤ yᵀb + dᵀx with d = w − Aᵀy. If x uses column c, its
// other k − 1 columns add at most the sum P of the k largest positive d, so
// w·x ≤ yᵀb + P + min(d_c, 0). This holds for every such y, so taking y from Clp's (inexact)
// LP duals can only weaken the bound, never invalidate it.
std::vector<double> column_bounds(const SetPackingProblem& p, int k, std::span<const int> pairs,
                                  const OsiClpSolverInterface& solver) {
  const int rows = solver.getNumRows();
  const double* price = solver.getRowPrice();  // Clp minimises −w: its prices are −y
  std::vector<double> y(rows);
  for (int i = 0; i + 1 < rows; ++i) y[i] = std::max(-price[i], 0.0);
  y[rows - 1] = -price[rows - 1];
  double base = y[rows - 1] * k;
  for (int i = 0; i + 1 < rows; ++i) base += y[i];

  const CoinPackedMatrix& matrix = *solver.getMatrixByCol();
  std::vector<double> d(pairs.size());
  std::vector<double> positive;
  for (std::size_t c = 0; c < pairs.size(); ++c) {
    const CoinShallowPackedVector column = matrix.getVector(static_cast<int>(c));
    d[c] = p.weight[pairs[c]];
    for (int e = 0; e < column.getNumElements(); ++e) d[c] -= y[column.getIndices()[e]];
    if (d[c] > 0.0) positive.push_back(d[c]);
  }
  const auto top = positive.begin() + std::min<std::ptrdiff_t>(k, positive.size());
  std::partial_sort(positive.begin(), top, positive.end(), std::greater<>());
  base = std::accumulate(positive.begin(), top, base);
  for (double& v : d) v = base + std::min(v, 0.0);
  return d;
}

// A column set under search: model, pair per column, bound per column.
struct Columns {
  OsiClpSolverInterface solver;
  std::vector<int> pairs;
  std::vector<double> bound;

  void keep(const std::vector<char>& kept) {
    std::vector<int> drop;
    std::size_t size = 0;
    for (std::size_t c = 0; c < pairs.size(); ++c) {
      if (kept[c]) {
        pairs[size] = pairs[c];
        bound[size++] = bound[c];
      } else {
        drop.push_back(static_cast<int>(c));
      }
    }
    pairs.resize(size);
    bound.resize(size);
    solver.deleteCols(static_cast<int>(drop.size()), drop.data());
  }
  // Drops the columns that cannot beat a packing worth `value`; ties stay.
  void keep_above(double value, double tolerance) {
    std::vector<char> kept(pairs.size());
    for (std::size_t c = 0; c < pairs.size(); ++c) kept[c] = bound[c] >= value - tolerance;
    keep(kept);
  }
};

struct Search {
  std::vector<int> packing;  // best found, empty when none
  double bound = kInf;       // on the optimum over the searched model
  bool proven = false;       // packing is optimal, or the model has no packing when empty
};

/// What every search of one call shares: its time limit (the seconds left) and threads.
struct SearchSettings {
  detail::StopCondition stop;
  int threads = 1;
};

// CBC over the columns of `columns`, from the packing `start` (may be empty), accepting only
// packings worth more than `cutoff`.
Search branch_and_bound(const SetPackingProblem& p, const Columns& columns,
                        std::span<const int> start, double cutoff,
                        const SearchSettings& settings) {
  const std::optional<double> seconds = settings.stop.seconds_left();
  if (seconds == 0.0) {  // CBC would still spend its root node
    const double bound = std::accumulate(columns.bound.begin(), columns.bound.end(), -kInf,
                                         [](double a, double b) { return std::max(a, b); });
    return {{start.begin(), start.end()}, bound, false};
  }
  CbcModel model(columns.solver);
  detail::configure_cbc(model, {.seconds = seconds, .threads = settings.threads, .zero_half_cuts = true});
  CbcRounding rounding(model);
  model.addHeuristic(&rounding);
  if (cutoff > -kInf) model.setCutoff(-cutoff);

  model.initialSolve();
  const int cols = model.getNumCols();
  if (!start.empty()) {
    std::vector<char> chosen(p.weight.size(), 0);
    for (const int pair : start) chosen[pair] = 1;
    std::vector<double> x(cols, 0.0);
    for (int c = 0; c < cols; ++c) x[c] = chosen[columns.pairs[c]];
    model.setBestSolution(x.data(), cols, -packing_weight(p, start), true);
  }
  detail::branch_and_bound(model, "set packing");

  Search s;
  s.proven = model.isProvenOptimal() || model.isProvenInfeasible();
  if (const double* x = model.bestSolution()) {
    for (int c = 0; c < cols; ++c) {
      if (x[c] > 0.5) s.packing.push_back(columns.pairs[c]);
    }
  }
  if (s.proven) {
    s.bound = s.packing.empty() ? -kInf : packing_weight(p, s.packing);
  } else {
    s.bound = -model.getBestPossibleObjValue();
  }
  return s;
}

// Branch and bound over `all`, from `incumbent` (may be empty): first on a core of the
// best-bounded columns, then, if other columns could still beat the core optimum, on all
// columns constrained to use one outside the core. Returns the best packing's search.
Search core_then_rest(const SetPackingProblem& p, Columns& all, std::vector<int> incumbent,
                      double tolerance, const SearchSettings& settings) {
  const std::size_t core_size =
      static_cast<std::size_t>(kCoreColumnsPerRow) * all.solver.getNumRows();
  if (all.pairs.size() <= core_size) return branch_and_bound(p, all, incumbent, -kInf, settings);

  std::vector<int> by_bound(all.pairs.size());
  std::iota(by_bound.begin(), by_bound.end(), 0);
  std::stable_sort(by_bound.begin(), by_bound.end(),
                   [&](int a, int b) { return all.bound[a] > all.bound[b]; });
  std::vector<char> in_core(p.weight.size(), 0);
  for (std::size_t i = 0; i < core_size; ++i) in_core[all.pairs[by_bound[i]]] = 1;
  for (const int pair : incumbent) in_core[pair] = 1;  // so the start packing stays feasible
  Columns core = all;
  std::vector<char> kept(core.pairs.size());
  for (std::size_t c = 0; c < kept.size(); ++c) kept[c] = in_core[core.pairs[c]];
  core.keep(kept);
  Search result = branch_and_bound(p, core, incumbent, -kInf, settings);
  if (result.packing.empty()) result.packing = std::move(incumbent);
  const double value = result.packing.empty() ? -kInf : packing_weight(p, result.packing);

  all.keep_above(value, tolerance);
  CoinPackedVector outside;
  double outside_bound = -kInf;
  for (std::size_t c = 0; c < all.pairs.size(); ++c) {
    if (!in_core[all.pairs[c]]) {
      outside.insert(static_cast<int>(c), 1.0);
      outside_bound = std::max(outside_bound, all.bound[c]);
    }
  }
  if (!result.proven) {  // out of time: the optimum is in the core or uses an outside column
    result.bound = std::max(result.bound, outside_bound);
    return result;
  }
  if (outside.getNumElements() == 0) return result;
  all.solver.addRow(outside, 1.0, COIN_DBL_MAX);
  Search rest = branch_and_bound(p, all, {}, value, settings);
  if (rest.packing.empty()) rest.packing = std::move(result.packing);
  rest.bound = std::max(rest.bound, result.bound);
  return rest;
}

/// No K robot-disjoint teams among those offered: the problem as given has no packing.
InvalidInput infeasible(int k) {
  return InvalidInput("set packing: team_members", "fewer than " + std::to_string(k) + " robot-disjoint teams");
}

SetPackingSolution empty_solution(const SetPackingProblem& p) {
  SetPackingSolution s;
  s.team_of_target.assign(p.num_targets, -1);
  s.proven_optimal = true;
  return s;
}

}  // namespace

double SetPackingSolution::gap() const { return proven_optimal ? 0.0 : detail::relative_gap(value, bound); }

void validate(const SetPackingOptions& options) {
  if (options.threads < 1 || options.threads > max_threads)
    throw InvalidInput("threads", "must be from 1 to " + std::to_string(max_threads) + ", got " + std::to_string(options.threads));
  if (options.time_limit_seconds && !(*options.time_limit_seconds > 0.0)) {
    throw InvalidInput("time_limit_seconds", "must be positive seconds (none: no limit), got " +
                                                 std::to_string(*options.time_limit_seconds));
  }
}

SetPackingSolution solve_set_packing(const SetPackingProblem& problem,
                                     const SetPackingOptions& options) {
  validate(problem);
  validate(options);
  const int k = required_pairs(problem);
  if (k == 0) return empty_solution(problem);
  const SearchSettings settings{detail::StopCondition::time_limit(options.time_limit_seconds), options.threads};

  Columns all;
  all.pairs = prune_dominated(problem, k, pairs_by_weight(problem));
  all.solver = build_model(problem, k, all.pairs);
  all.solver.initialSolve();
  if (all.solver.isProvenPrimalInfeasible()) throw infeasible(k);
  if (!all.solver.isProvenOptimal()) throw SolverError("set packing: Clp failed on the LP");
  all.bound = column_bounds(problem, k, all.pairs, all.solver);

  std::vector<int> incumbent = greedy_packing(problem, k);
  if (!incumbent.empty()) {
    std::vector<char> allowed(problem.weight.size(), 0);
    for (const int pair : all.pairs) allowed[pair] = 1;
    improve_packing(problem, allowed, incumbent);
  }
  // Far above the round-off in the bounds, far below any weight difference that matters.
  const double tolerance = 1e-9 * std::max(1.0, std::abs(all.solver.getObjValue()));
  if (!incumbent.empty()) all.keep_above(packing_weight(problem, incumbent), tolerance);

  const Search result = core_then_rest(problem, all, std::move(incumbent), tolerance, settings);
  if (result.packing.empty()) {
    if (result.proven) throw infeasible(k);
    throw SolverError("set packing: no feasible packing found within the time limit");
  }
  SetPackingSolution s = empty_solution(problem);
  for (const int pair : result.packing) {
    s.team_of_target[pair % problem.num_targets] = pair / problem.num_targets;
  }
  for (int j = 0; j < problem.num_targets; ++j) {
    if (s.team_of_target[j] >= 0) s.value += weight(problem, s.team_of_target[j], j);
  }
  s.proven_optimal = result.proven;
  s.bound = s.proven_optimal ? s.value : std::max(s.value, result.bound);
  return s;
}

double set_packing_lp_bound(const SetPackingProblem& problem) {
  validate(problem);
  const int k = required_pairs(problem);
  if (k == 0) return 0.0;
  std::vector<int> pairs(problem.weight.size());
  std::iota(pairs.begin(), pairs.end(), 0);
  OsiClpSolverInterface solver = build_model(problem, k, pairs);
  // With fewer than n·M robots the bound is the LP of DESIGN.md §2 (targets at most once, no
  // cardinality row): weaker than with the row, which only the integer model needs.
  if (k < problem.num_targets) solver.setRowBounds(solver.getNumRows() - 1, -COIN_DBL_MAX, COIN_DBL_MAX);
  solver.initialSolve();
  if (solver.isProvenPrimalInfeasible()) throw infeasible(k);
  if (!solver.isProvenOptimal()) throw SolverError("set packing: Clp failed on the LP relaxation");
  return -solver.getObjValue();
}

}  // namespace mrtt
