#pragma once
/// The files of `mrtt compare`: results.csv, summary.md, comparison.svg and comparison.json
/// (the options, so that shards can be checked and merged).

#include <filesystem>
#include <vector>

#include "mrtt/experiment/compare.hpp"

namespace mrtt {

struct StoredComparison {
  CompareOptions options;
  std::vector<ComparisonRow> rows;
};

/// Writes the four files into `dir` (created if missing). Refuses (InvalidInput) to replace an
/// existing file unless `overwrite`; each file appears complete or not at all.
void write_comparison(const std::filesystem::path& dir, const StoredComparison& comparison, bool overwrite);

/// Reads what write_comparison wrote; errors name the file and line.
StoredComparison read_comparison(const std::filesystem::path& dir);

/// Combines the shards of one comparison into what a single run writes. Throws InvalidInput
/// when they belong to different comparisons, a shard is missing or given twice.
StoredComparison merge_comparisons(const std::vector<StoredComparison>& shards);

/// The summary: mean ± std per M and algorithm, the paper's ratios, mean seconds.
std::string comparison_summary_markdown(const StoredComparison& comparison);

}  // namespace mrtt
