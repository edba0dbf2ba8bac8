// The report of `mrtt simulate --trials` (report/trials_report.hpp): the summary's statistics by
// their formula, and the figure's series.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>

#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/report/trials_report.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// `trials` trials in two settings, err_T and traces random.
StoredTrials random_trials(int trials) {
  std::mt19937_64 rng(3);
  TrialsOptions o{.seed = 4, .trials = trials, .settings = {{Algorithm::greedy}, {Algorithm::random}}};
  StoredTrials t{to_json(resolve_scenario("paper-sufficient")), o, {}};
  for (int trial = 0; trial < trials; ++trial)
    for (const TrialSetting& s : o.settings)
      t.rows.push_back({.trial = trial,
                        .seed = 4u + static_cast<unsigned>(trial),
                        .setting = s,
                        .mean_trace = test::uniform(rng, 0.0, 1.0),
                        .final_trace = test::uniform(rng, 0.0, 1.0),
                        .mean_error = test::uniform(rng, 0.1, 2.0),
                        .final_error = test::uniform(rng, 0.0, 3.0),
                        .mean_gospa = test::uniform(rng, 0.2, 4.0)});
  return t;
}

/// "0.1234 ± 0.0567": mean and sample standard deviation by their formula.
std::string mean_and_std(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double squares = 0.0;
  for (double x : v) squares += (x - mean) * (x - mean);
  char text[64];
  std::snprintf(text, sizeof text, "%.4f ± %.4f", mean, std::sqrt(squares / static_cast<double>(v.size() - 1)));
  return text;
}

TEST(TrialsReport, SummaryHasEachSettingsMeanAndSampleStd) {
  const StoredTrials t = random_trials(9);
  const std::string md = trials_summary_markdown(t);
  for (const TrialSetting& setting : t.options.settings) {
    std::vector<double> figures[5];
    for (const TrialRow& r : t.rows)
      if (r.setting == setting)
        for (int f = 0; f < 5; ++f)
          figures[f].push_back(std::array{r.mean_trace, r.final_trace, r.mean_error, r.final_error, r.mean_gospa}[f]);
    std::ostringstream line;
    line << "| " << setting_name(setting) << " | 9 |";
    for (const auto& v : figures) line << ' ' << mean_and_std(v) << " |";
    EXPECT_NE(md.find(line.str() + "\n"), std::string::npos) << line.str() << "\n" << md;
  }
  EXPECT_NE(md.find("9 trials, seeds 4 … 12"), std::string::npos) << md;
}

TEST(TrialsReport, DetectionSettingsAddSwitchesAndDelaysLeavingMissingDelaysOut) {
  // Two associations: known's GOSPA only; gnn's switches, delays (NaN in odd trials) and counts.
  std::mt19937_64 rng(8);
  const auto tracking = [](std::optional<Association> a) { return std::optional<std::optional<Association>>(std::in_place, a); };
  TrialsOptions o{.seed = 1, .trials = 6, .settings = {{Algorithm::greedy, tracking(std::nullopt)}, {Algorithm::greedy, tracking(Association::gnn)}}};
  StoredTrials t{to_json(resolve_scenario("clutter")), o, {}};
  std::vector<double> gospa[2], switches, delays, never;
  for (int trial = 0; trial < o.trials; ++trial)
    for (std::size_t k = 0; k < 2; ++k) {
      TrialRow r{.trial = trial, .seed = 1u + static_cast<unsigned>(trial), .setting = o.settings[k],
                 .mean_gospa = test::uniform(rng, 0.2, 4.0)};
      gospa[k].push_back(r.mean_gospa);
      if (k == 1) {
        r.track_switches = static_cast<int>(rng() % 7);
        r.mean_delay = trial % 2 ? std::numeric_limits<double>::quiet_NaN() : test::uniform(rng, 0.5, 9.0);
        r.never_confirmed = static_cast<int>(rng() % 3);
        switches.push_back(r.track_switches);
        if (!std::isnan(r.mean_delay)) delays.push_back(r.mean_delay);
        never.push_back(r.never_confirmed);
      }
      t.rows.push_back(r);
    }
  const std::string md = trials_summary_markdown(t);
  EXPECT_NE(md.find("| mean GOSPA (m) | track switches | confirmation delay (s) | never confirmed |\n"), std::string::npos) << md;
  EXPECT_NE(md.find(" | " + mean_and_std(gospa[0]) + " | " + mean_and_std({0, 0, 0, 0, 0, 0}) + " | – | " +
                    mean_and_std({0, 0, 0, 0, 0, 0}) + " |\n"),
            std::string::npos)
      << "known: no delay at all\n" << md;
  EXPECT_NE(md.find(" | " + mean_and_std(gospa[1]) + " | " + mean_and_std(switches) + " | " + mean_and_std(delays) + " | " +
                    mean_and_std(never) + " |\n"),
            std::string::npos)
      << "gnn: the delays of the even trials only\n" << md;
  EXPECT_NE(trials_chart_svg(t).find("GOSPA"), std::string::npos);
  EXPECT_EQ(trials_summary_markdown(random_trials(3)).find("track switches"), std::string::npos) << "no detections: no such column";
}

TEST(TrialsReport, FigureDrawsEachSettingsErrorsSorted) {
  for (const int trials : {3, 450}) {
    const StoredTrials t = random_trials(trials);
    const std::string svg = trials_chart_svg(t);
    const auto markers = test::svg_tags(svg, "<use class=\"marker\"");
    EXPECT_EQ(markers.size(), 2u * std::min(trials, 200)) << "at most 200 points per setting";
    std::vector<std::string> legend;
    for (const auto& [attributes, text] : test::svg_texts(svg, "legend")) legend.push_back(text);
    EXPECT_EQ(legend, (std::vector<std::string>{"greedy", "random"}));
    // Within a series the errors increase: the marker's y (pixels, downwards) never grows.
    for (std::size_t s = 0; s < 2; ++s) {
      const std::size_t n = markers.size() / 2;
      for (std::size_t k = s * n + 1; k < (s + 1) * n; ++k)
        EXPECT_LE(std::stod(markers[k].at("y")), std::stod(markers[k - 1].at("y"))) << trials << " trials, point " << k;
    }
  }
}

TEST(TrialsReport, WritesTheFourFiles) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("mrtt-trials-report-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const StoredTrials t = random_trials(2);
  write_trials(dir, t, false);
  for (const std::string& name : trials_report_files()) EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
  EXPECT_EQ(test::slurp(dir / "trials.csv"), trials_files(t).trials_csv);
  EXPECT_EQ(read_trials(dir).rows, t.rows);
  EXPECT_THROW(write_trials(dir, t, false), IoError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrtt
