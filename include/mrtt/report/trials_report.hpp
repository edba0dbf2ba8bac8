#pragma once
/// The report of `mrtt simulate --trials`: summary.md (mean ± std of each figure per setting) and
/// trials.svg (each setting's per-trial err_T, sorted), written beside the store's files.

#include <filesystem>
#include <string>
#include <vector>

#include "mrtt/format/trials_store.hpp"

namespace mrtt {

/// The summary: per setting, mean ± sample std over the trials of each figure of trials.csv.
std::string trials_summary_markdown(const StoredTrials& trials);

/// Each setting's per-trial err_T (mean over steps) in increasing order against its quantile:
/// the distribution over seeds, at most 200 points per setting.
std::string trials_chart_svg(const StoredTrials& trials);

/// The files `mrtt simulate --trials` and `mrtt simulate-merge` write: trials.csv, summary.md,
/// trials.svg, trials.json.
std::vector<std::string> trials_report_files();

/// Writes trials_report_files into `dir` (created if missing). Refuses (IoError,
/// std::errc::file_exists) before writing anything when one exists, unless `overwrite`.
void write_trials(const std::filesystem::path& dir, const StoredTrials& trials, bool overwrite);

}  // namespace mrtt
