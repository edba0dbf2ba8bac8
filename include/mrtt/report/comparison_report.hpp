#pragma once
/// The report of a comparison: summary.md (the tables) and comparison.svg (the paper's
/// Figs. 8–9), written beside the store's files.

#include <filesystem>
#include <string>
#include <vector>

#include "mrtt/format/comparison_store.hpp"

namespace mrtt {

/// The summary: mean ± std per M and algorithm, the paper's ratios, mean seconds.
std::string comparison_summary_markdown(const StoredComparison& comparison);

/// Mean ± std of every algorithm against M, and the greedy guarantee OPT / (n + 1).
std::string comparison_chart_svg(const StoredComparison& comparison);

/// The files `mrtt compare` writes: results.csv, summary.md, comparison.svg, comparison.json; with
/// decentralized algorithms also rounds.svg, bytes.svg and duplicates.svg, and comparison.svg is
/// their value relative to greedy (and the optimum) against the swept radio parameter.
std::vector<std::string> comparison_report_files(const CompareOptions& options);

/// Writes comparison_report_files into `dir` (created if missing): the store's results.csv and
/// comparison.json, the summary and the figures. Refuses (IoError, std::errc::file_exists) before
/// writing anything when one exists, unless `overwrite`.
void write_comparison(const std::filesystem::path& dir, const StoredComparison& comparison, bool overwrite);

}  // namespace mrtt
