#include "mrtt/experiment/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

#include "mrtt/error.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

CompareOptions small_options() {
  CompareOptions o = *compare_preset("paper-limited-small");
  o.trials = 3;
  return o;
}

/// Everything but the timings.
std::vector<std::tuple<int, int, Algorithm, double, std::optional<AssignmentStatus>, std::string>> results_of(
    const std::vector<ComparisonRow>& rows) {
  std::vector<std::tuple<int, int, Algorithm, double, std::optional<AssignmentStatus>, std::string>> out;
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
      ASSERT_FALSE(r.skipped()) << r.note;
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

TEST(Compare, StatisticIsTheMeanAndSampleStandardDeviation) {
  const std::vector<double> values{1.0, 2.0, 4.0, 9.0};  // mean 4, squares 9 + 4 + 0 + 25
  const Statistic s = statistic_of(values);
  EXPECT_EQ(s.count, 4);
  EXPECT_DOUBLE_EQ(s.mean, 4.0);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(38.0 / 3.0));
  const Statistic one = statistic_of(std::vector{2.5});
  EXPECT_EQ(one.count, 1);
  EXPECT_EQ(one.mean, 2.5);
  EXPECT_EQ(one.std, 0.0) << "no spread from a single value";
  EXPECT_EQ(statistic_of({}).count, 0);
  EXPECT_EQ(statistic_of({}).mean, 0.0);
}

TEST(Compare, ThreadCountDoesNotChangeResults) {
  CompareOptions o = small_options();
  const auto one = results_of(run_comparison(o));
  o.execution.threads = 2;
  EXPECT_EQ(results_of(run_comparison(o)), one);
}

TEST(Compare, AStopRequestEndsTheRunWithTheTrialsDoneSoFar) {
  CompareOptions o = small_options();
  const std::vector<ComparisonRow> all = run_comparison(o);
  std::stop_source stop;
  o.execution.stop = stop.get_token();
  const auto partial = run_comparison(o, [&](int done, int) { if (done == 2) stop.request_stop(); });
  ASSERT_EQ(partial.size(), 2 * o.algorithms.size()) << "one thread: exactly the two trials before the stop";
  EXPECT_EQ(results_of(partial), results_of({all.begin(), all.begin() + static_cast<std::ptrdiff_t>(partial.size())}));
  stop.request_stop();
  EXPECT_TRUE(run_comparison(o).empty());
}

// Issue 30: a stop waited for the trial under way (an exhaustive search of 8·10¹⁰ assignments:
// more than 10 minutes). Two threads: once the quick trial (M = 1) is done the stop is
// requested, and the long one (M = 8, 16 robots in pairs) gives up, leaving no rows.
TEST(Compare, AStopRequestEndsTheTrialsUnderWay) {
  CompareOptions o;
  o.team_size = 2;
  o.target_counts = {1, 8};
  o.trials = 1;
  o.algorithms = {Algorithm::exhaustive};
  o.max_combinations = std::numeric_limits<double>::infinity();
  o.execution.threads = 2;
  std::stop_source stop;
  o.execution.stop = stop.get_token();
  const auto rows = run_comparison(o, [&](int, int) { stop.request_stop(); });
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0].targets, 1);
  EXPECT_EQ(rows[0].status, AssignmentStatus::proven_optimal);
  EXPECT_EQ(shard_trial_count(o), 2u);  // so the run is known to be incomplete
}

TEST(Compare, EveryCountLimitMustBeANumberAboveZero) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), -5.0, 0.0}) {
    CompareOptions o = small_options();
    o.max_combinations = bad;
    EXPECT_THROW(validate(o), InvalidInput);
    o = small_options();
    o.max_removal_sets = bad;
    EXPECT_THROW(validate(o), InvalidInput);
  }
}

TEST(Compare, ShardTrialCountIsTheTrialsOfTheShard) {
  CompareOptions o = small_options();
  o.target_counts = {1, 2, 3};
  o.trials = 4;  // 12 trials
  for (const auto& [shard, count] : std::vector<std::pair<Shard, std::size_t>>{{{0, 1}, 12}, {{0, 5}, 3}, {{1, 5}, 3}, {{2, 5}, 2}, {{4, 5}, 2}}) {
    o.shard = shard;
    std::size_t brute = 0;
    for (int index = 0; index < 12; ++index) brute += index % shard.count == shard.index;
    EXPECT_EQ(shard_trial_count(o), brute);
    EXPECT_EQ(shard_trial_count(o), count);
  }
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

/// gather and greedy over a radio sweep whose second comm range reaches every robot.
CompareOptions radio_options() {
  CompareOptions o;
  o.team_size = 2;
  o.target_counts = {2, 3};
  o.trials = 2;
  o.algorithms = {Algorithm::greedy, Algorithm::gather};
  o.comm_ranges = {2.0, std::numeric_limits<double>::infinity()};
  o.drop_probabilities = {0.0, 0.4};
  return o;
}

/// A row's radio as comparable values.
std::vector<std::tuple<int, int, Algorithm, double, std::int64_t, std::int64_t, int>> radio_of(const std::vector<ComparisonRow>& rows) {
  std::vector<std::tuple<int, int, Algorithm, double, std::int64_t, std::int64_t, int>> out;
  for (const ComparisonRow& r : rows)
    if (r.radio) out.emplace_back(r.targets, r.trial, r.algorithm, r.radio->comm_range, r.network.value().bytes,
                                  r.network.value().evaluations_total, r.network.value().rounds);
  return out;
}

TEST(Compare, DecentralizedAlgorithmsRunOncePerRadioSetting) {
  const CompareOptions o = radio_options();
  ASSERT_EQ(radio_settings(o).size(), 4u);
  EXPECT_EQ(comparison_rows_per_trial(o), 1u + 4u);
  const std::vector<ComparisonRow> rows = run_comparison(o);
  ASSERT_EQ(rows.size(), o.target_counts.size() * o.trials * 5u);
  for (std::size_t k = 0; k < rows.size(); k += 5) {
    const ComparisonRow& greedy = rows[k];
    ASSERT_EQ(greedy.algorithm, Algorithm::greedy);
    EXPECT_FALSE(greedy.radio);
    for (std::size_t s = 0; s < 4; ++s) {
      const ComparisonRow& row = rows[k + 1 + s];
      ASSERT_EQ(row.algorithm, Algorithm::gather);
      ASSERT_TRUE(row.radio);
      EXPECT_EQ(row.radio, radio_settings(o)[s]) << "settings in sweep order, comm range slowest";
      EXPECT_EQ(row.targets, greedy.targets);
      ASSERT_TRUE(row.network);
      EXPECT_LE(row.network->deliveries, row.network->broadcasts * (o.team_size * row.targets - 1));
      if (row.radio->comm_range == std::numeric_limits<double>::infinity()) {
        EXPECT_EQ(row.network->diameter, 1);
      }
    }
    // All-to-all and lossless: gather is exactly the centralized greedy (DESIGN.md §6 "Exactness").
    EXPECT_EQ(rows[k + 3].value, greedy.value);
    EXPECT_EQ(rows[k + 3].network->deliveries, rows[k + 3].network->broadcasts * (o.team_size * greedy.targets - 1));
  }
  CompareOptions threaded = o;
  threaded.execution.threads = 2;
  const std::vector<ComparisonRow> again = run_comparison(threaded);
  EXPECT_EQ(results_of(again), results_of(rows));
  EXPECT_EQ(radio_of(again), radio_of(rows));
  // The centralized algorithms' summary is not mixed with the radio rows.
  EXPECT_FALSE(summarize(rows).statistics.at(2).contains(Algorithm::gather));
}

TEST(Compare, MaxRobotsSkipsAnAlgorithmOnLargerTrials) {
  CompareOptions o = radio_options();
  o.max_robots = {{Algorithm::gather, 4}};
  for (const ComparisonRow& row : run_comparison(o)) {
    if (row.algorithm != Algorithm::gather) continue;
    EXPECT_EQ(row.skipped(), row.targets * o.team_size > 4) << row.targets;
    EXPECT_TRUE(row.radio) << "a skipped decentralized row still names its radio setting";
    EXPECT_EQ(row.network.has_value(), !row.skipped()) << "its accounting, when it ran";
  }
}

TEST(Compare, BadRadioOptionsNameTheirField) {
  const auto where = [](CompareOptions o) {
    return test::where_refused([&] { validate(o); });
  };
  CompareOptions o = radio_options();
  o.comm_ranges = {-1.0};
  EXPECT_EQ(where(o), "comm_ranges");
  o = radio_options();
  o.drop_probabilities = {1.5};
  EXPECT_EQ(where(o), "drop_probabilities");
  o = radio_options();
  o.hop_limits = {0};
  EXPECT_EQ(where(o), "hop_limits");
  o = radio_options();
  o.comm_ranges.clear();
  EXPECT_NE(where(o).find("comm_ranges"), std::string::npos);
  o = radio_options();
  o.max_robots = {{Algorithm::optimal, 0}};
  EXPECT_EQ(where(o), "max_robots");
}

TEST(Compare, DecentralizedPresetsSweepTheRadio) {
  const CompareOptions range = *compare_preset("decentralized-range");
  EXPECT_EQ(range.team_size * range.target_counts.back(), 200);
  EXPECT_GT(range.comm_ranges.size(), 1u);
  const CompareOptions loss = *compare_preset("decentralized-loss");
  EXPECT_EQ(loss.drop_probabilities, (std::vector<double>{0.0, 0.1, 0.3, 0.5, 0.7, 0.9}));
  for (const CompareOptions* o : {&range, &loss}) {
    EXPECT_NO_THROW(validate(*o));
    for (Algorithm a : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction, Algorithm::greedy})
      EXPECT_NE(std::find(o->algorithms.begin(), o->algorithms.end(), a), o->algorithms.end());
  }
  // The paper's presets are as before: no decentralized algorithm, one radio setting.
  for (const char* name : {"paper-sufficient-small", "paper-limited-large"}) {
    const CompareOptions paper = *compare_preset(name);
    EXPECT_EQ(std::count_if(paper.algorithms.begin(), paper.algorithms.end(), is_decentralized), 0) << name;
    EXPECT_EQ(radio_settings(paper).size(), 1u);
  }
}

/// resilient-small with two trials per M.
CompareOptions attack_options() {
  CompareOptions o = *compare_preset("resilient-small");
  o.trials = 2;
  return o;
}

TEST(Compare, ResilientPresetsSweepTheFailures) {
  const CompareOptions small = *compare_preset("resilient-small"), large = *compare_preset("resilient-large");
  for (const CompareOptions* o : {&small, &large}) {
    EXPECT_NO_THROW(validate(*o));
    EXPECT_EQ(o->attacks, (std::vector<int>{1, 2, 3}));
    EXPECT_EQ(o->team_size, 2);
    EXPECT_EQ(o->spare_robots, 2) << "N = 2M + 2";
    EXPECT_EQ(o->algorithms.front(), Algorithm::greedy);
  }
  EXPECT_EQ(small.target_counts, (std::vector<int>{1, 2}));
  EXPECT_NE(std::find(small.algorithms.begin(), small.algorithms.end(), Algorithm::robust_optimal), small.algorithms.end());
  EXPECT_EQ(large.team_size * large.target_counts.back() + large.spare_robots, 100);
  EXPECT_EQ(static_cast<int>(comparison_instance(small, 2, 0).robots.size()), 6);
  for (const std::string& name : compare_preset_names())
    if (!name.starts_with("resilient-")) {
      EXPECT_TRUE(compare_preset(name)->attacks.empty()) << name;
      EXPECT_EQ(compare_preset(name)->spare_robots, 0) << name;
    }
}

TEST(Compare, EveryAlgorithmRunsOncePerAlphaAndReportsItsWorstCase) {
  const CompareOptions o = attack_options();
  ASSERT_EQ(comparison_rows_per_trial(o), o.algorithms.size() * o.attacks.size());
  const std::vector<ComparisonRow> rows = run_comparison(o);
  ASSERT_EQ(rows.size(), o.target_counts.size() * o.trials * comparison_rows_per_trial(o));
  std::map<std::tuple<int, int, int>, double> optimum;  // (M, trial, α) → robust optimum
  for (const ComparisonRow& r : rows)
    if (r.algorithm == Algorithm::robust_optimal) optimum[{r.targets, r.trial, *r.attacks}] = r.robustness->robust_value;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const ComparisonRow& r = rows[k];
    ASSERT_EQ(r.status, AssignmentStatus::feasible) << r.note;
    ASSERT_TRUE(r.attacks && r.robustness);
    EXPECT_EQ(*r.attacks, o.attacks[k % o.attacks.size()]) << "each algorithm's rows in the order of α";
    EXPECT_EQ(r.robustness->attacks, *r.attacks);
    EXPECT_TRUE(r.robustness->attack_exact) << "N <= 6: every removal set is tried";
    EXPECT_NEAR(r.robustness->value_no_failure, r.value, 1e-12 * std::max(1.0, r.value)) << "backups included in both";
    EXPECT_LE(r.robustness->robust_value, r.value + 1e-12);
    EXPECT_GE(optimum.at({r.targets, r.trial, *r.attacks}), r.robustness->robust_value - 1e-9)
        << to_string(r.algorithm) << " above the robust optimum";
  }
  // Greedy's plan does not depend on α; its worst case is robust_value's on that plan.
  for (const ComparisonRow& r : rows)
    if (r.algorithm == Algorithm::greedy) {
      const Instance instance = comparison_instance(o, r.targets, r.trial);
      const Assignment plan = solve(instance).assignment;
      EXPECT_EQ(r.value, plan.value);
      EXPECT_EQ(r.robustness->robust_value, robust_value(instance, {plan}, *r.attacks).value);
    }
  EXPECT_TRUE(summarize(rows).statistics.empty()) << "the rows of each α are the report's, not the summary's";
  CompareOptions threads = o;
  threads.execution.threads = 2;
  threads.target_counts = {1};
  const std::vector<ComparisonRow> first(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(o.trials * comparison_rows_per_trial(o)));
  EXPECT_EQ(results_of(run_comparison(threads)), results_of(first));
}

TEST(Compare, BadFailureOptionsNameTheirField) {
  CompareOptions o = attack_options();
  o.attacks = {1, -1};
  EXPECT_THROW(
      try { validate(o); } catch (const InvalidInput& e) {
        EXPECT_EQ(e.where(), "attacks");
        throw;
      },
      InvalidInput);
  o = attack_options();
  o.spare_robots = -1;
  EXPECT_THROW(validate(o), InvalidInput);
}

}  // namespace
}  // namespace mrtt
