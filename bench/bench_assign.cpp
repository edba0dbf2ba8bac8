// Quality table, greedy and optimal on instances drawn like the paper's comparison.
// Build with -DMRTT_BUILD_BENCHMARKS=ON; run build/<preset>/bench/bench_assign.
#include <benchmark/benchmark.h>

#include "mrtt/mrtt.hpp"

namespace {

mrtt::Instance paper_instance(int robots, int targets, int team_size) {
  return mrtt::random_instance({.robots = robots, .targets = targets, .team_size = team_size, .seed = 1});
}

// Arguments: team size, robots, targets, threads.
void quality_table_and_greedy(benchmark::State& state) {
  const mrtt::Instance instance = paper_instance(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)),
                                                 static_cast<int>(state.range(0)));
  const int threads = static_cast<int>(state.range(3));
  for (auto _ : state) {
    const mrtt::QualityTable table = mrtt::build_quality_table(instance, {.threads = threads});
    benchmark::DoNotOptimize(mrtt::greedy(table).value);
  }
}
BENCHMARK(quality_table_and_greedy)
    ->ArgNames({"n", "N", "M", "threads"})
    ->Args({2, 20, 10, 1})
    ->Args({2, 50, 25, 1})
    ->Args({2, 50, 25, 2})
    ->Args({1, 1000, 1000, 1})
    ->Args({3, 30, 10, 1})
    ->Unit(benchmark::kMillisecond);

void quality_table_only(benchmark::State& state) {
  const mrtt::Instance instance = paper_instance(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)),
                                                 static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::build_quality_table(instance).quality.data());
}
BENCHMARK(quality_table_only)->ArgNames({"n", "N", "M"})->Args({2, 50, 25})->Args({1, 1000, 1000})->Unit(benchmark::kMillisecond);

// Arguments: team size, robots, targets (the table is built outside the timing).
void optimal_on_table(benchmark::State& state) {
  const mrtt::QualityTable table = mrtt::build_quality_table(paper_instance(
      static_cast<int>(state.range(1)), static_cast<int>(state.range(2)), static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::optimal(table).value);
}
BENCHMARK(optimal_on_table)
    ->ArgNames({"n", "N", "M"})
    ->Args({1, 1000, 1000})
    ->Args({2, 50, 25})
    ->Args({2, 100, 50})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
