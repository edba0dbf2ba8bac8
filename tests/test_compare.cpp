#include "mrtt/experiment/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "mrtt/error.hpp"

namespace mrtt {
namespace {

CompareOptions small_options() {
  CompareOptions o = *compare_preset("paper-limited-small");
  o.trials = 3;
  return o;
}

/// Everything but the timings.
std::vector<std::tuple<int, int, Algorithm, double, std::string, std::string>> results_of(const std::vector<ComparisonRow>& rows) {
  std::vector<std::tuple<int, int, Algorithm, double, std::string, std::string>> out;
  for (const ComparisonRow& r : rows) out.emplace_back(r.targets, r.trial, r.algorithm, r.value, r.status, r.note);
  return out;
}


TEST(Compare, PresetsAreThePapers) {
  for (const std::string& name : compare_preset_names()) ASSERT_TRUE(compare_preset(name)) << name;
  EXPECT_EQ(compare_preset("paper-sufficient-large")->target_counts.back(), 50);
  EXPECT_EQ(compare_preset("paper-limited-large")->team_size, 2);
  EXPECT_EQ(compare_preset("paper-limited-large")->target_counts.back(), 25);
  EXPECT_FALSE(compare_preset("paper-limited-large")->algorithms.empty());
  EXPECT_FALSE(compare_preset("nope"));
}

TEST(Compare, ValuesAreConsistentAcrossAlgorithms) {
  for (const std::string preset : {"paper-sufficient-small", "paper-limited-small"}) {
    CompareOptions o = *compare_preset(preset);
    o.trials = 2;
    const std::vector<ComparisonRow> rows = run_comparison(o);
    ASSERT_EQ(rows.size(), o.target_counts.size() * 2 * o.algorithms.size());
    std::map<std::pair<int, int>, std::map<Algorithm, double>> value;
    for (const ComparisonRow& r : rows) {
      ASSERT_NE(r.status, "skipped") << r.note;
      value[{r.targets, r.trial}][r.algorithm] = r.value;
    }
    const double n = o.team_size;
    for (const auto& [key, v] : value) {
      const double best = v.at(Algorithm::optimal), tolerance = 1e-9 * std::max(1.0, best);
      EXPECT_NEAR(v.at(Algorithm::exhaustive), best, tolerance);
      EXPECT_GE(best, v.at(Algorithm::greedy) - tolerance);
      EXPECT_GE(v.at(Algorithm::greedy), best / (n + 1) - tolerance);
      EXPECT_GE(best, v.at(Algorithm::random) - tolerance);
      EXPECT_GE(v.at(Algorithm::lp_bound), best - tolerance);
      EXPECT_GE(v.at(Algorithm::relaxed_hungarian), best - tolerance);
    }
  }
}

TEST(Compare, SummaryStatisticsAndRatiosFollowTheirDefinitions) {
  const std::vector<ComparisonRow> rows = run_comparison(small_options());
  const ComparisonSummary summary = summarize(rows);
  std::map<int, std::vector<double>> greedy, optimal;
  for (const ComparisonRow& r : rows) {
    if (r.algorithm == Algorithm::greedy) greedy[r.targets].push_back(r.value);
    if (r.algorithm == Algorithm::optimal) optimal[r.targets].push_back(r.value);
  }
  double ratio_sum = 0.0;
  for (const auto& [m, g] : greedy) {
    const double mean_g = (g[0] + g[1] + g[2]) / 3, mean_o = (optimal[m][0] + optimal[m][1] + optimal[m][2]) / 3;
    double var = 0.0;
    for (double x : g) var += (x - mean_g) * (x - mean_g) / 2;
    const Statistic& s = summary.statistics.at(m).at(Algorithm::greedy);
    EXPECT_NEAR(s.mean, mean_g, 1e-12);
    EXPECT_NEAR(s.std, std::sqrt(var), 1e-12);
    EXPECT_EQ(s.count, 3);
    ratio_sum += mean_g / mean_o;
  }
  EXPECT_NEAR(summary.ratio.at(Algorithm::greedy).at(Algorithm::optimal), ratio_sum / static_cast<double>(greedy.size()), 1e-12);
}

TEST(Compare, ThreadCountDoesNotChangeResults) {
  CompareOptions o = small_options();
  const auto one = results_of(run_comparison(o));
  o.threads = 2;
  EXPECT_EQ(results_of(run_comparison(o)), one);
}

TEST(Compare, AStopRequestEndsTheRunWithTheTrialsDoneSoFar) {
  const CompareOptions o = small_options();
  const std::vector<ComparisonRow> all = run_comparison(o);
  std::stop_source stop;
  const auto partial = run_comparison(o, [&](int done, int) { if (done == 2) stop.request_stop(); }, stop.get_token());
  ASSERT_EQ(partial.size(), 2 * o.algorithms.size()) << "one thread: exactly the two trials before the stop";
  EXPECT_EQ(results_of(partial), results_of({all.begin(), all.begin() + static_cast<std::ptrdiff_t>(partial.size())}));
  stop.request_stop();
  EXPECT_TRUE(run_comparison(o, {}, stop.get_token()).empty());
}

TEST(Compare, BadOptionsAreRejected) {
  CompareOptions o = small_options();
  o.shard = {3, 3};
  EXPECT_THROW(run_comparison(o), InvalidInput);
  o = small_options();
  o.target_counts = {};
  EXPECT_THROW(run_comparison(o), InvalidInput);
  o = small_options();
  o.trials = 0;
  EXPECT_THROW(run_comparison(o), InvalidInput);
  o = small_options();
  o.algorithms = {};
  EXPECT_THROW(run_comparison(o), InvalidInput);
}

TEST(Compare, InstancesDependOnlyOnSeedTargetsAndTrial) {
  const CompareOptions o = small_options();
  const Instance a = comparison_instance(o, 3, 1), b = comparison_instance(o, 3, 1), c = comparison_instance(o, 3, 2);
  EXPECT_EQ(a.robots[0].pose.x, b.robots[0].pose.x);
  EXPECT_NE(a.robots[0].pose.x, c.robots[0].pose.x);
  EXPECT_EQ(a.robots.size(), 6u);
  EXPECT_EQ(a.robots[0].sensor, SensorKind::range);
}

}  // namespace
}  // namespace mrtt
