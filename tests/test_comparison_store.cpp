#include "mrtt/format/comparison_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <tuple>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

namespace fs = std::filesystem;

/// Everything but the timings.
std::vector<std::tuple<int, int, Algorithm, double, std::string, std::string>> results_of(const std::vector<ComparisonRow>& rows) {
  std::vector<std::tuple<int, int, Algorithm, double, std::string, std::string>> out;
  for (const ComparisonRow& r : rows) out.emplace_back(r.targets, r.trial, r.algorithm, r.value, r.status, r.note);
  return out;
}

class ComparisonStore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mrtt-comparison-store-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    options_ = *compare_preset("paper-limited-small");
    options_.trials = 3;
    options_.algorithms = {Algorithm::greedy, Algorithm::optimal, Algorithm::random};
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs shard k of `count` and stores it in dir_/shard<k>.
  fs::path stored_shard(int k, int count) const {
    CompareOptions part = options_;
    part.shard = {k, count};
    const fs::path path = dir_ / ("shard" + std::to_string(k));
    write_comparison_store(path, {part, run_comparison(part)}, false);
    return path;
  }

  fs::path dir_;
  CompareOptions options_;
};

TEST_F(ComparisonStore, WritesAndReadsBackTheSameComparison) {
  const std::vector<ComparisonRow> rows = run_comparison(options_);
  write_comparison_store(dir_, {options_, rows}, false);
  EXPECT_TRUE(fs::is_regular_file(dir_ / "results.csv"));
  const StoredComparison read = read_comparison(dir_);
  EXPECT_EQ(results_of(read.rows), results_of(rows)) << "values round-trip exactly";
  EXPECT_EQ(read.options.algorithms, options_.algorithms);
  EXPECT_EQ(read.options.target_counts, options_.target_counts);
  EXPECT_EQ(read.options.trials, options_.trials);
  EXPECT_THROW(write_comparison_store(dir_, {options_, rows}, false), std::exception) << "never overwrites";
  EXPECT_NO_THROW(write_comparison_store(dir_, {options_, rows}, true));
}

TEST_F(ComparisonStore, ShardsMergedEqualASingleRun) {
  const std::vector<ComparisonRow> single = run_comparison(options_);
  write_comparison_store(dir_ / "single", {options_, single}, false);
  std::vector<StoredComparison> shards;
  for (int k = 0; k < 3; ++k) shards.push_back(read_comparison(stored_shard(k, 3)));
  const StoredComparison merged = merge_comparisons(shards);
  EXPECT_EQ(results_of(merged.rows), results_of(single));
  write_comparison_store(dir_ / "merged", merged, false);
  EXPECT_EQ(test::slurp(dir_ / "merged" / "comparison.json"), test::slurp(dir_ / "single" / "comparison.json"));

  EXPECT_THROW(merge_comparisons({shards[0], shards[1]}), InvalidInput);             // one missing
  EXPECT_THROW(merge_comparisons({shards[0], shards[0], shards[1]}), InvalidInput);  // one twice
  StoredComparison other = shards[2];
  other.options.seed = 99;
  EXPECT_THROW(merge_comparisons({shards[0], shards[1], other}), InvalidInput);  // another comparison
}

}  // namespace
}  // namespace mrtt
