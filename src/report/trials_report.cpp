#include "mrtt/report/trials_report.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "mrtt/format/output_file.hpp"
#include "mrtt/report/svg_chart.hpp"
#include "report/fixed_number.hpp"

namespace mrtt {

namespace {

using detail::fixed;

/// A figure of trials.csv and how the summary names it.
struct Figure {
  double (*value)(const TrialRow& row);
  const char* title;
  bool detections_only = false;  ///< shown only when some setting tracks from detections
};
constexpr Figure kMeanError{[](const TrialRow& r) { return r.mean_error; }, "mean err_T (m)"};
constexpr Figure kMeanGospa{[](const TrialRow& r) { return r.mean_gospa; }, "mean GOSPA (m)"};
constexpr std::array kFigures{
    Figure{[](const TrialRow& r) { return r.mean_trace; }, "mean tr(P) (m²)"},
    Figure{[](const TrialRow& r) { return r.final_trace; }, "final tr(P) (m²)"},
    kMeanError,
    Figure{[](const TrialRow& r) { return r.final_error; }, "final err_T (m)"},
    kMeanGospa,
    Figure{[](const TrialRow& r) { return static_cast<double>(r.track_switches); }, "track switches", true},
    Figure{[](const TrialRow& r) { return r.mean_delay; }, "confirmation delay (s)", true},
    Figure{[](const TrialRow& r) { return static_cast<double>(r.never_confirmed); }, "never confirmed", true},
};

/// One setting's values of `figure`, in trial order, those missing (NaN) left out.
std::vector<double> values_of(const StoredTrials& t, const TrialSetting& setting, const Figure& figure) {
  std::vector<double> values;
  for (const TrialRow& row : t.rows)
    if (const double value = figure.value(row); row.setting == setting && !std::isnan(value)) values.push_back(value);
  return values;
}

/// The search figures (tracking from detections with targets to find) of each setting: the
/// fraction of those targets found over all trials, the trials that found every one, and the
/// per-trial mean time to first detection (mean ± std and median over the trials that detected any).
std::string search_table(const StoredTrials& t) {
  std::ostringstream md;
  md << "\n| setting | targets to find | found | trials that found all | time to first detection (s) | its median over trials (s) |\n"
     << "|---|---|---|---|---|---|\n";
  for (const TrialSetting& setting : t.options.settings) {
    int undiscovered = 0, discovered = 0, all_found = 0, trials = 0;
    std::vector<double> delays;
    for (const TrialRow& row : t.rows) {
      if (!(row.setting == setting)) continue;
      ++trials;
      undiscovered += row.undiscovered;
      discovered += row.discovered;
      all_found += row.discovered == row.undiscovered;
      if (!std::isnan(row.mean_time_to_first_detection)) delays.push_back(row.mean_time_to_first_detection);
    }
    const Statistic s = statistic_of(delays);
    std::sort(delays.begin(), delays.end());
    const std::size_t n = delays.size();
    md << "| " << setting_name(setting) << " | " << undiscovered << " | "
       << (undiscovered > 0 ? fixed(static_cast<double>(discovered) / undiscovered, 3) : std::string("–")) << " | " << all_found
       << " of " << trials << " | " << (n ? fixed(s.mean, 2) + " ± " + fixed(s.std, 2) : std::string("–")) << " | "
       << (n ? fixed(n % 2 ? delays[n / 2] : 0.5 * (delays[n / 2 - 1] + delays[n / 2]), 2) : std::string("–")) << " |\n";
  }
  return md.str();
}

std::size_t trials_of(const StoredTrials& t, const TrialSetting& setting) {
  return static_cast<std::size_t>(std::ranges::count(t.rows, setting, &TrialRow::setting));
}

/// Whether some setting tracks from detections (its association is gnn or jpda).
bool any_detections(const TrialsOptions& o) {
  return std::ranges::any_of(o.settings, [](const TrialSetting& s) { return s.association && s.association->has_value(); });
}

}  // namespace

std::string trials_summary_markdown(const StoredTrials& t) {
  const TrialsOptions& o = t.options;
  std::ostringstream md;
  md << "# Closed-loop trials\n\n"
     << o.trials << " trials, seeds " << o.seed << " … " << o.seed + static_cast<std::uint64_t>(o.trials - 1)
     << ", each run once per setting; mean ± sample standard deviation over the trials (trials.csv has every run).\n\n"
     << "| setting | trials |";
  std::vector<Figure> figures;
  for (const Figure& f : kFigures)
    if (!f.detections_only || any_detections(o)) figures.push_back(f);
  for (const Figure& f : figures) md << ' ' << f.title << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < figures.size(); ++k) md << "---|";
  md << '\n';
  for (const TrialSetting& setting : o.settings) {
    md << "| " << setting_name(setting) << " | " << trials_of(t, setting) << " |";
    for (const Figure& f : figures) {
      const std::vector<double> values = values_of(t, setting, f);
      if (values.empty()) {  // a delay where no target appeared after the start
        md << " – |";
        continue;
      }
      const Statistic s = statistic_of(values);
      md << ' ' << fixed(s.mean, 4) << " ± " << fixed(s.std, 4) << " |";
    }
    md << '\n';
  }
  if (any_detections(o))
    md << "\nGOSPA with the labelled measurements (known) is between the targets and their estimates; the confirmation "
          "delay is a trial's mean over the targets that appeared after the start (trials with none left out).\n";
  if (std::ranges::any_of(t.rows, [](const TrialRow& row) { return row.undiscovered > 0; })) md << search_table(t);
  md << "\n![per-trial " << (any_detections(o) ? "GOSPA" : "err_T") << " by setting](trials.svg)\n";
  return md.str();
}

std::string trials_chart_svg(const StoredTrials& t) {
  constexpr std::size_t max_points = 200;
  // Tracking from detections is judged by GOSPA (misses and false tracks count); otherwise err_T.
  const bool gospa = any_detections(t.options);
  const Figure& figure = gospa ? kMeanGospa : kMeanError;
  LineChart chart{.title = gospa ? "Per-trial GOSPA (mean over steps), sorted" : "Per-trial err_T (mean over steps), sorted",
                  .x_label = "quantile over trials",
                  .y_label = figure.title};
  for (const TrialSetting& setting : t.options.settings) {
    std::vector<double> errors = values_of(t, setting, figure);
    std::sort(errors.begin(), errors.end());
    ChartSeries series{.name = setting_name(setting)};
    // Above max_points trials, evenly spaced order statistics, the first and the last included.
    const std::size_t n = errors.size(), points = std::min(n, max_points);
    for (std::size_t k = 0; k < points; ++k) {
      const std::size_t rank = points > 1 ? k * (n - 1) / (points - 1) : 0;
      series.points.push_back({.x = n > 1 ? static_cast<double>(rank) / static_cast<double>(n - 1) : 0.5, .y = errors[rank]});
    }
    chart.series.push_back(std::move(series));
  }
  return render_svg(chart);
}

std::vector<std::string> trials_report_files() { return {"trials.csv", "summary.md", "trials.svg", "trials.json"}; }

void write_trials(const std::filesystem::path& dir, const StoredTrials& t, bool overwrite) {
  // Refuse before writing anything; the files are renamed into place once all are written.
  prepare_output_directory(dir, trials_report_files(), overwrite);
  TrialsFiles store = trials_files(t);
  const std::string summary = trials_summary_markdown(t), chart = trials_chart_svg(t);
  write_output_files({{dir / "trials.csv", store.trials_csv},
                      {dir / "summary.md", summary},
                      {dir / "trials.svg", chart},
                      {dir / "trials.json", store.options_json}},
                     overwrite);
}

}  // namespace mrtt
