#include "mrtt/format/comparison_store.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;

/// One number through printf, independent of any stream's locale.
std::string printed(const char* format, double value) {
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

std::vector<std::string> algorithm_names(const std::vector<Algorithm>& algorithms) {
  std::vector<std::string> names;
  for (Algorithm a : algorithms) names.emplace_back(to_string(a));
  return names;
}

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
                    {"time_limit_seconds", o.time_limit_seconds ? ordered_json(*o.time_limit_seconds) : ordered_json()},
                    {"shard", {o.shard.index, o.shard.count}}};
  return j;
}

CompareOptions options_from_json(const ordered_json& j, const std::string& where) {
  try {
    CompareOptions o;
    o.team_size = j.at("team_size").get<int>();
    o.target_counts = j.at("target_counts").get<std::vector<int>>();
    o.trials = j.at("trials").get<int>();
    o.algorithms.clear();
    for (const std::string& name : j.at("algorithms").get<std::vector<std::string>>()) {
      const auto a = parse_algorithm(name);
      if (!a) throw InvalidInput(where, "algorithms: unknown algorithm \"" + name + "\"");
      o.algorithms.push_back(*a);
    }
    for (const std::string& name : j.at("sensors").get<std::vector<std::string>>()) {
      const auto kind = parse_sensor_kind(name);
      if (!kind) throw InvalidInput(where, "sensors: unknown sensor \"" + name + "\"");
      o.sensors.push_back(*kind);
    }
    o.seed = j.at("seed").get<std::uint64_t>();
    o.max_combinations = j.at("max_combinations").get<double>();
    if (!j.at("time_limit_seconds").is_null()) o.time_limit_seconds = j.at("time_limit_seconds").get<double>();
    o.shard = {j.at("shard").at(0).get<int>(), j.at("shard").at(1).get<int>()};
    return o;
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(where, std::string("malformed: ") + e.what());
  }
}

/// Values round-trip exactly, so merged shards reproduce a single run's files.
std::string results_csv(const std::vector<ComparisonRow>& rows) {
  std::string csv = "targets,trial,algorithm,value,seconds,status,note\n";
  for (const ComparisonRow& r : rows) {
    std::string note = r.note;
    std::replace(note.begin(), note.end(), '"', '\'');
    csv += std::to_string(r.targets) + "," + std::to_string(r.trial) + "," + std::string(to_string(r.algorithm)) + "," +
           printed("%.17g", r.value) + "," + printed("%.6f", r.seconds) + "," + r.status + ",\"" + note + "\"\n";
  }
  return csv;
}

std::vector<ComparisonRow> rows_from_csv(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InvalidInput(path.string(), "cannot open file");
  std::string line;
  std::getline(file, line);
  if (line != "targets,trial,algorithm,value,seconds,status,note")
    throw InvalidInput(path.string() + ":1", "not a results.csv header");
  std::vector<ComparisonRow> rows;
  for (int number = 2; std::getline(file, line); ++number) {
    const std::string where = path.string() + ":" + std::to_string(number);
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (int k = 0; k < 6; ++k) {
      const std::size_t comma = line.find(',', start);
      if (comma == std::string::npos) throw InvalidInput(where, "expected 7 comma-separated fields");
      fields.push_back(line.substr(start, comma - start));
      start = comma + 1;
    }
    std::string note = line.substr(start);
    if (note.size() < 2 || note.front() != '"' || note.back() != '"') throw InvalidInput(where, "note is not quoted");
    ComparisonRow row;
    try {
      row.targets = std::stoi(fields[0]);
      row.trial = std::stoi(fields[1]);
      row.value = std::stod(fields[3]);
      row.seconds = std::stod(fields[4]);
    } catch (const std::exception&) {
      throw InvalidInput(where, "malformed number");
    }
    const auto algorithm = parse_algorithm(fields[2]);
    if (!algorithm) throw InvalidInput(where, "unknown algorithm \"" + fields[2] + "\"");
    row.algorithm = *algorithm;
    row.status = fields[5];
    row.note = note.substr(1, note.size() - 2);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path);
  if (!file) throw InvalidInput(path.string(), "cannot open file");
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace

void write_comparison_store(const std::filesystem::path& dir, const StoredComparison& c, bool overwrite) {
  prepare_output_directory(dir, {"results.csv", "comparison.json"}, overwrite);
  write_output_file(dir / "results.csv", results_csv(c.rows), overwrite);
  write_output_file(dir / "comparison.json", options_json(c.options).dump(1) + "\n", overwrite);
}

StoredComparison read_comparison(const std::filesystem::path& dir) {
  const std::filesystem::path meta = dir / "comparison.json";
  ordered_json j;
  try {
    j = ordered_json::parse(read_text(meta));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(meta.string(), std::string("invalid JSON: ") + e.what());
  }
  return {options_from_json(j, meta.string()), rows_from_csv(dir / "results.csv")};
}

StoredComparison merge_comparisons(const std::vector<StoredComparison>& shards) {
  if (shards.empty()) throw InvalidInput("compare-merge", "no shard directories");
  CompareOptions merged = shards.front().options;
  merged.shard = {};
  const int count = shards.front().options.shard.count;
  std::vector<bool> seen(static_cast<std::size_t>(count), false);
  for (const StoredComparison& s : shards) {
    CompareOptions o = s.options;
    if (o.shard.count != count) throw InvalidInput("compare-merge", "shards of different splits (k differs)");
    if (seen[static_cast<std::size_t>(o.shard.index)])
      throw InvalidInput("compare-merge", "shard " + std::to_string(o.shard.index) + "/" + std::to_string(count) + " given twice");
    seen[static_cast<std::size_t>(o.shard.index)] = true;
    o.shard = {};
    if (options_json(o) != options_json(merged)) throw InvalidInput("compare-merge", "shards of different comparisons (options differ)");
  }
  for (int k = 0; k < count; ++k)
    if (!seen[static_cast<std::size_t>(k)])
      throw InvalidInput("compare-merge", "shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing");
  StoredComparison result{merged, {}};
  for (const StoredComparison& s : shards) result.rows.insert(result.rows.end(), s.rows.begin(), s.rows.end());
  sort_comparison_rows(result.rows, merged.algorithms);
  return result;
}

}  // namespace mrtt
