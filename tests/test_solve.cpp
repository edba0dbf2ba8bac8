#include "mrtt/assign/solve.hpp"

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Solve, AlgorithmNamesRoundTrip) {
  for (Algorithm a : all_algorithms()) EXPECT_EQ(parse_algorithm(to_string(a)), a);
  EXPECT_FALSE(parse_algorithm("all"));
  EXPECT_FALSE(parse_algorithm("hungarian"));
}

TEST(Solve, SolveAllRunsEveryAlgorithmAndOrdersThem) {
  std::mt19937_64 rng(81);
  const Instance instance = test::random_test_instance(rng, 7, 3, 2);
  const std::vector<AlgorithmRun> runs = solve_all(instance, {.threads = 2});
  ASSERT_EQ(runs.size(), all_algorithms().size());
  std::map<Algorithm, double> value;
  for (const AlgorithmRun& run : runs) {
    ASSERT_TRUE(run.result) << to_string(run.algorithm) << ": " << run.skipped;
    EXPECT_EQ(run.result->algorithm, to_string(run.algorithm));
    EXPECT_GE(run.result->seconds, 0.0);
    value[run.algorithm] = run.result->value;
    // solve() on its own gives the same value.
    EXPECT_DOUBLE_EQ(solve(instance, {.algorithm = run.algorithm}).value, run.result->value);
  }
  const double tolerance = 1e-9;
  EXPECT_NEAR(value[Algorithm::optimal], value[Algorithm::exhaustive], tolerance);
  EXPECT_GE(value[Algorithm::lp_bound], value[Algorithm::optimal] - tolerance);
  EXPECT_GE(value[Algorithm::relaxed_hungarian], value[Algorithm::optimal] - tolerance);
  EXPECT_GE(value[Algorithm::optimal], value[Algorithm::greedy] - tolerance);
  EXPECT_GE(value[Algorithm::optimal], value[Algorithm::random] - tolerance);
}

TEST(Solve, SolveAllSkipsWhatDoesNotFit) {
  std::mt19937_64 rng(82);
  const Instance instance = test::random_test_instance(rng, 10, 5, 2);
  const std::vector<AlgorithmRun> runs = solve_all(instance, {.max_combinations = 10});
  const auto exhaustive = std::find_if(runs.begin(), runs.end(), [](const auto& r) { return r.algorithm == Algorithm::exhaustive; });
  ASSERT_NE(exhaustive, runs.end());
  EXPECT_FALSE(exhaustive->result);
  EXPECT_NE(exhaustive->skipped.find("max-combinations"), std::string::npos);
  for (const AlgorithmRun& run : runs)
    if (run.algorithm != Algorithm::exhaustive) {
      EXPECT_TRUE(run.result);
    }
}

}  // namespace
}  // namespace mrtt
