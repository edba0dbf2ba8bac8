// Quality table, greedy and optimal on instances drawn like the paper's comparison.
// Build with the bench preset; run build/bench/bench/mrtt_benchmarks (scripts/bench-report writes docs/performance.md).
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <numeric>
#include <random>
#include <string>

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
BENCHMARK(quality_table_only)
    ->ArgNames({"n", "N", "M"})
    ->Args({1, 100, 100})
    ->Args({1, 1000, 1000})
    ->Args({2, 20, 10})
    ->Args({2, 50, 25})
    ->Args({2, 100, 50})
    ->Args({2, 200, 100})
    ->Args({3, 30, 10})
    ->Unit(benchmark::kMillisecond);

// A replanning loop: the same table rebuilt in place every step, on the instance of arguments
// (team size, robots, targets).
void rebuild_in_place(benchmark::State& state, int threads) {
  const mrtt::Instance instance = paper_instance(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)),
                                                 static_cast<int>(state.range(0)));
  mrtt::QualityTable table;
  for (auto _ : state) {
    mrtt::build_quality_table(instance, table, {.threads = threads});
    benchmark::DoNotOptimize(mrtt::greedy(table).value);
  }
}

// Arguments: team size, robots, targets, threads.
void quality_table_reused(benchmark::State& state) { rebuild_in_place(state, static_cast<int>(state.range(3))); }
BENCHMARK(quality_table_reused)
    ->ArgNames({"n", "N", "M", "threads"})
    ->Args({2, 20, 10, 1})
    ->Args({2, 50, 25, 1})
    ->Args({2, 50, 25, 2})
    ->Args({1, 1000, 1000, 1})
    ->Unit(benchmark::kMillisecond);

// The same loop on one thread with the kernels of each instruction set (0 portable, 1 AVX2,
// 2 AVX-512); those the processor lacks are reported as skipped.
void quality_table_per_isa(benchmark::State& state) {
  const auto isa = static_cast<mrtt::VectorIsa>(state.range(3));
  if (!mrtt::supported(isa)) {
    state.SkipWithError("this processor cannot run these kernels");
    return;
  }
  const mrtt::VectorIsa saved = mrtt::vector_isa();
  mrtt::set_vector_isa(isa);
  rebuild_in_place(state, 1);
  mrtt::set_vector_isa(saved);
}
BENCHMARK(quality_table_per_isa)
    ->ArgNames({"n", "N", "M", "isa"})
    ->ArgsProduct({{2}, {20}, {10}, {0, 1, 2}})
    ->ArgsProduct({{2}, {50}, {25}, {0, 1, 2}})
    ->ArgsProduct({{1}, {1000}, {1000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

// Greedy alone on a built table. Arguments: team size, robots, targets.
void greedy_on_table(benchmark::State& state) {
  const mrtt::QualityTable table = mrtt::build_quality_table(paper_instance(
      static_cast<int>(state.range(1)), static_cast<int>(state.range(2)), static_cast<int>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(mrtt::greedy(table).value);
}
BENCHMARK(greedy_on_table)
    ->ArgNames({"n", "N", "M"})
    ->Args({2, 50, 25})
    ->Args({1, 1000, 1000})
    ->Unit(benchmark::kMillisecond);

// The linear assignment alone on uniform random costs (maximised, as for qualities).
// Arguments: rows, columns.
void lsap(benchmark::State& state) {
  const int rows = static_cast<int>(state.range(0)), cols = static_cast<int>(state.range(1));
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> cost(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  for (double& c : cost) c = uniform(rng);
  for (auto _ : state)
    benchmark::DoNotOptimize(mrtt::solve_linear_assignment(cost, rows, cols, mrtt::Sense::maximize).total);
}
BENCHMARK(lsap)
    ->ArgNames({"rows", "cols"})
    ->Args({100, 100})
    ->Args({500, 500})
    ->Args({1000, 1000})
    ->Args({2000, 2000})
    ->Args({500, 2000})
    ->Args({2000, 500})
    ->Unit(benchmark::kMillisecond);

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

/// The way the paper's code evaluates the table: for every (team, joint action, target) a full
/// covariance-form EKF update with stacked Jacobians, kept here only as the speed baseline.
double naive_best_total(const mrtt::Instance& instance) {
  const int N = static_cast<int>(instance.robots.size()), n = instance.team_size;
  const std::vector<int> members = mrtt::enumerate_teams(N, n);
  double total = 0.0;
  std::vector<int> actions(static_cast<std::size_t>(n));
  for (std::size_t t = 0; t < members.size(); t += static_cast<std::size_t>(n)) {
    const std::span<const int> team(members.data() + t, static_cast<std::size_t>(n));
    for (std::size_t j = 0; j < instance.targets.size(); ++j) {
      const mrtt::Estimate& prior = instance.targets[j];
      double best = -1e300;
      std::fill(actions.begin(), actions.end(), 0);
      while (true) {
        Eigen::MatrixXd H(0, 2);
        Eigen::VectorXd variances(0);
        for (int k = 0; k < n; ++k) {
          const mrtt::RobotSpec& robot = instance.robots[static_cast<std::size_t>(team[static_cast<std::size_t>(k)])];
          const mrtt::Pose pose = mrtt::pose_after_action(instance, team[static_cast<std::size_t>(k)], actions[static_cast<std::size_t>(k)]);
          const mrtt::MeasurementJacobian Hk = mrtt::measurement_jacobian(robot.sensor, pose, prior.mean);
          const mrtt::Measurement vk = mrtt::noise_variances(robot.sensor, instance.sensor_noise,
                                                             (prior.mean - Eigen::Vector2d(pose.x, pose.y)).norm());
          H.conservativeResize(H.rows() + Hk.rows(), 2);
          H.bottomRows(Hk.rows()) = Hk;
          variances.conservativeResize(variances.size() + vk.size());
          variances.tail(vk.size()) = vk;
        }
        const Eigen::MatrixXd S = H * prior.covariance * H.transpose() + Eigen::MatrixXd(variances.asDiagonal());
        const Eigen::MatrixXd K = prior.covariance * H.transpose() * S.inverse();
        const Eigen::Matrix2d posterior = (Eigen::Matrix2d::Identity() - K * H) * prior.covariance;
        best = std::max(best, prior.covariance.trace() - posterior.trace());
        int k = n;
        while (k > 0 && ++actions[static_cast<std::size_t>(k - 1)] ==
                            static_cast<int>(mrtt::robot_actions(instance, team[static_cast<std::size_t>(k - 1)]).size()))
          actions[static_cast<std::size_t>(--k)] = 0;
        if (k == 0) break;
      }
      total += best;
    }
  }
  return total;
}

// Arguments: team size, robots, targets.
void naive_quality_table(benchmark::State& state) {
  const mrtt::Instance instance = paper_instance(static_cast<int>(state.range(1)), static_cast<int>(state.range(2)),
                                                 static_cast<int>(state.range(0)));
  // The baseline must compute the same table: compare the sums of all w(S, j).
  const mrtt::QualityTable table = mrtt::build_quality_table(instance);
  const double expected = std::accumulate(table.quality.begin(), table.quality.end(), 0.0);
  if (std::abs(naive_best_total(instance) - expected) > 1e-9 * expected) state.SkipWithError("naive table differs");
  for (auto _ : state) benchmark::DoNotOptimize(naive_best_total(instance));
}
BENCHMARK(naive_quality_table)->ArgNames({"n", "N", "M"})->Args({2, 20, 10})->Args({2, 50, 25})->Unit(benchmark::kMillisecond);

// Which kernels the other benchmarks ran, in the output's context.
[[maybe_unused]] const bool isa_in_context = [] {
  benchmark::AddCustomContext("vector_isa", std::string(mrtt::to_string(mrtt::vector_isa())));
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
