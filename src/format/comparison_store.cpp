#include "mrtt/format/comparison_store.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "format/input_file.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;

constexpr std::string_view kRowColumns = "targets,trial,algorithm,value,seconds,status,";
/// When decentralized algorithms ran: their radio and its accounting before the note (empty for
/// the other algorithms' rows; comm_range inf: all-to-all, hops empty: unlimited).
constexpr std::string_view kRadioColumns =
    "comm_range,drop_probability,hops,rounds,diameter,broadcasts,deliveries,bytes,evaluations_max,evaluations_total,"
    "duplicated,undecided,";
constexpr int kRadioFields = 12;
/// When α was swept: the row's α and its plan's worst case (the robots removed, space-separated;
/// the last three empty when the algorithm gave no plan). value is then the value with no failure.
constexpr std::string_view kAttackColumns = "attacks,robust_value,attack_exact,attack,";
constexpr int kAttackFields = 4;

std::string results_header(bool with_radio, bool with_attacks) {
  return std::string(kRowColumns) + (with_radio ? std::string(kRadioColumns) : "") +
         (with_attacks ? std::string(kAttackColumns) : "") + "note";
}
/// ComparisonRow::status
constexpr std::array<std::string_view, 5> kStatuses = {"ok", "optimal", "time-limit", "bound", "skipped"};

/// One number through printf, independent of any stream's locale.
std::string printed(const char* format, double value) {
  char text[512];  // "%.6f" of the largest double
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::vector<std::string> algorithm_names(const std::vector<Algorithm>& algorithms) {
  std::vector<std::string> names;
  for (Algorithm a : algorithms) names.emplace_back(to_string(a));
  return names;
}

bool has_radio(const CompareOptions& o) { return std::any_of(o.algorithms.begin(), o.algorithms.end(), is_decentralized); }

ordered_json options_json(const CompareOptions& o) {
  std::vector<std::string> sensors;
  for (SensorKind s : o.sensors) sensors.emplace_back(to_string(s));
  ordered_json j = {{"team_size", o.team_size},
                    {"target_counts", o.target_counts},
                    {"trials", o.trials},
                    {"algorithms", algorithm_names(o.algorithms)},
                    {"sensors", sensors},
                    {"seed", o.seed},
                    {"max_combinations", o.max_combinations},
                    {"time_limit_seconds", o.execution.time_limit_seconds ? ordered_json(*o.execution.time_limit_seconds) : ordered_json()},
                    {"shard", {o.shard.index, o.shard.count}}};
  // Only comparisons with a radio, spare robots or failures have these, so the others' files stay as they were.
  if (has_radio(o)) {
    ordered_json ranges = ordered_json::array(), hops = ordered_json::array();
    for (double r : o.comm_ranges) ranges.push_back(std::isfinite(r) ? ordered_json(r) : ordered_json());
    for (const std::optional<int>& h : o.hop_limits) hops.push_back(h ? ordered_json(*h) : ordered_json());
    j["comm_ranges"] = std::move(ranges);
    j["drop_probabilities"] = o.drop_probabilities;
    j["hop_limits"] = std::move(hops);
  }
  if (o.spare_robots != 0) j["spare_robots"] = o.spare_robots;
  if (o.execution.max_evaluations != ExecutionSettings{}.max_evaluations) j["max_evaluations"] = o.execution.max_evaluations;
  if (!o.attacks.empty()) {
    j["attacks"] = o.attacks;
    j["max_removal_sets"] = o.max_removal_sets;
  }
  if (!o.max_robots.empty()) {
    ordered_json limits = ordered_json::object();
    for (const auto& [algorithm, limit] : o.max_robots) limits[std::string(to_string(algorithm))] = limit;
    j["max_robots"] = std::move(limits);
  }
  return j;
}

/// The first field of comparison.json whose value differs, with both ("attacks: [1] against
/// [2]", "attacks: [1] against none" for a field only `a` has); empty when they are the same.
std::string first_difference(const ordered_json& a, const ordered_json& b) {
  for (const auto& [key, value] : a.items())
    if (const auto other = b.find(key); other == b.end() || *other != value)
      return key + ": " + value.dump() + " against " + (other == b.end() ? "none" : other->dump());
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key + ": none against " + value.dump();
  return {};
}

/// The fields of comparison.json, each checked for its type; errors read "<file>: <field>: <problem>".
class OptionsReader {
 public:
  OptionsReader(const ordered_json& root, const std::string& file) : root_(root), file_(file) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw InvalidInput(file_ + ": " + field, problem);
  }

  const ordered_json& at(const char* key) const {
    const auto it = root_.find(key);
    if (it == root_.end()) fail(key, "missing");
    return *it;
  }

  int integer(const ordered_json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, "expected an integer, got " + value.dump());
    if (value.is_number_unsigned() ? value.get<std::uint64_t>() > std::uint64_t{INT_MAX}
                                   : value.get<std::int64_t>() < INT_MIN || value.get<std::int64_t>() > INT_MAX)
      fail(field, "integer out of range: " + value.dump());
    return static_cast<int>(value.get<std::int64_t>());
  }

  double number(const ordered_json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "expected a number, got " + value.dump());
    return value.get<double>();
  }

  const ordered_json& list(const char* key, std::optional<std::size_t> size = {}) const {
    const ordered_json& value = at(key);
    if (!value.is_array()) fail(key, "expected a list, got " + value.dump());
    if (size && value.size() != *size)
      fail(key, "expected " + std::to_string(*size) + " entries, got " + std::to_string(value.size()));
    return value;
  }

  /// Names parsed by `parse` (parse_algorithm, parse_sensor_kind), each at most once.
  template <typename Parse>
  auto names(const char* key, Parse parse, const char* what) const {
    std::vector<std::decay_t<decltype(*parse(std::string_view{}))>> parsed;
    const ordered_json& entries = list(key);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const std::string field = std::string(key) + "[" + std::to_string(k) + "]";
      if (!entries[k].is_string()) fail(field, "expected a string, got " + entries[k].dump());
      const auto value = parse(entries[k].get<std::string>());
      if (!value) fail(field, std::string("unknown ") + what + " " + entries[k].dump());
      if (std::find(parsed.begin(), parsed.end(), *value) != parsed.end()) fail(field, entries[k].dump() + " given twice");
      parsed.push_back(*value);
    }
    return parsed;
  }

 private:
  const ordered_json& root_;
  const std::string& file_;
};

CompareOptions options_from_json(const ordered_json& root, const std::string& file) {
  if (!root.is_object()) throw InvalidInput(file, "expected a JSON object");
  const OptionsReader read(root, file);
  for (const auto& [key, value] : root.items())
    if (!options_json(CompareOptions{}).contains(key) && key != "comm_ranges" && key != "drop_probabilities" &&
        key != "hop_limits" && key != "max_robots" && key != "spare_robots" && key != "attacks" &&
        key != "max_evaluations" &&
        key != "max_removal_sets")
      read.fail(key, "unknown field");
  CompareOptions o;
  o.team_size = read.integer(read.at("team_size"), "team_size");
  o.target_counts.clear();
  const ordered_json& counts = read.list("target_counts");
  for (std::size_t k = 0; k < counts.size(); ++k)
    o.target_counts.push_back(read.integer(counts[k], "target_counts[" + std::to_string(k) + "]"));
  o.trials = read.integer(read.at("trials"), "trials");
  o.algorithms = read.names("algorithms", parse_algorithm, "algorithm");
  o.sensors = read.names("sensors", parse_sensor_kind, "sensor");
  if (!read.at("seed").is_number_unsigned()) read.fail("seed", "expected an integer >= 0, got " + read.at("seed").dump());
  o.seed = read.at("seed").get<std::uint64_t>();
  o.max_combinations = read.number(read.at("max_combinations"), "max_combinations");  // checked by validate() below
  if (const ordered_json& limit = read.at("time_limit_seconds"); !limit.is_null())
    o.execution.time_limit_seconds = read.number(limit, "time_limit_seconds");
  const ordered_json& shard = read.list("shard", 2);
  o.shard = {read.integer(shard[0], "shard[0]"), read.integer(shard[1], "shard[1]")};
  // null: an unlimited comm range or hop limit.
  if (root.contains("comm_ranges")) {
    o.comm_ranges.clear();
    const ordered_json& ranges = read.list("comm_ranges");
    for (std::size_t k = 0; k < ranges.size(); ++k)
      o.comm_ranges.push_back(ranges[k].is_null() ? std::numeric_limits<double>::infinity()
                                                  : read.number(ranges[k], "comm_ranges[" + std::to_string(k) + "]"));
  }
  if (root.contains("drop_probabilities")) {
    o.drop_probabilities.clear();
    const ordered_json& drops = read.list("drop_probabilities");
    for (std::size_t k = 0; k < drops.size(); ++k)
      o.drop_probabilities.push_back(read.number(drops[k], "drop_probabilities[" + std::to_string(k) + "]"));
  }
  if (root.contains("hop_limits")) {
    o.hop_limits.clear();
    const ordered_json& hops = read.list("hop_limits");
    for (std::size_t k = 0; k < hops.size(); ++k)
      o.hop_limits.push_back(hops[k].is_null() ? std::nullopt
                                               : std::optional(read.integer(hops[k], "hop_limits[" + std::to_string(k) + "]")));
  }
  if (root.contains("spare_robots")) o.spare_robots = read.integer(read.at("spare_robots"), "spare_robots");
  if (root.contains("max_evaluations")) o.execution.max_evaluations = read.number(read.at("max_evaluations"), "max_evaluations");
  if (root.contains("attacks")) {
    const ordered_json& attacks = read.list("attacks");
    for (std::size_t k = 0; k < attacks.size(); ++k)
      o.attacks.push_back(read.integer(attacks[k], "attacks[" + std::to_string(k) + "]"));
  }
  // Shards written before max_removal_sets existed bounded the exact attack by max_combinations.
  if (root.contains("max_removal_sets")) o.max_removal_sets = read.number(read.at("max_removal_sets"), "max_removal_sets");
  else if (!o.attacks.empty()) o.max_removal_sets = o.max_combinations;
  if (root.contains("max_robots")) {
    const ordered_json& limits = read.at("max_robots");
    if (!limits.is_object()) read.fail("max_robots", "expected an object of algorithm: robots, got " + limits.dump());
    for (const auto& [name, limit] : limits.items()) {
      const auto algorithm = parse_algorithm(name);
      if (!algorithm) read.fail("max_robots." + name, "unknown algorithm");
      o.max_robots[*algorithm] = read.integer(limit, "max_robots." + name);
    }
  }
  try {
    validate(o);
  } catch (const InvalidInput& e) {
    read.fail(e.where(), e.problem());
  }
  return o;
}

/// Values round-trip exactly, so merged shards reproduce a single run's files.
std::string results_csv(const std::vector<ComparisonRow>& rows) {
  const bool with_radio = std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.radio.has_value(); });
  const bool with_attacks = std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.attacks.has_value(); });
  std::string csv = results_header(with_radio, with_attacks) + "\n";
  for (const ComparisonRow& r : rows) {
    std::string note = r.note;
    std::replace(note.begin(), note.end(), '"', '\'');
    csv += std::to_string(r.targets) + "," + std::to_string(r.trial) + "," + std::string(to_string(r.algorithm)) + "," +
           printed("%.17g", r.value) + "," + printed("%.6f", r.seconds) + "," + r.status + ",";
    if (r.radio) {
      const ComparisonRow::Radio& n = *r.radio;
      const RadioSetting& s = n.setting;
      csv += (std::isfinite(s.comm_range) ? printed("%.17g", s.comm_range) : "inf") + "," +
             printed("%.17g", s.drop_probability) + "," + (s.hops ? std::to_string(*s.hops) : "") + ",";
      for (const std::int64_t count : {std::int64_t{n.rounds}, std::int64_t{n.diameter}, n.broadcasts, n.deliveries, n.bytes,
                                       n.evaluations_max, n.evaluations_total, std::int64_t{n.duplicated},
                                       std::int64_t{n.undecided}})
        csv += std::to_string(count) + ",";
    } else if (with_radio) {
      csv += std::string(kRadioFields, ',');
    }
    if (with_attacks) {
      csv += (r.attacks ? std::to_string(*r.attacks) : "") + ",";
      if (r.robustness) {
        std::string removed;
        for (int robot : r.robustness->attack) removed.append(removed.empty() ? "" : " ").append(std::to_string(robot));
        csv += printed("%.17g", r.robustness->robust_value) + "," + (r.robustness->attack_exact ? "true" : "false") + "," +
               removed + ",";
      } else {
        csv += ",,,";
      }
    }
    csv += "\"" + note + "\"\n";
  }
  return csv;
}


/// The whole of `text` as a number, nothing before or after it.
template <typename Number>
std::optional<Number> parse_number(std::string_view text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

/// A row's radio columns (kRadioFields of them), all empty for a centralized algorithm.
std::optional<ComparisonRow::Radio> radio_from_csv(const std::vector<std::string_view>& fields, const std::string& where) {
  if (std::all_of(fields.begin(), fields.end(), [](std::string_view f) { return f.empty(); })) return std::nullopt;
  ComparisonRow::Radio radio;
  RadioSetting& s = radio.setting;
  const auto number = [&](std::string_view text, const char* name) {
    const auto value = parse_number<double>(text);
    if (!value) throw InvalidInput(where, std::string(name) + " must be a number, got \"" + std::string(text) + "\"");
    return *value;
  };
  s.comm_range = fields[0] == "inf" ? std::numeric_limits<double>::infinity() : number(fields[0], "comm_range");
  s.drop_probability = number(fields[1], "drop_probability");
  if (!fields[2].empty()) {
    s.hops = parse_number<int>(fields[2]);
    if (!s.hops) throw InvalidInput(where, "hops must be an integer or empty (unlimited)");
  }
  std::array<std::int64_t, 9> counts{};
  for (std::size_t k = 0; k < counts.size(); ++k) {
    const auto value = parse_number<std::int64_t>(fields[3 + k]);
    if (!value) throw InvalidInput(where, "the radio's counts (rounds .. undecided) must be integers");
    counts[k] = *value;
  }
  radio.rounds = static_cast<int>(counts[0]);
  radio.diameter = static_cast<int>(counts[1]);
  radio.broadcasts = counts[2];
  radio.deliveries = counts[3];
  radio.bytes = counts[4];
  radio.evaluations_max = counts[5];
  radio.evaluations_total = counts[6];
  radio.duplicated = static_cast<int>(counts[7]);
  radio.undecided = static_cast<int>(counts[8]);
  return radio;
}

/// A row's α and worst case (kAttackFields columns) into `row`, whose value is the one with no failure.
void attack_from_csv(const std::vector<std::string_view>& fields, const std::string& where, ComparisonRow& row) {
  if (!fields[0].empty()) {
    row.attacks = parse_number<int>(fields[0]);
    if (!row.attacks || *row.attacks < 0) throw InvalidInput(where, "attacks must be an integer >= 0 or empty");
  }
  if (fields[1].empty() && fields[2].empty() && fields[3].empty()) return;
  const auto robust = parse_number<double>(fields[1]);
  if (!row.attacks || !robust || !std::isfinite(*robust) || (fields[2] != "true" && fields[2] != "false"))
    throw InvalidInput(where, "a worst case needs attacks, a finite robust_value and attack_exact true or false");
  Robustness r{.attacks = *row.attacks, .robust_value = *robust, .attack_exact = fields[2] == "true", .value_no_failure = row.value};
  for (std::size_t start = 0; start < fields[3].size();) {
    const std::size_t space = std::min(fields[3].find(' ', start), fields[3].size());
    const auto robot = parse_number<int>(fields[3].substr(start, space - start));
    if (!robot || *robot < 0) throw InvalidInput(where, "attack must list robot indices separated by spaces");
    r.attack.push_back(*robot);
    start = space + 1;
  }
  row.robustness = std::move(r);
}

std::vector<ComparisonRow> rows_from_csv(std::string_view text, const std::string& file) {
  std::vector<ComparisonRow> rows;
  std::size_t line_start = 0;
  const std::string_view header = text.substr(0, text.find('\n'));
  bool known_header = false, with_radio = false, with_attacks = false;
  for (const bool radio : {false, true})
    for (const bool attacks : {false, true})
      if (header == results_header(radio, attacks)) {
        known_header = true;
        with_radio = radio;
        with_attacks = attacks;
      }
  const int fields_before_note = 6 + (with_radio ? kRadioFields : 0) + (with_attacks ? kAttackFields : 0);
  for (int number = 1; line_start < text.size(); ++number) {
    const std::size_t line_end = std::min(text.find('\n', line_start), text.size());
    const std::string_view line = text.substr(line_start, line_end - line_start);
    line_start = line_end + 1;
    const std::string where = file + ":" + std::to_string(number);
    if (number == 1) {
      if (!known_header) throw InvalidInput(where, "not a results.csv header");
      continue;
    }
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (int k = 0; k < fields_before_note; ++k) {
      const std::size_t comma = line.find(',', start);
      if (comma == std::string_view::npos)
        throw InvalidInput(where, "expected " + std::to_string(fields_before_note + 1) + " comma-separated fields");
      fields.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    const std::string_view note = line.substr(start);
    if (note.size() < 2 || note.front() != '"' || note.back() != '"') throw InvalidInput(where, "note is not quoted");
    const auto targets = parse_number<int>(fields[0]), trial = parse_number<int>(fields[1]);
    const auto value = parse_number<double>(fields[3]), seconds = parse_number<double>(fields[4]);
    if (!targets || !trial) throw InvalidInput(where, "targets and trial must be integers");
    if (!value || !std::isfinite(*value) || !seconds || !std::isfinite(*seconds))
      throw InvalidInput(where, "value and seconds must be finite numbers");
    if (*seconds < 0.0) throw InvalidInput(where, "seconds must be >= 0");
    const auto algorithm = parse_algorithm(fields[2]);
    if (!algorithm) throw InvalidInput(where, "unknown algorithm \"" + std::string(fields[2]) + "\"");
    if (std::find(kStatuses.begin(), kStatuses.end(), fields[5]) == kStatuses.end())
      throw InvalidInput(where, "unknown status \"" + std::string(fields[5]) + "\"");
    std::optional<ComparisonRow::Radio> radio;
    if (with_radio) radio = radio_from_csv({fields.begin() + 6, fields.begin() + 6 + kRadioFields}, where);
    rows.push_back({*targets, *trial, *algorithm, *value, *seconds, std::string(fields[5]),
                    std::string(note.substr(1, note.size() - 2)), radio});
    if (with_attacks) attack_from_csv({fields.end() - kAttackFields, fields.end()}, where, rows.back());
  }
  if (rows.empty() && !known_header)
    throw InvalidInput(file + ":1", "not a results.csv header");
  return rows;
}

/// The rows must be exactly those a run of the options writes: one per algorithm for every trial
/// of the shard, in order. A truncated or edited file would otherwise merge into wrong means.
void require_complete_rows(const StoredComparison& c, const std::string& file) {
  const CompareOptions& o = c.options;
  const auto total = static_cast<std::uint64_t>(o.target_counts.size()) * static_cast<std::uint64_t>(o.trials);
  const auto index = static_cast<std::uint64_t>(o.shard.index), count = static_cast<std::uint64_t>(o.shard.count);
  const std::uint64_t trials = total > index ? (total - 1 - index) / count + 1 : 0;
  const std::size_t per_trial = comparison_rows_per_trial(o);
  if (c.rows.size() != trials * per_trial)
    throw InvalidInput(file, std::to_string(c.rows.size()) + " rows, but shard " + std::to_string(o.shard.index) + "/" +
                                 std::to_string(o.shard.count) + " of this comparison has " + std::to_string(trials) +
                                 " trials of " + std::to_string(per_trial) +
                                 (has_radio(o) || !o.attacks.empty()
                                      ? " rows (the decentralized algorithms' once per radio setting, each once per α)"
                                      : " algorithms"));
  // The shard's trials are the running indices (over M, then trial) that are ≡ index (mod count).
  std::vector<ComparisonRow> expected;
  const auto per_m = static_cast<std::uint64_t>(o.trials);
  for (std::uint64_t running = index; running < total; running += count)
    for (const Algorithm a : o.algorithms)
      for (const RowSetting& setting : row_settings(o, a)) {
        expected.push_back({o.target_counts[running / per_m], static_cast<int>(running % per_m), a, 0.0, 0.0, {}, {}});
        if (setting.radio) expected.back().radio = ComparisonRow::Radio{.setting = *setting.radio};
        expected.back().attacks = setting.attacks;
      }
  sort_comparison_rows(expected, o.algorithms);
  for (std::size_t r = 0; r < expected.size(); ++r) {
    const ComparisonRow &want = expected[r], &got = c.rows[r];
    if (want.targets != got.targets || want.trial != got.trial || want.algorithm != got.algorithm ||
        !(want.setting() == got.setting()))
      throw InvalidInput(file + ":" + std::to_string(r + 2),
                         "expected the row of M = " + std::to_string(want.targets) + ", trial " + std::to_string(want.trial) +
                             ", " + std::string(to_string(want.algorithm)) + (want.radio ? " (its radio setting)" : "") +
                             (want.attacks ? ", α = " + std::to_string(*want.attacks) : std::string()) + " here");
  }
}

}  // namespace

std::string comparison_options_json(const CompareOptions& options) { return options_json(options).dump(1) + "\n"; }

std::string comparison_results_csv(const std::vector<ComparisonRow>& rows) { return results_csv(rows); }

void write_comparison_store(const std::filesystem::path& dir, const StoredComparison& c, bool overwrite) {
  prepare_output_directory(dir, {"results.csv", "comparison.json"}, overwrite);
  write_output_file(dir / "results.csv", results_csv(c.rows), overwrite);
  write_output_file(dir / "comparison.json", comparison_options_json(c.options), overwrite);
}

StoredComparison parse_comparison(std::string_view options_json_text, const std::string& json_source,
                                  std::string_view results_csv_text, const std::string& csv_source) {
  detail::check_json_nesting(options_json_text, json_source);
  ordered_json root;
  try {
    root = ordered_json::parse(options_json_text);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(json_source, std::string("invalid JSON: ") + e.what());
  }
  StoredComparison c{options_from_json(root, json_source), rows_from_csv(results_csv_text, csv_source)};
  require_complete_rows(c, csv_source);
  return c;
}

StoredComparison read_comparison(const std::filesystem::path& dir, const InputLimits& limits) {
  if (!std::filesystem::exists(dir))
    throw IoError(dir.string(), "no such directory", std::make_error_code(std::errc::no_such_file_or_directory));
  if (!std::filesystem::is_directory(dir))
    throw IoError(dir.string(), "not a directory", std::make_error_code(std::errc::not_a_directory));
  const std::filesystem::path options = dir / "comparison.json", results = dir / "results.csv";
  const std::string options_text = detail::read_input_file(options, limits);  // first: it says what the directory is
  return parse_comparison(options_text, options.string(), detail::read_input_file(results, limits), results.string());
}

StoredComparison merge_comparisons(const std::vector<StoredComparison>& shards) {
  if (shards.empty()) throw InvalidInput("shards", "none given");
  CompareOptions merged = shards.front().options;
  merged.shard = {};
  const int count = shards.front().options.shard.count;
  const auto name = [count](int index) { return "shard " + std::to_string(index) + "/" + std::to_string(count); };
  std::set<int> seen;
  for (const StoredComparison& s : shards) {
    validate(s.options);
    CompareOptions o = s.options;
    if (o.shard.count != count)
      throw InvalidInput("shards", "of different splits: " + name(shards.front().options.shard.index) + " and shard " +
                                       std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count));
    if (!seen.insert(o.shard.index).second) throw InvalidInput("shards", name(o.shard.index) + " given twice");
    o.shard = {};
    if (const std::string difference = first_difference(options_json(merged), options_json(o)); !difference.empty())
      throw InvalidInput("shards", name(shards.front().options.shard.index) + " and " + name(s.options.shard.index) +
                                       " are of different comparisons: " + difference);
  }
  // The shards are distinct and in [0, count): the first index not seen is at most shards.size().
  for (int k = 0; k < count; ++k)
    if (!seen.contains(k)) throw InvalidInput("shards", name(k) + " is missing");
  StoredComparison result{merged, {}};
  for (const StoredComparison& s : shards) result.rows.insert(result.rows.end(), s.rows.begin(), s.rows.end());
  sort_comparison_rows(result.rows, merged.algorithms);
  return result;
}

}  // namespace mrtt
