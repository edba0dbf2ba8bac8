#include "mrtt/report/comparison_report.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "mrtt/format/output_file.hpp"
#include "mrtt/report/svg_chart.hpp"

namespace mrtt {

namespace {

std::string fixed(double value, int digits) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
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

/// Figs. 8–9, with the greedy guarantee taken from the best upper bound when the optimum did not run.
std::string comparison_chart_svg(const StoredComparison& c) {
  const ComparisonSummary summary = summarize(c.rows);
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

void write_comparison(const std::filesystem::path& dir, const StoredComparison& c, bool overwrite) {
  // Refuse before writing anything, so a refused run leaves no partial set of files.
  prepare_output_directory(dir, {"results.csv", "summary.md", "comparison.svg", "comparison.json"}, overwrite);
  write_output_file(dir / "summary.md", comparison_summary_markdown(c), overwrite);
  write_output_file(dir / "comparison.svg", comparison_chart_svg(c), overwrite);
  write_comparison_store(dir, c, overwrite);
}

}  // namespace mrtt
