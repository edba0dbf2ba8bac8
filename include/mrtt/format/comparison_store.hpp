#pragma once
/// The store of `mrtt compare`: results.csv (one row per trial and algorithm) and
/// comparison.json (the options), what a run or a shard of one leaves, and their merge.

#include <filesystem>
#include <string>
#include <vector>

#include "mrtt/experiment/compare.hpp"

namespace mrtt {

/// A comparison as stored: the options it ran with and its rows.
struct StoredComparison {
  CompareOptions options;
  std::vector<ComparisonRow> rows;
};

/// Writes results.csv and comparison.json into `dir` (created if missing). Refuses
/// (InvalidInput) to replace an existing file unless `overwrite`; each file appears complete or
/// not at all, comparison.json last.
void write_comparison_store(const std::filesystem::path& dir, const StoredComparison& comparison, bool overwrite);

/// Reads what write_comparison_store wrote; errors name the file and line.
StoredComparison read_comparison(const std::filesystem::path& dir);

/// Combines the shards of one comparison into what a single run writes. Throws InvalidInput
/// when they belong to different comparisons, a shard is missing or given twice.
StoredComparison merge_comparisons(const std::vector<StoredComparison>& shards);

}  // namespace mrtt
