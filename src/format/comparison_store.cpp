#include "mrtt/format/comparison_store.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "enum_names.hpp"
#include "format/input_file.hpp"
#include "format/json_reader.hpp"
#include "format/model_reader.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;
using detail::JsonTree;
using Reader = JsonTree::Reader;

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

/// A count limit: unlimited (infinite) is written null, as JSON has no infinity.
ordered_json limit_json(double limit) { return std::isfinite(limit) ? ordered_json(limit) : ordered_json(); }

ordered_json options_json(const CompareOptions& o) {
  std::vector<std::string> sensors;
  for (SensorKind s : o.sensors) sensors.emplace_back(to_string(s));
  ordered_json j = {{"team_size", o.team_size},
                    {"target_counts", o.target_counts},
                    {"trials", o.trials},
                    {"algorithms", algorithm_names(o.algorithms)},
                    {"sensors", sensors},
                    {"seed", o.seed},
                    {"max_combinations", limit_json(o.max_combinations)},
                    {"time_limit_seconds", o.execution.time_limit_seconds ? ordered_json(*o.execution.time_limit_seconds) : ordered_json()},
                    {"shard", {o.shard.index, o.shard.count}}};
  // Only comparisons with a radio, spare robots or failures have these, so the others' files stay as they were.
  if (sweeps_radio(o)) {
    ordered_json ranges = ordered_json::array(), hops = ordered_json::array();
    for (double r : o.comm_ranges) ranges.push_back(std::isfinite(r) ? ordered_json(r) : ordered_json());
    for (const std::optional<int>& h : o.hop_limits) hops.push_back(h ? ordered_json(*h) : ordered_json());
    j["comm_ranges"] = std::move(ranges);
    j["drop_probabilities"] = o.drop_probabilities;
    j["hop_limits"] = std::move(hops);
  }
  if (o.spare_robots != 0) j["spare_robots"] = o.spare_robots;
  if (o.execution.max_evaluations != ExecutionSettings{}.max_evaluations) j["max_evaluations"] = limit_json(o.execution.max_evaluations);
  if (!o.attacks.empty()) {
    j["attacks"] = o.attacks;
    j["max_removal_sets"] = limit_json(o.max_removal_sets);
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

/// Every element of the list `field`, read by `read`.
template <typename Read>
auto list_of(const Reader& field, Read read) {
  std::vector<decltype(read(field))> values;
  for (std::size_t k = 0, n = field.list(); k < n; ++k) values.push_back(read(field[k]));
  return values;
}

int integer(const Reader& field) { return field.integer<int>(); }
double number(const Reader& field) { return field.number(); }

std::string joined_names(std::span<const Algorithm> algorithms) {
  std::string names;
  for (Algorithm a : algorithms) names.append(names.empty() ? "" : ", ").append(to_string(a));
  return names;
}

/// A list of names read by `read_one`, each at most once.
template <typename ReadOne>
auto distinct_names(const Reader& field, ReadOne read_one) {
  const auto values = list_of(field, read_one);
  for (std::size_t k = 0; k < values.size(); ++k) {
    const auto before = values.begin() + static_cast<std::ptrdiff_t>(k);
    if (std::find(values.begin(), before, values[k]) != before) field[k].fail("\"" + field[k].string() + "\" given twice");
  }
  return values;
}

Algorithm read_algorithm(const Reader& field) {
  static const std::string names = joined_names(all_algorithms());
  return field.choice(parse_algorithm, "algorithm", names);
}

/// limit_json's value: null is unlimited.
double read_limit(const Reader& field) {
  return field.node()->is_null() ? std::numeric_limits<double>::infinity() : field.number();
}

CompareOptions read_options(const Reader& root) {
  root.mapping({"team_size", "target_counts", "trials", "algorithms", "sensors", "seed", "max_combinations",
                "time_limit_seconds", "shard", "comm_ranges", "drop_probabilities", "hop_limits", "spare_robots",
                "max_evaluations", "attacks", "max_removal_sets", "max_robots"});
  CompareOptions o;
  o.team_size = root.required("team_size").integer<int>();
  o.target_counts = list_of(root.required("target_counts"), integer);
  o.trials = root.required("trials").integer<int>();
  o.algorithms = distinct_names(root.required("algorithms"), read_algorithm);
  o.sensors = distinct_names(root.required("sensors"), [](const Reader& field) {
    return field.choice(parse_sensor_kind, "sensor", detail::sensor_names);
  });
  o.seed = root.required("seed").integer<std::uint64_t>();
  o.max_combinations = read_limit(root.required("max_combinations"));  // checked by validate() below
  if (const Reader limit = root.required("time_limit_seconds"); !limit.node()->is_null()) o.execution.time_limit_seconds = limit.number();
  const Reader shard = root.required("shard");
  shard.list(2);
  o.shard = {shard[0].integer<int>(), shard[1].integer<int>()};
  // null: an unlimited comm range or hop limit.
  if (root.has("comm_ranges"))
    o.comm_ranges = list_of(root["comm_ranges"], [](const Reader& field) {
      return field.node()->is_null() ? std::numeric_limits<double>::infinity() : field.number();
    });
  if (root.has("drop_probabilities")) o.drop_probabilities = list_of(root["drop_probabilities"], number);
  if (root.has("hop_limits"))
    o.hop_limits = list_of(root["hop_limits"], [](const Reader& field) {
      return field.node()->is_null() ? std::nullopt : std::optional(field.integer<int>());
    });
  if (root.has("spare_robots")) o.spare_robots = root["spare_robots"].integer<int>();
  if (root.has("max_evaluations")) o.execution.max_evaluations = read_limit(root["max_evaluations"]);
  if (root.has("attacks")) o.attacks = list_of(root["attacks"], integer);
  // Shards written before max_removal_sets existed bounded the exact attack by max_combinations.
  if (root.has("max_removal_sets")) o.max_removal_sets = read_limit(root["max_removal_sets"]);
  else if (!o.attacks.empty()) o.max_removal_sets = o.max_combinations;
  if (root.has("max_robots")) {
    const Reader limits = root["max_robots"];
    if (!limits.is_mapping()) limits.fail("expected an object of algorithm: robots");
    for (const auto& [name, limit] : limits.node()->items()) {
      const auto algorithm = parse_algorithm(name);
      if (!algorithm) limits[name].fail("unknown algorithm");
      o.max_robots[*algorithm] = limits[name].integer<int>();
    }
  }
  validate(o);
  return o;
}

// results.csv: one line per row, its columns those of kColumns whose part is in the file; the
// note last, quoted, since it may hold commas. Values round-trip exactly, so merged shards
// reproduce a single run's files.

/// Which part of a row a column holds; a row without the part leaves its columns empty. The
/// radio's columns are in a file when some row has a radio, the α's and the worst case's when
/// some row has an α.
enum class Part { row, radio, attacks, worst_case };

struct Column {
  std::string_view name;
  Part part;
  std::string (*write)(const ComparisonRow& row);  ///< called when the row has the part
  /// Parses `text` into `row` when the row has the part (some of its columns are not empty);
  /// throws InvalidInput with the problem, which the caller locates.
  void (*read)(std::string_view text, ComparisonRow& row);
};

[[noreturn]] void refuse(const std::string& problem) { throw InvalidInput({}, problem); }

/// The whole of `text` as a number, nothing before or after it.
template <typename Number>
Number parsed(std::string_view text) {
  Number value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size() || (std::is_floating_point_v<Number> && !std::isfinite(value)))
    refuse(std::string(std::is_integral_v<Number> ? "expected an integer" : "expected a finite number") + ", got \"" +
           std::string(text) + "\"");
  return value;
}

std::string number_text(double value) { return printed("%.17g", value); }

/// ComparisonRow::status as the status column spells it.
constexpr detail::EnumNames<std::optional<AssignmentStatus>, 5> status_names{{
    {AssignmentStatus::feasible, "ok"},
    {AssignmentStatus::proven_optimal, "optimal"},
    {AssignmentStatus::time_limited, "time-limit"},
    {AssignmentStatus::upper_bound, "bound"},
    {std::nullopt, "skipped"},
}};

/// A column of one of the radio's counts, written as 0 (diameter -1) when the algorithm did not run.
template <auto count>
constexpr Column network_column(std::string_view name) {
  return {name, Part::radio, [](const ComparisonRow& r) { return std::to_string(r.network.value_or(NetworkCost{}).*count); },
          [](std::string_view text, ComparisonRow& r) {
            NetworkCost& network = r.network ? *r.network : r.network.emplace();
            network.*count = parsed<std::remove_reference_t<decltype(network.*count)>>(text);
          }};
}
template <auto count>
constexpr Column robots_column(std::string_view name) {
  return {name, Part::radio, [](const ComparisonRow& r) { return std::to_string(r.*count); },
          [](std::string_view text, ComparisonRow& r) { r.*count = parsed<int>(text); }};
}

/// The row's worst case, begun once its α and value (the value with no failure) are read.
Robustness& worst_case(ComparisonRow& r) {
  if (!r.attacks) refuse("a worst case needs the row's attacks");
  return r.robustness ? *r.robustness : r.robustness.emplace(Robustness{.attacks = *r.attacks, .value_no_failure = r.value});
}

constexpr std::array kColumns{
    Column{"targets", Part::row, [](const ComparisonRow& r) { return std::to_string(r.targets); },
           [](std::string_view text, ComparisonRow& r) { r.targets = parsed<int>(text); }},
    Column{"trial", Part::row, [](const ComparisonRow& r) { return std::to_string(r.trial); },
           [](std::string_view text, ComparisonRow& r) { r.trial = parsed<int>(text); }},
    Column{"algorithm", Part::row, [](const ComparisonRow& r) { return std::string(to_string(r.algorithm)); },
           [](std::string_view text, ComparisonRow& r) {
             const std::optional<Algorithm> algorithm = parse_algorithm(text);
             if (!algorithm) refuse("unknown algorithm \"" + std::string(text) + "\"");
             r.algorithm = *algorithm;
           }},
    Column{"value", Part::row, [](const ComparisonRow& r) { return number_text(r.value); },
           [](std::string_view text, ComparisonRow& r) { r.value = parsed<double>(text); }},
    Column{"seconds", Part::row, [](const ComparisonRow& r) { return printed("%.6f", r.seconds); },
           [](std::string_view text, ComparisonRow& r) {
             r.seconds = parsed<double>(text);
             if (r.seconds < 0.0) refuse("must be >= 0, got " + std::string(text));
           }},
    Column{"status", Part::row, [](const ComparisonRow& r) { return std::string(comparison_status_name(r.status)); },
           [](std::string_view text, ComparisonRow& r) {
             const auto status = detail::value_named(status_names, text);
             if (!status) refuse("unknown status \"" + std::string(text) + "\"");
             r.status = *status;
           }},
    // The radio setting (comm_range inf: all-to-all, hops empty: unlimited) and its accounting.
    Column{"comm_range", Part::radio,
           [](const ComparisonRow& r) { return std::isfinite(r.radio->comm_range) ? number_text(r.radio->comm_range) : "inf"; },
           [](std::string_view text, ComparisonRow& r) {
             r.radio.emplace().comm_range = text == "inf" ? std::numeric_limits<double>::infinity() : parsed<double>(text);
           }},
    Column{"drop_probability", Part::radio, [](const ComparisonRow& r) { return number_text(r.radio->drop_probability); },
           [](std::string_view text, ComparisonRow& r) { r.radio->drop_probability = parsed<double>(text); }},
    Column{"hops", Part::radio, [](const ComparisonRow& r) { return r.radio->hops ? std::to_string(*r.radio->hops) : ""; },
           [](std::string_view text, ComparisonRow& r) {
             if (!text.empty()) r.radio->hops = parsed<int>(text);
           }},
    network_column<&NetworkCost::rounds>("rounds"),
    network_column<&NetworkCost::diameter>("diameter"),
    network_column<&NetworkCost::broadcasts>("broadcasts"),
    network_column<&NetworkCost::deliveries>("deliveries"),
    network_column<&NetworkCost::bytes>("bytes"),
    network_column<&NetworkCost::evaluations_max>("evaluations_max"),
    network_column<&NetworkCost::evaluations_total>("evaluations_total"),
    robots_column<&ComparisonRow::duplicated_robots>("duplicated"),
    robots_column<&ComparisonRow::undecided_robots>("undecided"),
    // α, and the plan's worst case (the robots removed, space-separated). value is then the value
    // with no failure.
    Column{"attacks", Part::attacks, [](const ComparisonRow& r) { return std::to_string(*r.attacks); },
           [](std::string_view text, ComparisonRow& r) {
             r.attacks = parsed<int>(text);
             if (*r.attacks < 0) refuse("must be >= 0, got " + std::string(text));
           }},
    Column{"robust_value", Part::worst_case, [](const ComparisonRow& r) { return number_text(r.robustness->robust_value); },
           [](std::string_view text, ComparisonRow& r) { worst_case(r).robust_value = parsed<double>(text); }},
    Column{"attack_exact", Part::worst_case,
           [](const ComparisonRow& r) { return std::string(r.robustness->attack_exact ? "true" : "false"); },
           [](std::string_view text, ComparisonRow& r) {
             if (text != "true" && text != "false") refuse("expected true or false, got \"" + std::string(text) + "\"");
             worst_case(r).attack_exact = text == "true";
           }},
    Column{"attack", Part::worst_case,
           [](const ComparisonRow& r) {
             std::string removed;
             for (int robot : r.robustness->attack) removed.append(removed.empty() ? "" : " ").append(std::to_string(robot));
             return removed;
           },
           [](std::string_view text, ComparisonRow& r) {
             std::vector<int>& removed = worst_case(r).attack;
             for (std::size_t start = 0; start < text.size();) {
               const std::size_t space = std::min(text.find(' ', start), text.size());
               removed.push_back(parsed<int>(text.substr(start, space - start)));
               if (removed.back() < 0) refuse("expected robot indices separated by spaces");
               start = space + 1;
             }
           }},
    Column{"note", Part::row,
           [](const ComparisonRow& r) {
             std::string note = r.note;
             std::replace(note.begin(), note.end(), '"', '\'');
             return "\"" + note + "\"";
           },
           [](std::string_view text, ComparisonRow& r) {
             if (text.size() < 2 || text.front() != '"' || text.back() != '"') refuse("not quoted");
             r.note = text.substr(1, text.size() - 2);
           }},
};

bool has_part(const ComparisonRow& r, Part part) {
  switch (part) {
    case Part::row: return true;
    case Part::radio: return r.radio.has_value();
    case Part::attacks: return r.attacks.has_value();
    case Part::worst_case: return r.robustness.has_value();
  }
  return false;
}

/// The columns of a file with or without the radio's and the attacks' columns, in order.
std::vector<Column> file_columns(bool with_radio, bool with_attacks) {
  std::vector<Column> columns;
  for (const Column& column : kColumns)
    if (column.part == Part::row || (column.part == Part::radio ? with_radio : with_attacks)) columns.push_back(column);
  return columns;
}

std::string header(const std::vector<Column>& columns) {
  std::string line;
  for (const Column& column : columns) line.append(line.empty() ? "" : ",").append(column.name);
  return line;
}

std::string results_csv(const std::vector<ComparisonRow>& rows) {
  const auto any = [&](Part part) { return std::any_of(rows.begin(), rows.end(), [&](const ComparisonRow& r) { return has_part(r, part); }); };
  const std::vector<Column> columns = file_columns(any(Part::radio), any(Part::attacks));
  std::string csv = header(columns) + "\n";
  for (const ComparisonRow& r : rows) {
    for (std::size_t k = 0; k < columns.size(); ++k)
      csv.append(k ? "," : "").append(has_part(r, columns[k].part) ? columns[k].write(r) : "");
    csv += '\n';
  }
  return csv;
}

/// One line's row. Its fields are split at the first columns.size() - 1 commas: the note, last,
/// keeps any comma it has.
ComparisonRow row_from_csv(std::string_view line, const std::vector<Column>& columns, const std::string& where) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (std::size_t k = 0; k + 1 < columns.size(); ++k) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos)
      throw InvalidInput(where, "expected " + std::to_string(columns.size()) + " comma-separated fields");
    fields.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  fields.push_back(line.substr(start));
  const auto has = [&](Part part) {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k].part == part && !fields[k].empty()) return true;
    return part == Part::row;
  };
  ComparisonRow row;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (!has(columns[k].part)) continue;
    try {
      columns[k].read(fields[k], row);
    } catch (const InvalidInput& e) {
      throw InvalidInput(where + ": " + std::string(columns[k].name), e.problem());
    }
  }
  if (row.skipped()) row.network.reset();  // its columns hold no accounting, only the defaults
  return row;
}

std::vector<ComparisonRow> rows_from_csv(std::string_view text, const std::string& file) {
  const std::string_view first_line = text.substr(0, text.find('\n'));
  std::optional<std::vector<Column>> columns;
  for (const bool radio : {false, true})
    for (const bool attacks : {false, true})
      if (first_line == header(file_columns(radio, attacks))) columns = file_columns(radio, attacks);
  if (!columns) throw InvalidInput(file + ":1", "not a results.csv header");
  std::vector<ComparisonRow> rows;
  for (std::size_t line_start = first_line.size() + 1, number = 2; line_start < text.size(); ++number) {
    const std::size_t line_end = std::min(text.find('\n', line_start), text.size());
    rows.push_back(row_from_csv(text.substr(line_start, line_end - line_start), *columns, file + ":" + std::to_string(number)));
    line_start = line_end + 1;
  }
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
                                 (sweeps_radio(o) || !o.attacks.empty()
                                      ? " rows (the decentralized algorithms' once per radio setting, each once per α)"
                                      : " algorithms"));
  // The shard's trials are the running indices (over M, then trial) that are ≡ index (mod count).
  std::vector<ComparisonRow> expected;
  const auto per_m = static_cast<std::uint64_t>(o.trials);
  for (std::uint64_t running = index; running < total; running += count)
    for (const Algorithm a : o.algorithms)
      for (const RowSetting& setting : row_settings(o, a)) {
        expected.push_back({.targets = o.target_counts[running / per_m],
                            .trial = static_cast<int>(running % per_m),
                            .algorithm = a,
                            .radio = setting.radio,
                            .attacks = setting.attacks});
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

std::string_view comparison_status_name(std::optional<AssignmentStatus> status) { return detail::name_of(status_names, status); }

ComparisonFiles comparison_files(const StoredComparison& comparison) {
  return {.options_json = options_json(comparison.options).dump(1) + "\n", .results_csv = results_csv(comparison.rows)};
}

void write_comparison_store(const std::filesystem::path& dir, const StoredComparison& c, bool overwrite) {
  prepare_output_directory(dir, {"results.csv", "comparison.json"}, overwrite);
  const ComparisonFiles files = comparison_files(c);
  write_output_file(dir / "results.csv", files.results_csv, overwrite);
  write_output_file(dir / "comparison.json", files.options_json, overwrite);
}

StoredComparison parse_comparison(std::string_view options_json_text, const std::string& json_source,
                                  std::string_view results_csv_text, const std::string& csv_source) {
  StoredComparison c{detail::read_json(options_json_text, json_source, "", read_options),
                     rows_from_csv(results_csv_text, csv_source)};
  require_complete_rows(c, csv_source);
  return c;
}

StoredComparison read_comparison(const std::filesystem::path& dir, const InputLimits& limits) {
  const detail::StoredFiles files = detail::read_stored_files(dir, "comparison.json", "results.csv", limits);
  return parse_comparison(files.described_by_text, files.described_by.string(), files.rows_text, files.rows.string());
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
