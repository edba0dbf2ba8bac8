#include "mrtt/report/comparison_files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"
#include "mrtt/report/svg_chart.hpp"

namespace mrtt {

namespace {

using nlohmann::ordered_json;

/// Round-trip exact, so merged shards reproduce a single run's files.
std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string fixed(double value, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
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

std::string results_csv(const std::vector<ComparisonRow>& rows) {
  std::string csv = "targets,trial,algorithm,value,seconds,status,note\n";
  for (const ComparisonRow& r : rows) {
    std::string note = r.note;
    std::replace(note.begin(), note.end(), '"', '\'');
    csv += std::to_string(r.targets) + "," + std::to_string(r.trial) + "," + std::string(to_string(r.algorithm)) + "," +
           number(r.value) + "," + fixed(r.seconds, 6) + "," + r.status + ",\"" + note + "\"\n";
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

/// Figs. 8–9: mean ± std of every algorithm against M, and the greedy guarantee
/// OPT / (n + 1) (from the best upper bound when the optimum did not run).
std::string comparison_svg(const StoredComparison& c, const ComparisonSummary& summary) {
  LineChart chart;
  const int n = c.options.team_size;
  chart.title = "Tracking quality, team size " + std::to_string(n) + " (" + std::to_string(c.options.trials) +
                " trials per point)";
  chart.x_label = "number of targets M";
  chart.y_label = "total quality";
  for (Algorithm a : c.options.algorithms) {
    ChartSeries series{std::string(to_string(a)), {}, false};
    for (const auto& [m, stats] : summary.statistics)
      if (const auto it = stats.find(a); it != stats.end()) series.points.push_back({double(m), it->second.mean, it->second.std});
    if (!series.points.empty()) chart.series.push_back(std::move(series));
  }
  ChartSeries guarantee{"1/" + std::to_string(n + 1) + " of the optimum", {}, true};
  for (const auto& [m, stats] : summary.statistics)
    for (Algorithm reference : {Algorithm::optimal, Algorithm::exhaustive, Algorithm::lp_bound, Algorithm::relaxed_hungarian})
      if (const auto it = stats.find(reference); it != stats.end()) {
        guarantee.points.push_back({double(m), it->second.mean / (n + 1), 0.0});
        break;
      }
  if (!guarantee.points.empty()) chart.series.push_back(std::move(guarantee));
  return render_svg(chart);
}

/// "| first | a | b |" and its rule, one column per algorithm.
std::string table_header(const std::string& first, const std::vector<Algorithm>& algorithms) {
  std::string header = std::string("| ") + first + " |", rule = "|---|";
  for (Algorithm a : algorithms) {
    header.append(" ").append(to_string(a)).append(" |");
    rule += "---|";
  }
  return header + "\n" + rule + "\n";
}

}  // namespace

std::string comparison_summary_markdown(const StoredComparison& c) {
  const ComparisonSummary summary = summarize(c.rows);
  const CompareOptions& o = c.options;
  std::ostringstream md;
  md << "# Comparison, team size " << o.team_size << "\n\n"
     << o.trials << " trials per M, N = " << o.team_size << "·M robots, seed " << o.seed << ".\n\n"
     << "## Mean ± std of the total quality\n\n"
     << table_header("M", o.algorithms);
  for (const auto& [m, stats] : summary.statistics) {
    md << "| " << m << " |";
    for (Algorithm a : o.algorithms) {
      const auto it = stats.find(a);
      md << ' ' << (it == stats.end() ? std::string("skipped") : fixed(it->second.mean, 4) + " ± " + fixed(it->second.std, 4))
         << " |";
    }
    md << '\n';
  }
  md << "\n## Ratios\n\nThe paper's measure: the mean over M of mean(row) / mean(column), over the M where both ran.\n\n"
     << table_header("", o.algorithms);
  for (Algorithm a : o.algorithms) {
    md << "| " << to_string(a) << " |";
    for (Algorithm b : o.algorithms) {
      const auto row = summary.ratio.find(a);
      const bool has = a != b && row != summary.ratio.end() && row->second.count(b);
      md << ' ' << (has ? fixed(row->second.at(b), 4) : std::string("–")) << " |";
    }
    md << '\n';
  }
  md << "\n## Mean seconds per trial (quality table included)\n\n" << table_header("M", o.algorithms);
  std::map<int, std::map<Algorithm, std::pair<double, int>>> seconds;
  for (const ComparisonRow& r : c.rows)
    if (r.status != "skipped") {
      auto& [sum, count] = seconds[r.targets][r.algorithm];
      sum += r.seconds;
      ++count;
    }
  for (const auto& [m, by_algorithm] : seconds) {
    md << "| " << m << " |";
    for (Algorithm a : o.algorithms) {
      const auto it = by_algorithm.find(a);
      md << ' ' << (it == by_algorithm.end() ? std::string("–") : fixed(it->second.first / it->second.second, 6)) << " |";
    }
    md << '\n';
  }
  std::vector<std::string> skipped;
  for (const ComparisonRow& r : c.rows)
    if (r.status == "skipped" && (skipped.empty() || skipped.back().find("M = " + std::to_string(r.targets) + ", " + std::string(to_string(r.algorithm))) == std::string::npos))
      skipped.push_back("M = " + std::to_string(r.targets) + ", " + std::string(to_string(r.algorithm)) + ": " + r.note);
  if (!skipped.empty()) {
    md << "\n## Skipped\n\n";
    for (const std::string& s : skipped) md << "- " << s << '\n';
  }
  return md.str();
}

void write_comparison(const std::filesystem::path& dir, const StoredComparison& c, bool overwrite) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw InvalidInput(dir.string(), "cannot create directory: " + error.message());
  // Refuse before writing anything, so a refused run leaves no partial set of files.
  for (const char* name : {"results.csv", "summary.md", "comparison.svg", "comparison.json"})
    if (!overwrite && std::filesystem::exists(dir / name))
      throw InvalidInput((dir / name).string(), "file exists (use --force to overwrite)");
  write_output_file(dir / "results.csv", results_csv(c.rows), overwrite);
  write_output_file(dir / "summary.md", comparison_summary_markdown(c), overwrite);
  write_output_file(dir / "comparison.svg", comparison_svg(c, summarize(c.rows)), overwrite);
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
