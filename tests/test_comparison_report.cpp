#include "mrtt/report/comparison_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_support.hpp"

namespace mrtt {
namespace {

namespace fs = std::filesystem;

/// Two algorithms at M = 1 and 2, two trials each; random skipped at M = 2.
StoredComparison small_comparison() {
  StoredComparison c;
  c.options.team_size = 1;
  c.options.target_counts = {1, 2};
  c.options.trials = 2;
  c.options.algorithms = {Algorithm::greedy, Algorithm::random};
  constexpr std::optional<AssignmentStatus> ok = AssignmentStatus::feasible, skipped = std::nullopt;
  const auto row = [](int m, int trial, Algorithm a, double value, std::optional<AssignmentStatus> status,
                      const std::string& note = "") { return ComparisonRow{m, trial, a, value, 0.5, status, note}; };
  c.rows = {row(1, 0, Algorithm::greedy, 1.0, ok), row(1, 0, Algorithm::random, 1.0, ok),
            row(1, 1, Algorithm::greedy, 3.0, ok), row(1, 1, Algorithm::random, 1.0, ok),
            row(2, 0, Algorithm::greedy, 4.0, ok), row(2, 0, Algorithm::random, 0.0, skipped, "too slow"),
            row(2, 1, Algorithm::greedy, 4.0, ok), row(2, 1, Algorithm::random, 0.0, skipped, "too slow")};
  return c;
}

TEST(ComparisonReport, SummaryTablesFollowTheRows) {
  const std::string md = comparison_summary_markdown(small_comparison());
  // mean ± sample std over the trials; skipped where no trial ran
  EXPECT_NE(md.find("| 1 | 2.0000 ± 1.4142 | 1.0000 ± 0.0000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | 4.0000 ± 0.0000 | skipped |"), std::string::npos) << md;
  // the ratio over the M where both ran: M = 1 only
  EXPECT_NE(md.find("| greedy | – | 2.0000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | 0.500000 | – |"), std::string::npos) << "skipped trials have no time:\n" << md;
  EXPECT_NE(md.find("## Skipped\n\n- M = 2, random: too slow\n"), std::string::npos) << "listed once:\n" << md;
}

TEST(ComparisonReport, ChartHasASeriesPerAlgorithmThatRan) {
  const std::string svg = comparison_chart_svg(small_comparison());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("greedy"), std::string::npos);
  EXPECT_NE(svg.find("random"), std::string::npos);
  EXPECT_EQ(svg.find("of the optimum"), std::string::npos) << "no optimum or bound ran, so no guarantee line";
}

TEST(ComparisonReport, MergedShardsReportLikeASingleRun) {
  CompareOptions o = *compare_preset("paper-limited-small");
  o.trials = 3;
  o.algorithms = {Algorithm::greedy, Algorithm::optimal, Algorithm::random};
  const StoredComparison single{o, run_comparison(o)};
  std::vector<StoredComparison> shards;
  for (int k = 0; k < 3; ++k) {
    CompareOptions part = o;
    part.shard = {k, 3};
    shards.push_back({part, run_comparison(part)});
  }
  const StoredComparison merged = merge_comparisons(shards);
  EXPECT_EQ(comparison_chart_svg(merged), comparison_chart_svg(single));
  const std::string summary = comparison_summary_markdown(merged);
  const std::string value_tables = summary.substr(0, summary.find("## Mean seconds"));
  EXPECT_EQ(value_tables, comparison_summary_markdown(single).substr(0, value_tables.size()));
}

/// greedy and robust-optimal at M = 1, two trials, α = 1 and 2 (robust values by hand).
StoredComparison attack_comparison() {
  StoredComparison c;
  c.options.team_size = 2;
  c.options.target_counts = {1};
  c.options.trials = 2;
  c.options.spare_robots = 2;
  c.options.attacks = {1, 2};
  c.options.algorithms = {Algorithm::greedy, Algorithm::robust_optimal};
  const auto row = [](int trial, Algorithm a, int alpha, double value, double robust) {
    ComparisonRow r{1, trial, a, value, 0.5, AssignmentStatus::feasible, ""};
    r.attacks = alpha;
    r.robustness = Robustness{.attacks = alpha, .robust_value = robust, .attack_exact = true, .value_no_failure = value};
    return r;
  };
  c.rows = {row(0, Algorithm::greedy, 1, 4.0, 1.0), row(0, Algorithm::greedy, 2, 4.0, 0.0),
            row(0, Algorithm::robust_optimal, 1, 3.0, 2.0), row(0, Algorithm::robust_optimal, 2, 3.0, 1.0),
            row(1, Algorithm::greedy, 1, 2.0, 1.0), row(1, Algorithm::greedy, 2, 2.0, 0.0),
            row(1, Algorithm::robust_optimal, 1, 2.0, 2.0), row(1, Algorithm::robust_optimal, 2, 2.0, 1.0)};
  return c;
}

TEST(ComparisonReport, FailureSweepsReportTheWorstCasePerAlpha) {
  const StoredComparison c = attack_comparison();
  const std::string md = comparison_summary_markdown(c);
  EXPECT_NE(md.find("N = 2·M + 2 robots"), std::string::npos) << md;
  // mean ± std of the robust value, mean value with no failure, exact share, Σ / Σ greedy's, Σ / Σ robust-optimal's
  EXPECT_NE(md.find("| 1 | greedy | 1.0000 ± 0.0000 | 3.0000 | 100 % | 1.0000 | 0.5000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | robust-optimal | 2.0000 ± 0.0000 | 2.5000 | 100 % | 2.0000 | 1.0000 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 2 | greedy | 0.0000 ± 0.0000 | 3.0000 | 100 % | – | 0.0000 |"), std::string::npos)
      << "no ratio to a reference that is 0:\n" << md;
  EXPECT_EQ(md.find("## Ratios"), std::string::npos) << "the values of different α are not mixed:\n" << md;
  EXPECT_EQ(comparison_report_files(c.options), (std::vector<std::string>{"results.csv", "summary.md", "comparison.svg", "comparison.json"}));
  const fs::path dir = fs::temp_directory_path() / "mrtt-comparison-report-attacks";
  fs::remove_all(dir);
  write_comparison(dir, c, false);
  const std::string svg = test::slurp(dir / "comparison.svg");
  EXPECT_NE(svg.find("failures α"), std::string::npos) << "the worst case against α";
  EXPECT_NE(svg.find("robust-optimal, no failure"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ComparisonReport, WritesTheFourFilesOrNone) {
  const fs::path dir = fs::temp_directory_path() / "mrtt-comparison-report";
  fs::remove_all(dir);
  const StoredComparison c = small_comparison();
  write_comparison(dir / "run", c, false);
  for (const char* file : {"results.csv", "summary.md", "comparison.svg", "comparison.json"})
    EXPECT_TRUE(fs::is_regular_file(dir / "run" / file)) << file;
  EXPECT_EQ(test::slurp(dir / "run" / "summary.md"), comparison_summary_markdown(c));

  fs::create_directories(dir / "occupied");
  std::ofstream(dir / "occupied" / "summary.md") << "mine";
  EXPECT_THROW(write_comparison(dir / "occupied", c, false), std::exception);
  EXPECT_EQ(test::slurp(dir / "occupied" / "summary.md"), "mine");
  EXPECT_FALSE(fs::exists(dir / "occupied" / "results.csv")) << "refused before writing anything";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrtt
