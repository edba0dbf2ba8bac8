#include "mrtt/solve/solve.hpp"

#include <algorithm>
#include <chrono>

#include "mrtt/assign/bounds.hpp"
#include "mrtt/assign/exhaustive.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/assign/optimal.hpp"
#include "mrtt/assign/random_assignment.hpp"
#include "mrtt/decentralized/network.hpp"
#include "mrtt/error.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "assign/sparse_assignment.hpp"
#include "binomial.hpp"
#include "count_limit.hpp"
#include "kept_scratch.hpp"

namespace mrtt {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// The decentralized algorithms compute their own rows, each robot those of its teams.
bool needs_table(Algorithm algorithm) {
  return algorithm != Algorithm::relaxed_hungarian && algorithm != Algorithm::random && !is_decentralized(algorithm) &&
         algorithm != Algorithm::robust_optimal;
}

/// Threads, the time limit and the radio, checked for every algorithm so that a bad option
/// never depends on which one runs.
void validate(const SolveOptions& options, const Instance& instance) {
  validate(OptimalOptions{options.time_limit_seconds, options.threads});
  validate(options.communication, static_cast<int>(instance.robots.size()));
  if (options.attacks && *options.attacks < 0)
    throw InvalidInput("attacks", "must be at least 0, got " + std::to_string(*options.attacks));
  detail::check_count_limit(options.max_combinations, "max_combinations");
  detail::check_count_limit(options.max_evaluations, "max_evaluations");
  detail::check_count_limit(options.max_removal_sets, "max_removal_sets");
}

SolveResult with_network(NetworkRun run) { return {.assignment = std::move(run.assignment), .network = std::move(run.network)}; }
SolveResult with_backups(ResilientPlan plan) { return {.assignment = std::move(plan.assignment), .backups = std::move(plan.backups)}; }

/// One algorithm's result; `table` is null exactly when the algorithm does not need it.
SolveResult plan_by(Algorithm algorithm, const Instance& instance, const QualityTable* table, const SolveOptions& options) {
  const int attacks = options.attacks.value_or(0);
  const ResilientLimits limits{.max_evaluations = options.max_evaluations, .stop = options.stop};
  switch (algorithm) {
    case Algorithm::greedy: return {greedy(*table)};
    case Algorithm::optimal: return {optimal(*table, {options.time_limit_seconds, options.threads})};
    case Algorithm::exhaustive: return {exhaustive(*table, options.max_combinations, options.stop)};
    case Algorithm::relaxed_hungarian: return {relaxed_hungarian(instance, options.threads)};
    case Algorithm::lp_bound: return {lp_bound(*table)};
    case Algorithm::random: return {random_assignment(instance, options.seed)};
    case Algorithm::gather:
    case Algorithm::distributed_greedy:
    case Algorithm::auction:
      return with_network(simulate_network(instance, algorithm, options.communication,
                                           {.threads = options.threads, .max_memory_bytes = options.max_memory_bytes, .stop = options.stop}));
    case Algorithm::resilient_greedy: return with_backups(resilient_greedy(instance, *table, attacks, limits));
    case Algorithm::backup_greedy: return with_backups(backup_greedy(instance, *table, attacks, limits));
    case Algorithm::robust_local_search: return with_backups(robust_local_search(instance, *table, attacks, limits));
    case Algorithm::robust_optimal: return with_backups(robust_optimal(instance, attacks, limits));
  }
  throw InvalidInput("algorithm", "unknown algorithm " + std::to_string(static_cast<int>(algorithm)));
}

/// The result with its robustness when attacks are given and it is a plan.
SolveResult with_robustness(SolveResult result, const Instance& instance, const SolveOptions& options) {
  if (options.attacks && result.assignment.is_plan())
    result.robustness =
        evaluate_robustness(instance, {result.assignment, result.backups}, *options.attacks, options.max_removal_sets, options.stop);
  return result;
}

SolveResult run(Algorithm algorithm, const Instance& instance, const QualityTable* table, const SolveOptions& options) {
  return with_robustness(plan_by(algorithm, instance, table, options), instance, options);
}

/// The quality table of `instance`, rebuilt in this thread's table of the previous call: a
/// fresh table would pay a page fault and a memset per page again (glibc returns freed large
/// blocks to the system), a third of a small step's time. The kept table stays allocated until
/// the thread exits unless it is above `detail::kept_scratch_bytes`.
class ReusedTable {
 public:
  ReusedTable(const Instance& instance, const SolveOptions& options) {
    build_quality_table(instance, table(), {.threads = options.threads, .max_bytes = options.max_memory_bytes});
  }
  ~ReusedTable() {
    if (table().quality.capacity() * sizeof(double) > detail::kept_scratch_bytes) table() = QualityTable{};
  }
  ReusedTable(const ReusedTable&) = delete;
  ReusedTable& operator=(const ReusedTable&) = delete;
  static QualityTable& table() {
    thread_local QualityTable kept;
    return kept;
  }
};

bool runs_on_sparse_table(Algorithm algorithm) {
  return algorithm == Algorithm::greedy || algorithm == Algorithm::optimal || algorithm == Algorithm::lp_bound ||
         algorithm == Algorithm::relaxed_hungarian;
}

/// The algorithms that read the sparse table itself; the relaxed bound needs only the reach lists.
bool needs_sparse_table(Algorithm algorithm) { return runs_on_sparse_table(algorithm) && algorithm != Algorithm::relaxed_hungarian; }

/// The sparse table's reach lists when the table choice (SolveOptions::quality_table) picks it,
/// else none. Unasked, the sparse table is taken when every robot has a range and its entries are
/// fewer than a quarter of the dense table's cells.
bool picks_sparse_table(const Instance& instance, std::optional<TableKind> kind, ReachLists& reach) {
  if (kind == TableKind::dense || (!kind && !has_finite_reach(instance))) return false;
  reach_lists(instance, reach);
  if (kind) return true;
  const double dense_cells = detail::binomial<double>(static_cast<int>(instance.robots.size()), instance.team_size) *
                             static_cast<double>(instance.targets.size());
  return 4.0 * sparse_entry_count(reach, instance.team_size) < dense_cells;
}
std::optional<ReachLists> chosen_sparse_reach(const Instance& instance, std::optional<TableKind> kind) {
  ReachLists reach;
  if (!picks_sparse_table(instance, kind, reach)) return std::nullopt;
  return reach;
}

QualityTableOptions table_options(const SolveOptions& options) {
  return {.threads = options.threads, .max_bytes = options.max_memory_bytes};
}

/// The sparse table and its reach lists, rebuilt in this thread's of the previous call as
/// ReusedTable does for the dense one (and the build and greedy keep their scratch space per
/// thread): a repeated call allocates nothing new but its result.
class ReusedSparseTable {
 public:
  ReusedSparseTable() = default;
  ~ReusedSparseTable() {
    Kept& kept = this_thread();
    const std::size_t bytes = (kept.reach.first.capacity() + kept.reach.robots.capacity() + kept.table.reach_begin.capacity() +
                               kept.table.reach.capacity() + kept.table.entry_begin.capacity() + kept.table.entry_target.capacity() +
                               kept.table.members.capacity() + kept.table.best_actions.capacity()) * sizeof(int) +
                              kept.table.quality.capacity() * sizeof(double);
    if (bytes > detail::kept_scratch_bytes) kept = Kept{};
  }
  ReusedSparseTable(const ReusedSparseTable&) = delete;
  ReusedSparseTable& operator=(const ReusedSparseTable&) = delete;
  ReachLists& reach() { return this_thread().reach; }
  SparseQualityTable& table() { return this_thread().table; }

 private:
  struct Kept {
    ReachLists reach;
    SparseQualityTable table;
  };
  static Kept& this_thread() {
    thread_local Kept kept;
    return kept;
  }
};

/// Whether options.algorithm should run on the sparse table; its reach lists are then in
/// sparse.reach(), and the table in sparse.table() when the algorithm reads it.
bool build_sparse(const Instance& instance, const SolveOptions& options, ReusedSparseTable& sparse) {
  const bool sparse_runs = runs_on_sparse_table(options.algorithm);
  if (options.quality_table == TableKind::sparse && !sparse_runs)
    throw InvalidInput("quality_table", "sparse runs greedy, optimal, lp-bound and relaxed-hungarian only, not " +
                                            std::string(to_string(options.algorithm)));
  if (!sparse_runs) return false;
  const bool with_table = needs_sparse_table(options.algorithm);
  if (with_table && options.quality_table == TableKind::sparse) {  // no choice to make: one pass over the robots
    build_sparse_quality_table(instance, sparse.table(), table_options(options));
    sparse.reach().first.assign(sparse.table().reach_begin.begin(), sparse.table().reach_begin.end());
    sparse.reach().robots.assign(sparse.table().reach.begin(), sparse.table().reach.end());
    return true;
  }
  if (!picks_sparse_table(instance, options.quality_table, sparse.reach())) return false;
  if (with_table) build_sparse_quality_table(instance, sparse.reach(), sparse.table(), table_options(options));
  return true;
}

SparseQualityTable sparse_table(const Instance& instance, const ReachLists& reach, const SolveOptions& options) {
  return build_sparse_quality_table(instance, reach, table_options(options));
}

/// Greedy, optimal or lp-bound on the sparse table (null for the relaxed bound, which runs on
/// the reach lists), with its robustness when attacks are given.
SolveResult run_sparse(Algorithm algorithm, const Instance& instance, const ReachLists& reach, const SparseQualityTable* table,
                       const SolveOptions& options) {
  if (algorithm == Algorithm::relaxed_hungarian) return {relaxed_hungarian(instance, reach, options.threads, options.max_memory_bytes)};
  return with_robustness({algorithm == Algorithm::greedy    ? greedy(*table)
                          : algorithm == Algorithm::optimal ? optimal(*table, {options.time_limit_seconds, options.threads})
                                                            : lp_bound(*table)},
                         instance, options);
}

}  // namespace

SolveResult solve(const Instance& instance, const SolveOptions& options) {
  const auto start = Clock::now();
  validate(instance);
  validate(options, instance);
  ReusedSparseTable sparse;
  if (build_sparse(instance, options, sparse)) {
    const SparseQualityTable* table = needs_sparse_table(options.algorithm) ? &sparse.table() : nullptr;
    SolveResult result = run_sparse(options.algorithm, instance, sparse.reach(), table, options);
    detail::explain_uncovered_targets(result.assignment, sparse.reach());
    result.assignment.seconds = seconds_since(start);
    return result;
  }
  std::optional<ReusedTable> table;
  if (needs_table(options.algorithm)) table.emplace(instance, options);
  SolveResult result = run(options.algorithm, instance, table ? &ReusedTable::table() : nullptr, options);
  explain_uncovered_targets(result.assignment, instance);
  result.assignment.seconds = seconds_since(start);
  return result;
}

SolveResult solve(const Instance& instance, const QualityTable& table, const SolveOptions& options) {
  const auto start = Clock::now();
  validate(options, instance);
  SolveResult result = run(options.algorithm, instance, needs_table(options.algorithm) ? &table : nullptr, options);
  explain_uncovered_targets(result.assignment, instance);
  result.assignment.seconds = seconds_since(start);
  return result;
}

std::vector<AlgorithmRun> solve_all(const Instance& instance, const SolveOptions& options,
                                    std::span<const Algorithm> algorithms) {
  auto start = Clock::now();
  validate(instance);
  validate(options, instance);
  std::optional<ReachLists> reach;
  if (std::any_of(algorithms.begin(), algorithms.end(), runs_on_sparse_table))
    reach = chosen_sparse_reach(instance, options.quality_table);
  const double reach_seconds = seconds_since(start);
  std::optional<SparseQualityTable> sparse;  // built by the first algorithm that reads it: a refusal skips only those
  double sparse_seconds = 0.0;               // with the reach lists
  const auto on_sparse = [&](Algorithm algorithm) { return reach && runs_on_sparse_table(algorithm); };
  const auto on_dense = [&](Algorithm algorithm) { return needs_table(algorithm) && !on_sparse(algorithm); };
  start = Clock::now();
  std::optional<ReusedTable> table;
  if (std::any_of(algorithms.begin(), algorithms.end(), on_dense)) table.emplace(instance, options);
  const double dense_seconds = seconds_since(start);
  std::vector<AlgorithmRun> runs;
  for (Algorithm algorithm : algorithms) {
    start = Clock::now();
    try {
      SolveResult result;
      if (on_sparse(algorithm)) {
        if (needs_sparse_table(algorithm) && !sparse) {
          sparse = sparse_table(instance, *reach, options);
          sparse_seconds = reach_seconds + seconds_since(start);
          start = Clock::now();
        }
        result = run_sparse(algorithm, instance, *reach, sparse ? &*sparse : nullptr, options);
        detail::explain_uncovered_targets(result.assignment, *reach);
      } else {
        result = run(algorithm, instance, on_dense(algorithm) ? &ReusedTable::table() : nullptr, options);
        explain_uncovered_targets(result.assignment, instance);
      }
      const double table_seconds = !on_sparse(algorithm)            ? (on_dense(algorithm) ? dense_seconds : 0.0)
                                   : needs_sparse_table(algorithm) ? sparse_seconds  // with the reach lists
                                                                   : reach_seconds;
      result.assignment.seconds = seconds_since(start) + table_seconds;
      runs.push_back({algorithm, std::move(result), {}});
    } catch (const LimitExceeded& refusal) {
      runs.push_back({algorithm, std::nullopt, refusal.what()});
    }
  }
  return runs;
}

}  // namespace mrtt
