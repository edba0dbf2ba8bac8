#include "mrtt/format/trials_store.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "format/input_file.hpp"
#include "format/json_reader.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"
#include "shortest_number.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;
using Reader = detail::JsonTree::Reader;

/// trials.json without its scenario: what two shards of one run share, their shard aside.
ordered_json options_json(const TrialsOptions& o) {
  ordered_json settings = ordered_json::array();
  for (const TrialSetting& s : o.settings) {
    ordered_json setting = ordered_json::object();
    if (s.algorithm) setting["algorithm"] = to_string(*s.algorithm);
    if (s.association) setting["association"] = association_name(*s.association);
    settings.push_back(std::move(setting));
  }
  return {{"seed", o.seed}, {"trials", o.trials}, {"settings", std::move(settings)}, {"shard", {o.shard.index, o.shard.count}}};
}

TrialsOptions read_options(const Reader& root) {
  root.mapping({"scenario", "seed", "trials", "settings", "shard"});
  if (!root.required("scenario").is_mapping()) root["scenario"].fail("expected an object (a scenario)");
  TrialsOptions o;
  o.seed = root.required("seed").integer<std::uint64_t>();
  o.trials = root.required("trials").integer<int>();
  const Reader settings = root.required("settings");
  o.settings.clear();
  for (std::size_t k = 0, n = settings.list(); k < n; ++k) {
    const Reader setting = settings[k];
    setting.mapping({"algorithm", "association"});
    TrialSetting s;
    if (setting.has("algorithm"))
      s.algorithm = setting["algorithm"].choice(parse_algorithm, "algorithm", "an algorithm's name, e.g. greedy");
    if (setting.has("association"))
      s.association.emplace(setting["association"].choice(parse_scenario_association, "association", "known, gnn or jpda"));
    o.settings.push_back(s);
  }
  const Reader shard = root.required("shard");
  shard.list(2);
  o.shard = {shard[0].integer<int>(), shard[1].integer<int>()};
  validate(o);
  return o;
}

// trials.csv: one line per row, in kColumns' order. Values round-trip exactly.

[[noreturn]] void refuse(const std::string& problem) { throw InvalidInput({}, problem); }

/// The whole of `text` as a number, nothing before or after it; a double must be finite.
template <typename Number>
Number parsed(std::string_view text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || (std::is_floating_point_v<Number> && !std::isfinite(value)))
    refuse(std::string(std::is_integral_v<Number> ? "expected an integer" : "expected a finite number") + ", got \"" +
           std::string(text) + "\"");
  return value;
}

struct Column {
  std::string_view name;
  std::string (*write)(const TrialRow& row);
  /// Parses `text` into `row`; throws InvalidInput with the problem, which the caller locates.
  void (*read)(std::string_view text, TrialRow& row);
};

template <double TrialRow::*figure>
constexpr Column figure_column(std::string_view name) {
  return {name, [](const TrialRow& r) { return detail::shortest_number(r.*figure); },
          [](std::string_view text, TrialRow& r) { r.*figure = parsed<double>(text); }};
}

/// A figure that may be missing (NaN): an empty field.
template <double TrialRow::*figure>
constexpr Column optional_figure_column(std::string_view name) {
  return {name, [](const TrialRow& r) { return std::isnan(r.*figure) ? std::string() : detail::shortest_number(r.*figure); },
          [](std::string_view text, TrialRow& r) {
            r.*figure = text.empty() ? std::numeric_limits<double>::quiet_NaN() : parsed<double>(text);
          }};
}

template <int TrialRow::*count>
constexpr Column count_column(std::string_view name) {
  return {name, [](const TrialRow& r) { return std::to_string(r.*count); },
          [](std::string_view text, TrialRow& r) { r.*count = parsed<int>(text); }};
}

constexpr std::array kColumns{
    Column{"trial", [](const TrialRow& r) { return std::to_string(r.trial); },
           [](std::string_view text, TrialRow& r) { r.trial = parsed<int>(text); }},
    Column{"seed", [](const TrialRow& r) { return std::to_string(r.seed); },
           [](std::string_view text, TrialRow& r) { r.seed = parsed<std::uint64_t>(text); }},
    // Empty: the scenario's own algorithm.
    Column{"algorithm", [](const TrialRow& r) { return r.setting.algorithm ? std::string(to_string(*r.setting.algorithm)) : ""; },
           [](std::string_view text, TrialRow& r) {
             if (text.empty()) return;
             r.setting.algorithm = parse_algorithm(text);
             if (!r.setting.algorithm) refuse("unknown algorithm \"" + std::string(text) + "\"");
           }},
    // Empty: the scenario's own association.
    Column{"association",
           [](const TrialRow& r) { return r.setting.association ? std::string(association_name(*r.setting.association)) : ""; },
           [](std::string_view text, TrialRow& r) {
             if (text.empty()) return;
             r.setting.association = parse_scenario_association(text);
             if (!r.setting.association) refuse("unknown association \"" + std::string(text) + "\" (expected known, gnn or jpda)");
           }},
    figure_column<&TrialRow::mean_trace>("mean_trace"),
    figure_column<&TrialRow::final_trace>("final_trace"),
    figure_column<&TrialRow::mean_error>("mean_error"),
    figure_column<&TrialRow::final_error>("final_error"),
    figure_column<&TrialRow::mean_gospa>("mean_gospa"),
    count_column<&TrialRow::track_switches>("track_switches"),
    optional_figure_column<&TrialRow::mean_delay>("mean_delay"),
    count_column<&TrialRow::never_confirmed>("never_confirmed"),
};

std::string header() {
  std::string line;
  for (const Column& column : kColumns) line.append(line.empty() ? "" : ",").append(column.name);
  return line;
}

std::string trials_csv(const std::vector<TrialRow>& rows) {
  std::string csv = header() + "\n";
  for (const TrialRow& r : rows) {
    for (std::size_t k = 0; k < kColumns.size(); ++k) csv.append(k ? "," : "").append(kColumns[k].write(r));
    csv += '\n';
  }
  return csv;
}

std::vector<TrialRow> rows_from_csv(std::string_view text, const std::string& file) {
  const std::string_view first_line = text.substr(0, text.find('\n'));
  if (first_line != header()) throw InvalidInput(file + ":1", "not a trials.csv header (expected " + header() + ")");
  std::vector<TrialRow> rows;
  for (std::size_t line_start = first_line.size() + 1, number = 2; line_start < text.size(); ++number) {
    const std::size_t line_end = std::min(text.find('\n', line_start), text.size());
    const std::string_view line = text.substr(line_start, line_end - line_start);
    const std::string where = file + ":" + std::to_string(number);
    TrialRow row;
    std::size_t start = 0;
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      const std::size_t comma = k + 1 < kColumns.size() ? line.find(',', start) : line.size();
      if (comma == std::string_view::npos || (k + 1 == kColumns.size() && line.find(',', start) != std::string_view::npos))
        throw InvalidInput(where, "expected " + std::to_string(kColumns.size()) + " comma-separated fields");
      try {
        kColumns[k].read(line.substr(start, comma - start), row);
      } catch (const InvalidInput& e) {
        throw InvalidInput(where + ": " + std::string(kColumns[k].name), e.problem());
      }
      start = comma + 1;
    }
    rows.push_back(row);
    line_start = line_end + 1;
  }
  return rows;
}

/// The rows must be exactly those a run of the options writes: one per setting for every trial
/// of the shard, in order, with the trial's seed. A truncated or edited file would otherwise
/// merge into wrong means.
void require_complete_rows(const StoredTrials& t, const std::string& file) {
  const TrialsOptions& o = t.options;
  const std::size_t trials = shard_trial_count(o), per_trial = o.settings.size();
  if (t.rows.size() != trials * per_trial)
    throw InvalidInput(file, std::to_string(t.rows.size()) + " rows, but shard " + std::to_string(o.shard.index) + "/" +
                                 std::to_string(o.shard.count) + " of these trials has " + std::to_string(trials) +
                                 " trials of " + std::to_string(per_trial) + " settings");
  std::size_t r = 0;
  for (std::int64_t running = o.shard.index; running < o.trials; running += o.shard.count)  // 64 bits: count may be near INT_MAX
    for (const TrialSetting& setting : o.settings) {
      const auto trial = static_cast<int>(running);
      const TrialRow& got = t.rows[r];
      const std::uint64_t seed = o.seed + static_cast<std::uint64_t>(trial);
      if (got.trial != trial || got.seed != seed || !(got.setting == setting))
        throw InvalidInput(file + ":" + std::to_string(r + 2), "expected the row of trial " + std::to_string(trial) + " (seed " +
                                                                   std::to_string(seed) + "), " + setting_name(setting) + " here");
      ++r;
    }
}

}  // namespace

std::string setting_name(const TrialSetting& setting) {
  std::string name = setting.algorithm ? std::string(to_string(*setting.algorithm)) : "as given";
  if (setting.association) name += ", " + std::string(association_name(*setting.association));
  return name;
}

TrialsFiles trials_files(const StoredTrials& t) {
  ordered_json scenario;
  try {
    scenario = ordered_json::parse(t.scenario_json);
  } catch (const nlohmann::json::exception&) {
    throw InvalidInput("scenario_json", "not JSON (expected to_json of the trials' scenario)");
  }
  ordered_json root = {{"scenario", std::move(scenario)}};
  root.update(options_json(t.options));
  return {.options_json = root.dump(1) + "\n", .trials_csv = trials_csv(t.rows)};
}

void write_trials_store(const std::filesystem::path& dir, const StoredTrials& t, bool overwrite) {
  prepare_output_directory(dir, {"trials.csv", "trials.json"}, overwrite);
  const TrialsFiles files = trials_files(t);
  write_output_file(dir / "trials.csv", files.trials_csv, overwrite);
  write_output_file(dir / "trials.json", files.options_json, overwrite);
}

StoredTrials parse_trials(std::string_view options_json_text, const std::string& json_source, std::string_view trials_csv_text,
                          const std::string& csv_source) {
  StoredTrials t;
  t.options = detail::read_json(options_json_text, json_source, "", read_options);
  // Read once more keeping the keys' order: the scenario is compared and written back as it was.
  t.scenario_json = ordered_json::parse(options_json_text).at("scenario").dump(2);
  t.rows = rows_from_csv(trials_csv_text, csv_source);
  require_complete_rows(t, csv_source);
  return t;
}

StoredTrials read_trials(const std::filesystem::path& dir, const InputLimits& limits) {
  const detail::StoredFiles files = detail::read_stored_files(dir, "trials.json", "trials.csv", limits);
  return parse_trials(files.described_by_text, files.described_by.string(), files.rows_text, files.rows.string());
}

StoredTrials merge_trials(const std::vector<StoredTrials>& shards) {
  if (shards.empty()) throw InvalidInput("shards", "none given");
  const StoredTrials& first = shards.front();
  const int count = first.options.shard.count;
  const auto name = [count](int index) { return "shard " + std::to_string(index) + "/" + std::to_string(count); };
  TrialsOptions merged = first.options;
  merged.shard = {};
  std::set<int> seen;
  for (const StoredTrials& s : shards) {
    validate(s.options);
    if (s.options.shard.count != count)
      throw InvalidInput("shards", "of different splits: " + name(first.options.shard.index) + " and shard " +
                                       std::to_string(s.options.shard.index) + "/" + std::to_string(s.options.shard.count));
    if (!seen.insert(s.options.shard.index).second) throw InvalidInput("shards", name(s.options.shard.index) + " given twice");
    TrialsOptions o = s.options;
    o.shard = {};
    const std::string different = s.scenario_json != first.scenario_json ? "the scenario"
                                  : options_json(o) != options_json(merged) ? "the seed, trials or settings"
                                                                            : "";
    if (!different.empty())
      throw InvalidInput("shards", name(first.options.shard.index) + " and " + name(s.options.shard.index) +
                                       " are of different runs: " + different + " differ");
  }
  // The shards are distinct and in [0, count): the first index not seen is at most shards.size().
  for (int k = 0; k < count; ++k)
    if (!seen.contains(k)) throw InvalidInput("shards", name(k) + " is missing");
  StoredTrials result{first.scenario_json, merged, {}};
  for (const StoredTrials& s : shards) result.rows.insert(result.rows.end(), s.rows.begin(), s.rows.end());
  sort_trial_rows(result.rows, merged.settings);
  return result;
}

}  // namespace mrtt
