#pragma once
/// The store of `mrtt simulate --trials`: trials.csv (one row per trial and setting) and
/// trials.json (the scenario and the options), what a run or a shard of one leaves, and their
/// merge, the way comparison_store.hpp keeps `mrtt compare`'s.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/experiment/trials.hpp"
#include "mrtt/format/input_limits.hpp"

namespace mrtt {

/// Trials as stored: the scenario they ran, the options (without the execution settings, which
/// do not change a result) and the rows.
struct StoredTrials {
  /// to_json of the scenario as resolved with the first seed and no setting applied: it names
  /// the run, so that only shards of one run merge.
  std::string scenario_json;
  TrialsOptions options;
  std::vector<TrialRow> rows;
};

/// The text of the store's two files; every number round-trips exactly, so merged shards
/// reproduce a single run's files byte for byte.
struct TrialsFiles {
  std::string options_json;  ///< trials.json: scenario, seed, trials, settings, shard
  std::string trials_csv;    ///< trials.csv: trial, seed, algorithm, mean_trace, final_trace, mean_error, final_error
};
/// InvalidInput (`scenario_json`) when scenario_json is not JSON.
TrialsFiles trials_files(const StoredTrials& trials);

/// The setting's name in tables and legends: its algorithm, "as given" for none.
std::string setting_name(const TrialSetting& setting);

/// Writes trials.csv and trials.json into `dir` (created if missing). Refuses (IoError,
/// std::errc::file_exists) to replace an existing file unless `overwrite`; each file appears
/// complete or not at all, trials.json last.
void write_trials_store(const std::filesystem::path& dir, const StoredTrials& trials, bool overwrite);

/// Reads what write_trials_store wrote. A shard directory is user input: InvalidInput names the
/// file and the field or line, for a field of the wrong type, options that run_trials would
/// refuse, or rows other than exactly those of the shard's trials, in order; LimitExceeded
/// (Limit::input_bytes) for a file above limits.max_file_bytes; IoError for a directory or
/// file that is missing or cannot be read.
StoredTrials read_trials(const std::filesystem::path& dir, const InputLimits& limits = {});

/// read_trials on the files' text; `json_source` and `csv_source` name them in errors.
StoredTrials parse_trials(std::string_view options_json, const std::string& json_source, std::string_view trials_csv,
                          const std::string& csv_source);

/// Combines the shards of one run into what a single run writes. Throws InvalidInput when
/// their options are invalid or belong to different runs, or a shard is missing or given twice.
StoredTrials merge_trials(const std::vector<StoredTrials>& shards);

}  // namespace mrtt
