#include "mrtt/format/comparison_store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

namespace fs = std::filesystem;

/// Everything but the timings.
std::vector<std::tuple<int, int, Algorithm, double, std::optional<AssignmentStatus>, std::string>> results_of(
    const std::vector<ComparisonRow>& rows) {
  std::vector<std::tuple<int, int, Algorithm, double, std::optional<AssignmentStatus>, std::string>> out;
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

  /// results.csv without its seconds column (the fifth), which no two runs share.
  static std::string without_seconds(const std::string& csv) {
    std::istringstream lines(csv);
    std::string out, line;
    while (std::getline(lines, line)) {
      std::size_t start = 0;
      for (int field = 0; field < 4; ++field) start = line.find(',', start) + 1;
      out += line.erase(start, line.find(',', start) + 1 - start) + '\n';
    }
    return out;
  }

  /// results.csv of `o` run as two shards, each stored and read back, then merged.
  std::string merged_halves_csv(const CompareOptions& o) const {
    std::vector<StoredComparison> shards;
    for (int k = 0; k < 2; ++k) {
      CompareOptions part = o;
      part.shard = {k, 2};
      write_comparison_store(dir_ / std::to_string(k), {part, run_comparison(part)}, false);
      shards.push_back(read_comparison(dir_ / std::to_string(k)));
    }
    return comparison_files(merge_comparisons(shards)).results_csv;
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

// max_combinations = inf (every exhaustive run, whatever its size) was written as null and then
// refused on reading: "max_combinations: expected a number".
TEST_F(ComparisonStore, UnlimitedCountLimitsRoundTrip) {
  options_.max_combinations = std::numeric_limits<double>::infinity();
  options_.execution.max_evaluations = std::numeric_limits<double>::infinity();
  options_.attacks = {1};
  options_.max_removal_sets = std::numeric_limits<double>::infinity();
  options_.trials = 1;
  write_comparison_store(dir_, {options_, run_comparison(options_)}, false);
  const StoredComparison read = read_comparison(dir_);
  EXPECT_EQ(read.options.max_combinations, options_.max_combinations);
  EXPECT_EQ(read.options.execution.max_evaluations, options_.execution.max_evaluations);
  EXPECT_EQ(read.options.max_removal_sets, options_.max_removal_sets);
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

TEST_F(ComparisonStore, RadioColumnsAndOptionsRoundTripAndShardsMerge) {
  CompareOptions o = options_;
  o.target_counts = {1, 2};
  o.algorithms = {Algorithm::greedy, Algorithm::gather};
  o.comm_ranges = {1.5, std::numeric_limits<double>::infinity()};
  o.drop_probabilities = {0.0, 0.25};
  o.hop_limits = {std::nullopt, 2};
  o.max_robots = {{Algorithm::gather, 2}};
  const std::vector<ComparisonRow> rows = run_comparison(o);
  write_comparison_store(dir_ / "single", {o, rows}, false);
  const std::string csv = test::slurp(dir_ / "single" / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "targets,trial,algorithm,value,seconds,status,comm_range,drop_probability,hops,rounds,diameter,broadcasts,"
            "deliveries,bytes,evaluations_max,evaluations_total,duplicated,undecided,note");
  const StoredComparison read = read_comparison(dir_ / "single");
  EXPECT_EQ(comparison_files(read).results_csv, csv) << "every radio column round-trips";
  EXPECT_EQ(comparison_files(read).options_json, comparison_files({o, {}}).options_json);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(read.rows[k].radio, rows[k].radio);
    EXPECT_EQ(read.rows[k].network.has_value(), rows[k].network.has_value()) << "accounting only of the rows that ran";
    if (rows[k].network) {
      EXPECT_EQ(read.rows[k].network->bytes, rows[k].network->bytes);
    }
    EXPECT_EQ(read.rows[k].duplicated_robots, rows[k].duplicated_robots);
  }
  EXPECT_EQ(read.options.hop_limits, o.hop_limits);
  EXPECT_EQ(read.options.max_robots, o.max_robots);

  EXPECT_EQ(without_seconds(merged_halves_csv(o)), without_seconds(csv));

  // A row whose radio setting is not the one expected there is refused.
  std::string edited = csv;
  const std::size_t first_gather = edited.find(",gather,");
  ASSERT_NE(first_gather, std::string::npos);
  const std::size_t range = edited.find(",1.5,", first_gather);
  edited.replace(range, 5, ",1.6,");
  EXPECT_THROW(parse_comparison(comparison_files({o, {}}).options_json, "comparison.json", edited, "results.csv"), InvalidInput);
}

TEST_F(ComparisonStore, WithoutDecentralizedAlgorithmsTheFilesAreAsBefore) {
  const std::vector<ComparisonRow> rows = run_comparison(options_);
  const ComparisonFiles files = comparison_files({options_, rows});
  EXPECT_EQ(files.results_csv.substr(0, 49), "targets,trial,algorithm,value,seconds,status,note");
  const std::string& json = files.options_json;
  for (const char* key : {"comm_ranges", "drop_probabilities", "hop_limits", "max_robots", "spare_robots", "attacks"})
    EXPECT_EQ(json.find(key), std::string::npos) << key;
}

TEST_F(ComparisonStore, AttackColumnsAndOptionsRoundTripAndShardsMerge) {
  CompareOptions o = *compare_preset("resilient-small");
  o.trials = 2;
  o.algorithms = {Algorithm::greedy, Algorithm::resilient_greedy};
  o.attacks = {0, 2};
  const std::vector<ComparisonRow> rows = run_comparison(o);
  write_comparison_store(dir_ / "single", {o, rows}, false);
  const std::string csv = test::slurp(dir_ / "single" / "results.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "targets,trial,algorithm,value,seconds,status,attacks,robust_value,attack_exact,attack,note");
  const StoredComparison read = read_comparison(dir_ / "single");
  EXPECT_EQ(comparison_files(read).results_csv, csv) << "every attack column round-trips";
  const std::string json = comparison_files({o, {}}).options_json;
  EXPECT_EQ(comparison_files(read).options_json, json);
  EXPECT_EQ(read.options.attacks, o.attacks);
  EXPECT_EQ(read.options.spare_robots, 2);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    ASSERT_TRUE(read.rows[k].robustness);
    EXPECT_EQ(read.rows[k].robustness->attack, rows[k].robustness->attack);
    EXPECT_EQ(read.rows[k].robustness->robust_value, rows[k].robustness->robust_value);
  }

  EXPECT_EQ(without_seconds(merged_halves_csv(o)), without_seconds(csv));

  // A shard written before max_removal_sets existed: its attack was bounded by max_combinations.
  auto old_json = nlohmann::ordered_json::parse(json);
  ASSERT_TRUE(old_json.contains("max_removal_sets"));
  old_json.erase("max_removal_sets");
  const StoredComparison old_shard = parse_comparison(old_json.dump(), "comparison.json", csv, "results.csv");
  EXPECT_EQ(old_shard.options.max_removal_sets, o.max_combinations);

  // A row whose α is not the one expected there, or whose attack is not a list of robots, is refused.
  const auto refused = [&](const std::string& from, const std::string& to) {
    std::string edited = csv;
    const std::size_t at = edited.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    edited.replace(at, from.size(), to);
    EXPECT_THROW(parse_comparison(json, "comparison.json", edited, "results.csv"), InvalidInput) << to;
  };
  refused(",ok,2,", ",ok,1,");
  refused(",true,", ",yes,");
}

/// The message of the error (InvalidInput, or IoError for files) that reading `dir` throws;
/// "accepted" when it reads.
std::string read_error(const fs::path& dir) {
  return test::refusal_message<Error>([&] { read_comparison(dir); });
}

TEST_F(ComparisonStore, BadShardFilesAreRejectedNamingFileAndField) {
  const fs::path shard = stored_shard(0, 2);
  const std::string json = test::slurp(shard / "comparison.json"), csv = test::slurp(shard / "results.csv");
  const std::string file = (shard / "comparison.json").string();
  const auto with_options = [&](const std::string& from, const std::string& to) {
    std::string edited = json;
    const std::size_t at = edited.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    std::ofstream(shard / "comparison.json") << edited.replace(at, from.size(), to);
    return read_error(shard);
  };
  const std::string shard_field = "\"shard\": [\n  0,\n  2\n ]";
  // The shard index and count are used as indices when merging: the out-of-range ones crashed it.
  EXPECT_EQ(with_options(shard_field, "\"shard\": [100000000, 2]"),
            file + ": shard: expected i/k with 0 <= i < k, got 100000000/2");
  EXPECT_EQ(with_options(shard_field, "\"shard\": [0, 0]"), file + ": shard: expected i/k with 0 <= i < k, got 0/0");
  EXPECT_EQ(with_options(shard_field, "\"shard\": [0, -5]"), file + ": shard: expected i/k with 0 <= i < k, got 0/-5");
  EXPECT_EQ(with_options(shard_field, "\"shard\": [0]"), file + ": shard: expected an array of 2 elements, got 1");
  EXPECT_EQ(with_options(shard_field, "\"shard\": [0, 1e12]"), file + ": shard[1]: expected an integer");
  EXPECT_EQ(with_options(shard_field, "\"shard\": [0, 10000000000]"), file + ": shard[1]: integer out of range");
  EXPECT_EQ(with_options("\"trials\": 3", "\"trials\": \"3\""), file + ": trials: expected an integer");
  EXPECT_EQ(with_options("\"trials\": 3", "\"trials\": -3"), file + ": trials: must be >= 1");
  EXPECT_EQ(with_options("\"trials\": 3", "\"trails\": 3"), file + ": trails: unknown key");
  EXPECT_EQ(with_options("\"trials\": 3,", ""), file + ": missing required key \"trials\"");
  EXPECT_EQ(with_options("\"greedy\"", "\"fastest\"").rfind(file + ": algorithms[0]: unknown algorithm \"fastest\" (expected greedy, ", 0),
            0u);
  EXPECT_EQ(with_options("\"optimal\"", "\"greedy\""), file + ": algorithms[1]: \"greedy\" given twice");
  EXPECT_EQ(with_options("\"seed\": 1", "\"seed\": -1"), file + ": seed: integer out of range");
  EXPECT_EQ(with_options("\"team_size\": 2", "\"team_size\": 2,"), file + ": invalid JSON at line 2, column 17: syntax error while parsing object key - unexpected ','; expected string literal");
  EXPECT_EQ(with_options(json, "[1, 2]"), file + ": expected an object");
  std::ofstream(shard / "comparison.json") << json;
  EXPECT_EQ(read_error(shard), "accepted");

  const std::string results = (shard / "results.csv").string();
  const auto with_rows = [&](const std::string& edited) {
    std::ofstream(shard / "results.csv") << edited;
    return read_error(shard);
  };
  const std::string first_row = csv.substr(0, csv.find('\n', csv.find('\n') + 1) + 1);
  const std::string rest = csv.substr(first_row.size());
  EXPECT_EQ(with_rows(first_row), results + ": 1 rows, but shard 0/2 of this comparison has 6 trials of 3 algorithms")
      << "a truncated file";
  EXPECT_EQ(with_rows(first_row + csv.substr(csv.find('\n') + 1)).rfind(results + ":", 0), 0u) << "a row twice";
  std::string swapped = csv;
  std::swap(swapped[swapped.find("greedy")], swapped[swapped.find("optimal")]);  // "o" for "g": unknown algorithm
  EXPECT_EQ(with_rows(swapped), results + ":2: algorithm: unknown algorithm \"oreedy\"");
  std::string renumbered = csv;
  renumbered.replace(renumbered.find("\n1,0,") + 1, 3, "7,0");
  EXPECT_EQ(with_rows(renumbered), results + ":2: expected the row of M = 1, trial 0, greedy here");
  std::string infinite = csv;
  const std::size_t value = infinite.find("greedy,") + 7;
  infinite.replace(value, infinite.find(',', value) - value, "inf");
  EXPECT_EQ(with_rows(infinite), results + ":2: value: expected a finite number, got \"inf\"");
  EXPECT_EQ(with_rows("garbage\n"), results + ":1: not a results.csv header");
  std::ofstream(shard / "results.csv") << csv;
  EXPECT_EQ(read_error(shard), "accepted");

  EXPECT_EQ(with_rows(""), results + ": empty file");
  EXPECT_EQ(read_error(dir_ / "nowhere"), (dir_ / "nowhere").string() + ": no such directory");
  EXPECT_EQ(read_error(shard / "results.csv"), results + ": not a directory");
}

TEST_F(ComparisonStore, MergeChecksTheShardsItIsGiven) {
  std::vector<StoredComparison> shards;
  for (int k = 0; k < 2; ++k) shards.push_back(read_comparison(stored_shard(k, 2)));
  StoredComparison forged = shards[1];
  forged.options.shard = {100000000, 2};  // built in code, not read: merge checks it too
  EXPECT_THROW(merge_comparisons({shards[0], forged}), InvalidInput);
  forged.options.shard = {1, 0};
  EXPECT_THROW(merge_comparisons({shards[0], forged}), InvalidInput);
  forged.options.shard = {1, 2000000000};  // a huge split is refused without allocating for it
  EXPECT_THROW(merge_comparisons({forged}), InvalidInput);
  EXPECT_THROW(merge_comparisons({}), InvalidInput);
  EXPECT_EQ(merge_comparisons(shards).rows.size(), 12u * 3u);
  // Issue 30, item 14: shards of different options name the option and both values.
  StoredComparison other = shards[1];
  other.options.seed = 99;
  try {
    merge_comparisons({shards[0], other});
    ADD_FAILURE() << "merged different comparisons";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()), "shards: shard 0/2 and shard 1/2 are of different comparisons: seed: " +
                                             std::to_string(shards[0].options.seed) + " against 99");
  }
  other = shards[1];
  other.options.attacks = {2};
  try {
    merge_comparisons({shards[0], other});
    ADD_FAILURE() << "merged different comparisons";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(std::string(error.what()), "shards: shard 0/2 and shard 1/2 are of different comparisons: attacks: none against [2]");
  }
}

}  // namespace
}  // namespace mrtt
