#pragma once
/// The store of `mrtt compare`: results.csv (one row per trial and algorithm) and
/// comparison.json (the options), what a run or a shard of one leaves, and their merge.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/experiment/compare.hpp"
#include "mrtt/format/input_limits.hpp"

namespace mrtt {

/// A comparison as stored: the options it ran with and its rows.
struct StoredComparison {
  CompareOptions options;
  std::vector<ComparisonRow> rows;
};

/// The text of the store's two files. One table of columns writes and reads results.csv, so
/// that every value round-trips exactly (the robots of a NetworkReport's lists are kept as their
/// counts, ComparisonRow::duplicated_robots and undecided_robots).
struct ComparisonFiles {
  std::string options_json;  ///< comparison.json: the options
  std::string results_csv;   ///< results.csv: one row per trial, algorithm and setting
};
ComparisonFiles comparison_files(const StoredComparison& comparison);

/// ComparisonRow::status as results.csv spells it: "ok" (a plan), "optimal" (proven),
/// "time-limit" (optimal stopped by its time limit), "bound" (an upper bound) or "skipped".
std::string_view comparison_status_name(std::optional<AssignmentStatus> status);

/// Writes results.csv and comparison.json into `dir` (created if missing). Refuses
/// (IoError, std::errc::file_exists) to replace an existing file unless `overwrite`; each file
/// appears complete or not at all, comparison.json last.
void write_comparison_store(const std::filesystem::path& dir, const StoredComparison& comparison, bool overwrite);

/// Reads what write_comparison_store wrote. A shard directory is user input: InvalidInput names
/// the file and the field or line, for a field of the wrong type, options that run_comparison
/// would refuse, or rows other than exactly those of the shard's trials, or nested deeper than
/// max_input_nesting; LimitExceeded (Limit::input_bytes) for a file above limits.max_file_bytes;
/// IoError for a directory or file that is missing or cannot be read.
StoredComparison read_comparison(const std::filesystem::path& dir, const InputLimits& limits = {});

/// read_comparison on the files' text; `json_source` and `csv_source` name them in errors.
StoredComparison parse_comparison(std::string_view options_json, const std::string& json_source,
                                  std::string_view results_csv, const std::string& csv_source);

/// Combines the shards of one comparison into what a single run writes. Throws InvalidInput
/// when their options are invalid or belong to different comparisons, or a shard is missing or
/// given twice.
StoredComparison merge_comparisons(const std::vector<StoredComparison>& shards);

}  // namespace mrtt
