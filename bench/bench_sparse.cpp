// The sparse quality table at scale: robots and targets uniform in a square whose side grows with
// √N (1,000 robots per 400 m × 400 m), sensing range 15 m, the paper's 9 actions. Each case is
// table + algorithm from the instance, on 1 thread. Run by scripts/bench-report (the sparse
// section of docs/performance.md); `mrtt random-instance --density 0.00625 --max-range 15` writes
// the same instances.
#include <benchmark/benchmark.h>

#include "assign/conflict_components.hpp"
#include "mrtt/mrtt.hpp"

namespace {

constexpr double team_density = 1000.0 / (400.0 * 400.0);  // robots per m²

mrtt::Instance scale_instance(const benchmark::State& state) {
  return mrtt::random_instance({.robots = static_cast<int>(state.range(1)), .targets = static_cast<int>(state.range(2)),
                                .team_size = static_cast<int>(state.range(0)), .seed = 1,
                                .robot_density = team_density, .max_range = 15.0});
}

// Arguments: team size, robots, targets. What a user calls: mrtt::solve with the sparse table,
// which validates the instance, computes the reach lists and rebuilds the table in the calling
// thread's buffers of its previous call. The process's first call faults those buffers in. With
// the default --benchmark_min_time (0.5 s) a first call shorter than that is run again and not
// reported (n = 1, N = 10⁵: the first repetition is then a later call). With
// --benchmark_min_time=0.01 the first repetition is the first call only when that call takes at
// least 10 ms: benchmark 1.7.1 runs a shorter one again, more times, and reports those later calls.
void sparse_table_and_greedy(benchmark::State& state) {
  const mrtt::Instance instance = scale_instance(state);
  const mrtt::SolveOptions options{.algorithm = mrtt::Algorithm::greedy, .quality_table = mrtt::TableKind::sparse};
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::solve(instance, options).assignment.value);
  state.counters["entries"] = mrtt::build_sparse_quality_table(instance).num_entries();
}
BENCHMARK(sparse_table_and_greedy)
    ->ArgNames({"n", "N", "M"})
    ->Args({2, 250, 125})->Args({2, 500, 250})->Args({2, 1000, 500})->Args({2, 2000, 1000})->Args({2, 4000, 2000})
    ->Args({2, 10000, 5000})->Args({2, 20000, 10000})
    ->Args({1, 1000, 1000})->Args({1, 4000, 4000})->Args({1, 10000, 10000})->Args({1, 30000, 30000})
    ->Args({1, 100000, 100000})
    ->Unit(benchmark::kMillisecond);

void sparse_table_and_optimal(benchmark::State& state) {
  const mrtt::Instance instance = scale_instance(state);
  bool proven = true;
  for (auto _ : state) {
    const mrtt::Assignment optimum = mrtt::optimal(mrtt::build_sparse_quality_table(instance));
    proven = proven && optimum.status == mrtt::AssignmentStatus::proven_optimal;
    benchmark::DoNotOptimize(optimum.value);
  }
  if (!proven) state.SkipWithError("not proven optimal");
  state.counters["components"] = static_cast<double>(mrtt::detail::conflict_components(mrtt::build_sparse_quality_table(instance)).size());
}
BENCHMARK(sparse_table_and_optimal)
    ->ArgNames({"n", "N", "M"})
    ->Args({2, 250, 125})->Args({2, 500, 250})->Args({2, 1000, 500})->Args({2, 2000, 1000})
    ->Args({1, 1000, 1000})->Args({1, 4000, 4000})->Args({1, 10000, 10000})
    ->Unit(benchmark::kMillisecond);

// Reach lists + the bound (it needs no sparse table).
void sparse_relaxed_hungarian(benchmark::State& state) {
  const mrtt::Instance instance = scale_instance(state);
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::relaxed_hungarian(instance, mrtt::reach_lists(instance)).value);
}
BENCHMARK(sparse_relaxed_hungarian)
    ->ArgNames({"n", "N", "M"})
    ->Args({2, 250, 125})->Args({2, 1000, 500})->Args({2, 4000, 2000})->Args({2, 10000, 5000})
    ->Args({1, 1000, 1000})->Args({1, 10000, 10000})->Args({1, 100000, 100000})
    ->Unit(benchmark::kMillisecond);

// The dense path on the same instances, where its table fits.
void dense_table_and_greedy(benchmark::State& state) {
  const mrtt::Instance instance = scale_instance(state);
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::greedy(mrtt::build_quality_table(instance)).value);
}
BENCHMARK(dense_table_and_greedy)
    ->ArgNames({"n", "N", "M"})
    ->Args({2, 125, 62})->Args({2, 250, 125})
    ->Args({1, 1000, 1000})->Args({1, 4000, 4000})
    ->Unit(benchmark::kMillisecond);

void dense_table_and_optimal(benchmark::State& state) {
  const mrtt::Instance instance = scale_instance(state);
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::optimal(mrtt::build_quality_table(instance)).value);
}
// n = 2 is left out: CBC on the dense MILP of n = 2, N = 125, M = 62 (480k mostly-zero columns)
// had no result after 9 minutes.
BENCHMARK(dense_table_and_optimal)
    ->ArgNames({"n", "N", "M"})
    ->Args({1, 1000, 1000})->Args({1, 4000, 4000})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
