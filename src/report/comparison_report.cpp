#include "mrtt/report/comparison_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <tuple>
#include <sstream>

#include "mrtt/format/output_file.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/report/svg_chart.hpp"
#include "report/fixed_number.hpp"

namespace mrtt {

namespace {

using detail::fixed;

/// "| first | a | b |" and its rule, one column per algorithm.
std::string table_header(const std::string& first, const std::vector<Algorithm>& algorithms) {
  std::string header = std::string("| ") + first + " |", rule = "|---|";
  for (Algorithm a : algorithms) {
    header.append(" ").append(to_string(a)).append(" |");
    rule += "---|";
  }
  return header + "\n" + rule + "\n";
}

/// The decentralized rows of one (algorithm, radio setting, M), averaged over the trials that ran;
/// values relative to greedy's (and optimal's, where it ran) on the same trial.
struct RadioCell {
  Algorithm algorithm = Algorithm::gather;
  RadioSetting setting{};
  int targets = 0;
  int count = 0, optimal_count = 0, connected_count = 0;
  double to_greedy = 0.0, to_optimal = 0.0, rounds = 0.0, diameter = 0.0, bytes_per_robot = 0.0;
  double evaluations_max = 0.0, evaluations_share = 0.0, duplicated = 0.0, undecided = 0.0;
};

/// The cells in the comparison's order: algorithm, radio setting, M.
std::vector<RadioCell> radio_cells(const StoredComparison& c) {
  std::map<std::pair<int, int>, double> greedy, optimal;  // (M, trial) → value
  for (const ComparisonRow& r : c.rows) {
    if (r.algorithm == Algorithm::greedy && r.status == AssignmentStatus::feasible) greedy[{r.targets, r.trial}] = r.value;
    if (r.algorithm == Algorithm::optimal && r.status == AssignmentStatus::proven_optimal) optimal[{r.targets, r.trial}] = r.value;
  }
  const std::vector<RadioSetting> settings = radio_settings(c.options);
  std::vector<RadioCell> cells;
  for (Algorithm a : c.options.algorithms)
    for (std::size_t s = 0; is_decentralized(a) && s < settings.size(); ++s)
      for (int m : c.options.target_counts) {
        RadioCell cell{.algorithm = a, .setting = settings[s], .targets = m};
        const double robots = double(c.options.team_size) * m;
        for (const ComparisonRow& r : c.rows) {
          if (r.algorithm != a || r.targets != m || r.radio != settings[s] || !r.network) continue;
          const NetworkCost& n = *r.network;
          ++cell.count;
          if (const auto g = greedy.find({m, r.trial}); g != greedy.end() && g->second > 0.0) cell.to_greedy += r.value / g->second;
          if (const auto o = optimal.find({m, r.trial}); o != optimal.end() && o->second > 0.0) {
            cell.to_optimal += r.value / o->second;
            ++cell.optimal_count;
          }
          if (n.diameter >= 0) {
            cell.diameter += n.diameter;
            ++cell.connected_count;
          }
          cell.rounds += n.rounds;
          cell.bytes_per_robot += double(n.bytes) / robots;
          cell.evaluations_max += double(n.evaluations_max);
          cell.evaluations_share += double(n.evaluations_total) / robots;
          cell.duplicated += r.duplicated_robots;
          cell.undecided += r.undecided_robots;
        }
        if (cell.count == 0) continue;
        for (double* mean : {&cell.to_greedy, &cell.rounds, &cell.bytes_per_robot, &cell.evaluations_max,
                             &cell.evaluations_share, &cell.duplicated, &cell.undecided})
          *mean /= cell.count;
        if (cell.optimal_count) cell.to_optimal /= cell.optimal_count;
        if (cell.connected_count) cell.diameter /= cell.connected_count;
        cells.push_back(cell);
      }
  return cells;
}

std::string range_text(double range) { return std::isfinite(range) ? fixed(range, 2) : "inf"; }
std::string hops_text(const std::optional<int>& hops) { return hops ? std::to_string(*hops) : "unlimited"; }

std::string radio_summary_markdown(const StoredComparison& c) {
  std::ostringstream md;
  md << "\n## Decentralized algorithms\n\n"
     << "Means over the trials; value relative to greedy's (and to the proven optimum's, where optimal ran) on the "
        "same trial; diameter over the trials whose graph was connected; evaluations of the busiest robot against "
        "the mean share (total / N).\n\n"
     << "| algorithm | comm range | drop | hops | M | N | value / greedy | value / optimal | rounds | diameter | "
        "bytes per robot | evaluations max | mean share | duplicated | undecided |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const RadioCell& cell : radio_cells(c))
    md << "| " << to_string(cell.algorithm) << " | " << range_text(cell.setting.comm_range) << " | "
       << fixed(cell.setting.drop_probability, 2) << " | " << hops_text(cell.setting.hops) << " | " << cell.targets
       << " | " << c.options.team_size * cell.targets << " | " << fixed(cell.to_greedy, 4) << " | "
       << (cell.optimal_count ? fixed(cell.to_optimal, 4) : std::string("–")) << " | " << fixed(cell.rounds, 1) << " | "
       << (cell.connected_count ? fixed(cell.diameter, 1) : std::string("disconnected")) << " | "
       << fixed(cell.bytes_per_robot, 0) << " | " << fixed(cell.evaluations_max, 0) << " | "
       << fixed(cell.evaluations_share, 0) << " | " << fixed(cell.duplicated, 2) << " | " << fixed(cell.undecided, 2)
       << " |\n";
  return md.str();
}

/// The radio parameter a comparison sweeps (the first with several values), as a chart axis.
/// All-to-all is drawn at the world's diagonal, the range beyond which every robot hears every other.
struct RadioAxis {
  std::string label;
  double (*value)(const RadioSetting&);
};

RadioAxis radio_axis(const CompareOptions& o) {
  if (o.comm_ranges.size() > 1)
    return {"comm range (m; inf drawn at the world's diagonal, 14.1 m)", [](const RadioSetting& s) {
              return std::isfinite(s.comm_range) ? s.comm_range : RandomInstanceOptions{}.world * std::numbers::sqrt2;
            }};
  if (o.hop_limits.size() > 1 && o.drop_probabilities.size() == 1)
    return {"hop limit (unlimited drawn at 0)", [](const RadioSetting& s) { return double(s.hops.value_or(0)); }};
  return {"drop probability", [](const RadioSetting& s) { return s.drop_probability; }};
}

/// `measure` of each decentralized algorithm against the swept radio parameter, averaged over M
/// (weighted by trials); `suffix` names the series.
std::vector<ChartSeries> against_radio(const std::vector<RadioCell>& cells, const CompareOptions& o,
                                       double (*measure)(const RadioCell&), bool (*has)(const RadioCell&),
                                       const std::string& suffix, bool dashed) {
  const RadioAxis axis = radio_axis(o);
  std::vector<ChartSeries> series;
  for (Algorithm a : o.algorithms) {
    if (!is_decentralized(a)) continue;
    std::map<double, std::pair<double, int>> sums;  // x → (sum, count)
    for (const RadioCell& cell : cells)
      if (cell.algorithm == a && has(cell)) {
        auto& [sum, count] = sums[axis.value(cell.setting)];
        sum += measure(cell) * cell.count;
        count += cell.count;
      }
    ChartSeries line{std::string(to_string(a)) + suffix, {}, dashed};
    for (const auto& [x, sc] : sums) line.points.push_back({x, sc.first / sc.second, 0.0});
    if (!line.points.empty()) series.push_back(std::move(line));
  }
  return series;
}

/// `measure` against N, one series per decentralized algorithm and radio setting.
std::vector<ChartSeries> against_robots(const std::vector<RadioCell>& cells, const CompareOptions& o,
                                        double (*measure)(const RadioCell&)) {
  const std::vector<RadioSetting> settings = radio_settings(o);
  std::vector<ChartSeries> series;
  for (Algorithm a : o.algorithms)
    for (const RadioSetting& s : settings) {
      if (!is_decentralized(a)) continue;
      std::string name(to_string(a));
      if (o.comm_ranges.size() > 1) name += ", range " + range_text(s.comm_range);
      if (o.drop_probabilities.size() > 1) name += ", drop " + fixed(s.drop_probability, 2);
      if (o.hop_limits.size() > 1) name += ", hops " + hops_text(s.hops);
      ChartSeries line{name, {}, false};
      for (const RadioCell& cell : cells)
        if (cell.algorithm == a && cell.setting == s)
          line.points.push_back({double(o.team_size * cell.targets), measure(cell), 0.0});
      if (!line.points.empty()) series.push_back(std::move(line));
    }
  return series;
}

/// The decentralized figures: file name → SVG.
std::vector<std::pair<std::string, std::string>> radio_charts(const StoredComparison& c) {
  const std::vector<RadioCell> cells = radio_cells(c);
  const CompareOptions& o = c.options;
  const std::string about = "team size " + std::to_string(o.team_size) + ", " + std::to_string(o.trials) + " trials per point";
  const auto always = [](const RadioCell&) { return true; };
  LineChart value{.title = "Decentralized value relative to centralized greedy, " + about,
                  .x_label = radio_axis(o).label,
                  .y_label = "value / greedy (dashed: / optimum, where proven)"};
  value.series = against_radio(cells, o, [](const RadioCell& x) { return x.to_greedy; }, always, "", false);
  for (ChartSeries& s : against_radio(
           cells, o, [](const RadioCell& x) { return x.to_optimal; }, [](const RadioCell& x) { return x.optimal_count > 0; },
           " / optimum", true))
    value.series.push_back(std::move(s));
  LineChart duplicates{.title = "Robots in duplicated teams, " + about,
                       .x_label = radio_axis(o).label,
                       .y_label = "duplicated robots per trial"};
  duplicates.series = against_radio(cells, o, [](const RadioCell& x) { return x.duplicated; }, always, "", false);
  LineChart rounds{.title = "Rounds until every robot decided, " + about, .x_label = "robots N", .y_label = "rounds"};
  rounds.series = against_robots(cells, o, [](const RadioCell& x) { return x.rounds; });
  LineChart bytes{.title = "Bytes sent per robot, " + about, .x_label = "robots N", .y_label = "bytes per robot"};
  bytes.series = against_robots(cells, o, [](const RadioCell& x) { return x.bytes_per_robot; });
  return {{"comparison.svg", render_svg(value)},
          {"rounds.svg", render_svg(rounds)},
          {"bytes.svg", render_svg(bytes)},
          {"duplicates.svg", render_svg(duplicates)}};
}

/// The tables of the values: mean ± std per M and algorithm, the paper's ratios.
std::string value_tables_markdown(const ComparisonSummary& summary, const std::vector<Algorithm>& centralized) {
  std::ostringstream md;
  md << "## Mean ± std of the total quality\n\n" << table_header("M", centralized);
  for (const auto& [m, stats] : summary.statistics) {
    md << "| " << m << " |";
    for (Algorithm a : centralized) {
      const auto it = stats.find(a);
      md << ' ' << (it == stats.end() ? std::string("skipped") : fixed(it->second.mean, 4) + " ± " + fixed(it->second.std, 4))
         << " |";
    }
    md << '\n';
  }
  md << "\n## Ratios\n\nThe paper's measure: the mean over M of mean(row) / mean(column), over the M where both ran.\n\n"
     << table_header("", centralized);
  for (Algorithm a : centralized) {
    md << "| " << to_string(a) << " |";
    for (Algorithm b : centralized) {
      const auto row = summary.ratio.find(a);
      const bool has = a != b && row != summary.ratio.end() && row->second.count(b);
      md << ' ' << (has ? fixed(row->second.at(b), 4) : std::string("–")) << " |";
    }
    md << '\n';
  }
  return md.str();
}

/// The rows of one (algorithm, α) over every trial that gave a plan: mean worst case and value
/// with no failure, and the worst case relative to greedy's and robust-optimal's on the same trials.
struct AttackCell {
  Algorithm algorithm = Algorithm::greedy;
  int attacks = 0;
  Statistic robust{};
  double no_failure = 0.0, exact_share = 0.0;
  std::optional<double> to_greedy{}, to_optimum{};  ///< ratio of the means over the trials both have
};

std::vector<AttackCell> attack_cells(const StoredComparison& c) {
  using Key = std::tuple<int, int, int>;  // (α, M, trial)
  std::map<Algorithm, std::map<Key, const ComparisonRow*>> worst;
  for (const ComparisonRow& r : c.rows)
    if (r.robustness && !r.radio) worst[r.algorithm][{*r.attacks, r.targets, r.trial}] = &r;
  // Σ this / Σ reference over the (M, trial) of α where both have a worst case.
  const auto ratio = [&](Algorithm a, Algorithm reference, int alpha) -> std::optional<double> {
    if (!worst.contains(reference)) return std::nullopt;
    double sum = 0.0, reference_sum = 0.0;
    for (const auto& [key, r] : worst[a])
      if (const auto it = worst[reference].find(key); std::get<0>(key) == alpha && it != worst[reference].end()) {
        sum += r->robustness->robust_value;
        reference_sum += it->second->robustness->robust_value;
      }
    if (!(reference_sum > 0.0)) return std::nullopt;
    return sum / reference_sum;
  };
  std::vector<AttackCell> cells;
  for (int alpha : c.options.attacks)
    for (Algorithm a : c.options.algorithms) {
      AttackCell cell{.algorithm = a, .attacks = alpha};
      std::vector<double> values;
      for (const auto& [key, r] : worst[a])
        if (std::get<0>(key) == alpha) {
          values.push_back(r->robustness->robust_value);
          cell.no_failure += r->value;
          cell.exact_share += r->robustness->attack_exact ? 1.0 : 0.0;
        }
      if (values.empty()) continue;
      cell.no_failure /= static_cast<double>(values.size());
      cell.exact_share /= static_cast<double>(values.size());
      cell.to_greedy = ratio(a, Algorithm::greedy, alpha);
      cell.to_optimum = ratio(a, Algorithm::robust_optimal, alpha);
      cell.robust = statistic_of(values);
      cells.push_back(cell);
    }
  return cells;
}

std::string attack_summary_markdown(const StoredComparison& c) {
  std::ostringstream md;
  md << "\n## Worst case under α failures\n\n"
     << "Over every trial (all M): the robust value (the summed quality after the α failures that cost the plan most; "
        "exact where every removal set was tried, else the greedy attack's upper bound), the value with no failure "
        "(backups included), and the robust value relative to greedy's and robust-optimal's: Σ robust value / Σ "
        "theirs over the same trials.\n\n"
     << "| α | algorithm | robust value | value with no failure | exact | / greedy | / robust-optimal |\n"
     << "|---|---|---|---|---|---|---|\n";
  const auto maybe = [](const std::optional<double>& x) { return x ? fixed(*x, 4) : std::string("–"); };
  for (const AttackCell& cell : attack_cells(c))
    md << "| " << cell.attacks << " | " << to_string(cell.algorithm) << " | " << fixed(cell.robust.mean, 4) << " ± "
       << fixed(cell.robust.std, 4) << " | " << fixed(cell.no_failure, 4) << " | " << fixed(cell.exact_share * 100.0, 0)
       << " % | " << maybe(cell.to_greedy) << " | " << maybe(cell.to_optimum) << " |\n";
  return md.str();
}

/// The mean worst case of every algorithm against α (solid), and its value with no failure
/// (dashed); no error bars, as the spread is mostly that of M.
std::string attack_chart_svg(const StoredComparison& c) {
  const CompareOptions& o = c.options;
  LineChart chart{.title = "Worst case under α failures, n = " + std::to_string(o.team_size) + ", " +
                           std::to_string(o.spare_robots) + " spare robots",
                  .x_label = "failures α",
                  .y_label = "mean total quality (dashed: with no failure)"};
  const std::vector<AttackCell> cells = attack_cells(c);
  for (const bool no_failure : {false, true})
    for (Algorithm a : o.algorithms) {
      ChartSeries line{std::string(to_string(a)) + (no_failure ? ", no failure" : ""), {}, no_failure};
      for (const AttackCell& cell : cells)
        if (cell.algorithm == a)
          line.points.push_back(no_failure ? ChartPoint{double(cell.attacks), cell.no_failure, 0.0}
                                           : ChartPoint{double(cell.attacks), cell.robust.mean, 0.0});
      if (!line.points.empty()) chart.series.push_back(std::move(line));
    }
  return render_svg(chart);
}

}  // namespace

std::vector<std::string> comparison_report_files(const CompareOptions& options) {
  std::vector<std::string> files{"results.csv", "summary.md", "comparison.svg", "comparison.json"};
  if (sweeps_radio(options)) files.insert(files.end(), {"rounds.svg", "bytes.svg", "duplicates.svg"});
  if (sweeps_radio(options) && !options.attacks.empty()) files.push_back("robust.svg");
  return files;
}

std::string comparison_summary_markdown(const StoredComparison& c) {
  const CompareOptions& o = c.options;
  std::vector<Algorithm> centralized = o.algorithms;  // the tables' columns; the others have their own section
  std::erase_if(centralized, is_decentralized);
  std::ostringstream md;
  md << "# Comparison, team size " << o.team_size << "\n\n"
     << o.trials << " trials per M, N = " << o.team_size << "·M"
     << (o.spare_robots ? " + " + std::to_string(o.spare_robots) : std::string()) << " robots, seed " << o.seed << ".\n\n";
  // With failures swept, the values are those of each α: their own section.
  md << (o.attacks.empty() ? value_tables_markdown(summarize(c.rows), centralized) : attack_summary_markdown(c).substr(1))
     << "\n## Mean seconds per trial (quality table included" << (o.attacks.empty() ? "" : "; each α a trial") << ")\n\n"
     << table_header("M", centralized);
  std::map<int, std::map<Algorithm, std::pair<double, int>>> seconds;
  for (const ComparisonRow& r : c.rows)
    if (!r.skipped()) {
      auto& [sum, count] = seconds[r.targets][r.algorithm];
      sum += r.seconds;
      ++count;
    }
  for (const auto& [m, by_algorithm] : seconds) {
    md << "| " << m << " |";
    for (Algorithm a : centralized) {
      const auto it = by_algorithm.find(a);
      md << ' ' << (it == by_algorithm.end() ? std::string("–") : fixed(it->second.first / it->second.second, 6)) << " |";
    }
    md << '\n';
  }
  std::vector<std::string> skipped;
  for (const ComparisonRow& r : c.rows)
    if (r.skipped() && (skipped.empty() || skipped.back().find("M = " + std::to_string(r.targets) + ", " + std::string(to_string(r.algorithm))) == std::string::npos))
      skipped.push_back("M = " + std::to_string(r.targets) + ", " + std::string(to_string(r.algorithm)) + ": " + r.note);
  if (!skipped.empty()) {
    md << "\n## Skipped\n\n";
    for (const std::string& s : skipped) md << "- " << s << '\n';
  }
  if (sweeps_radio(o)) md << radio_summary_markdown(c);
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
  // Refuse before writing anything, and rename the files into place only once all are written,
  // so that a refused run or a full disk leaves no partial set of files.
  prepare_output_directory(dir, comparison_report_files(c.options), overwrite);
  std::vector<std::pair<std::string, std::string>> files{{"summary.md", comparison_summary_markdown(c)}};
  const bool with_attacks = !c.options.attacks.empty();
  if (sweeps_radio(c.options))
    for (auto& [name, svg] : radio_charts(c)) files.emplace_back(name, std::move(svg));
  else
    files.emplace_back("comparison.svg", with_attacks ? attack_chart_svg(c) : comparison_chart_svg(c));
  if (sweeps_radio(c.options) && with_attacks) files.emplace_back("robust.svg", attack_chart_svg(c));
  ComparisonFiles store = comparison_files(c);
  files.emplace_back("results.csv", std::move(store.results_csv));
  files.emplace_back("comparison.json", std::move(store.options_json));
  std::vector<OutputFile> outputs;
  for (const auto& [name, text] : files) outputs.push_back({dir / name, text});
  write_output_files(outputs, overwrite);
}

}  // namespace mrtt
