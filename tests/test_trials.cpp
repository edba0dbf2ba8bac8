// Closed-loop statistics (experiment/trials.hpp): each row against a single run with its seed,
// thread counts, shards, the stop request and the refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "mrtt/experiment/trials.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

// Robots placed at random: every seed places them anew, as `mrtt simulate --seed` does.
constexpr const char* kPlacedAtRandom = R"(
name: placed
world: {width: 12, height: 12}
steps: 30
robots: {count: 3, sensor: [range_bearing, range]}
targets:
  - {motion: circular, center: [6, 6], turn_rate: 0.2, speed: 0.8}
  - {motion: constant_velocity, position: [2, 9], velocity: [0.2, -0.1]}
)";

TrialScenario placed_at_random() {
  return [](std::uint64_t seed, const TrialSetting& setting) {
    return parse_scenario(kPlacedAtRandom, "placed.yaml", {.seed = seed, .algorithm = setting.algorithm});
  };
}

TrialsOptions small_options() {
  return {.seed = 5, .trials = 4, .settings = {{Algorithm::greedy}, {Algorithm::random}}};
}

TEST(Trials, EachRowIsTheSummaryOfASingleRunWithItsSeed) {
  const TrialsOptions o = small_options();
  const std::vector<TrialRow> rows = run_trials(placed_at_random(), o);
  ASSERT_EQ(rows.size(), 8u);
  std::size_t r = 0;
  for (int t = 0; t < o.trials; ++t)
    for (const TrialSetting& setting : o.settings) {
      // The oracle: the scenario parsed with this seed and algorithm, simulated whole and summarised.
      const Scenario scenario =
          parse_scenario(kPlacedAtRandom, "placed.yaml", {.seed = 5u + static_cast<unsigned>(t), .algorithm = setting.algorithm});
      const SimulationSummary single = summarize(simulate(scenario));
      const TrialRow& row = rows[r++];
      EXPECT_EQ(row.trial, t);
      EXPECT_EQ(row.seed, 5u + static_cast<unsigned>(t));
      EXPECT_EQ(row.setting, setting);
      EXPECT_EQ(row.mean_trace, single.mean_trace) << "bit for bit";
      EXPECT_EQ(row.final_trace, single.final_trace);
      EXPECT_EQ(row.mean_error, single.mean_error);
      EXPECT_EQ(row.final_error, single.final_error);
    }
  // The seeds differ in their runs, and the two algorithms in theirs.
  EXPECT_NE(rows[0].mean_error, rows[2].mean_error);
  EXPECT_NE(rows[0].mean_error, rows[1].mean_error);
}

// Detections with a target born at 3 s: GOSPA, switches and its confirmation delay per trial.
constexpr const char* kFound = R"(
name: found
world: {width: 20, height: 20, detection_probability: 0.9, clutter_rate: 1}
steps: 30
measure: region
sensing: {max_range: 12}
robots: {count: 4, sensor: range_bearing}
targets:
  - {motion: circular, center: [6, 6], turn_rate: 0.2, speed: 0.5}
  - {motion: random_walk, position: [14, 12], process_noise: 0.001, birth: 3}
tracker: {association: gnn, confirm: [2, 3]}
)";

TEST(Trials, EachAssociationsRowIsTheSummaryOfASingleRunGospaAndDelaysIncluded) {
  const auto scenario_of = [](const char* yaml) -> TrialScenario {
    return [yaml](std::uint64_t seed, const TrialSetting& setting) {
      return parse_scenario(yaml, "s.yaml", {.seed = seed, .algorithm = setting.algorithm, .association = setting.association});
    };
  };
  const auto tracking = [](std::optional<Association> a) { return std::optional<std::optional<Association>>(std::in_place, a); };
  for (const auto& [yaml, associations] :
       {std::pair{kFound, std::vector<std::optional<Association>>{Association::gnn, Association::jpda}},
        std::pair{kPlacedAtRandom, std::vector<std::optional<Association>>{std::nullopt, Association::gnn}}}) {
    const Scenario first = scenario_of(yaml)(3, {});
    TrialsOptions o{.seed = 3, .trials = 3, .settings = trial_settings(first, {}, associations)};
    ASSERT_EQ(o.settings.size(), associations.size());
    for (std::size_t k = 0; k < associations.size(); ++k) {
      EXPECT_EQ(o.settings[k].algorithm, first.tracker.algorithm);
      EXPECT_EQ(o.settings[k].association, tracking(associations[k]));
    }
    const std::vector<TrialRow> rows = run_trials(scenario_of(yaml), o);
    ASSERT_EQ(rows.size(), 3 * associations.size());
    for (const TrialRow& row : rows) {
      const SimulationSummary single = summarize(simulate(scenario_of(yaml)(row.seed, row.setting)));
      EXPECT_EQ(row.mean_gospa, single.mean_gospa) << "bit for bit";
      EXPECT_GT(row.mean_gospa, 0.0);
      EXPECT_EQ(row.mean_error, single.mean_error);
      EXPECT_EQ(row.track_switches, single.track_switches);
      EXPECT_EQ(row.never_confirmed, single.never_confirmed);
      if (yaml == kFound && single.never_confirmed == 0) {
        ASSERT_EQ(single.confirmation_delays.size(), 1u) << "the target born at 3 s";
        EXPECT_EQ(row.mean_delay, single.confirmation_delays[0]);
      } else if (yaml == kPlacedAtRandom) {
        EXPECT_TRUE(std::isnan(row.mean_delay)) << "no target appears after the start";
      }
    }
  }
  // Both lists: algorithms outer.
  const std::vector<TrialSetting> both =
      trial_settings(scenario_of(kFound)(1, {}), std::vector{Algorithm::greedy, Algorithm::random},
                     std::vector<std::optional<Association>>{Association::jpda, std::nullopt});
  const std::vector<TrialSetting> expected{{Algorithm::greedy, tracking(Association::jpda)}, {Algorithm::greedy, tracking(std::nullopt)},
                                           {Algorithm::random, tracking(Association::jpda)}, {Algorithm::random, tracking(std::nullopt)}};
  EXPECT_EQ(both, expected);
}

TEST(Trials, ASettingOfNoneRunsTheScenarioAsGiven) {
  TrialsOptions o{.seed = 2, .trials = 1};
  const TrialRow row = run_trials(placed_at_random(), o).at(0);
  EXPECT_FALSE(row.setting.algorithm);
  EXPECT_EQ(row.mean_error, summarize(simulate(parse_scenario(kPlacedAtRandom, "placed.yaml", {.seed = 2}))).mean_error);
}

TEST(Trials, ThreadCountDoesNotChangeResults) {
  TrialsOptions o = small_options();
  const std::vector<TrialRow> one = run_trials(placed_at_random(), o);
  o.execution.threads = 2;
  EXPECT_EQ(run_trials(placed_at_random(), o), one);
}

TEST(Trials, ShardsTogetherAreTheWholeRun) {
  TrialsOptions o = small_options();
  o.trials = 5;
  const std::vector<TrialRow> whole = run_trials(placed_at_random(), o);
  std::vector<TrialRow> merged;
  for (int k = 0; k < 3; ++k) {
    o.shard = {k, 3};
    const std::vector<TrialRow> part = run_trials(placed_at_random(), o);
    EXPECT_EQ(part.size(), shard_trial_count(o) * o.settings.size()) << k;
    for (const TrialRow& row : part) EXPECT_EQ(row.trial % 3, k);
    merged.insert(merged.end(), part.begin(), part.end());
  }
  sort_trial_rows(merged, o.settings);
  EXPECT_EQ(merged, whole);
}

TEST(Trials, AStopRequestLeavesOnlyTheTrialsDone) {
  TrialsOptions o = small_options();
  const std::vector<TrialRow> all = run_trials(placed_at_random(), o);
  std::stop_source stop;
  o.execution.stop = stop.get_token();
  const auto partial = run_trials(placed_at_random(), o, [&](int done, int) { if (done == 2) stop.request_stop(); });
  ASSERT_EQ(partial.size(), 4u) << "one thread: exactly the two trials before the stop, each in both settings";
  EXPECT_EQ(partial, std::vector<TrialRow>(all.begin(), all.begin() + 4));
  EXPECT_TRUE(run_trials(placed_at_random(), o).empty());
}

TEST(Trials, ShardTrialCountIsTheTrialsOfTheShard) {
  for (int trials : {1, 2, 7, 9})
    for (int count : {1, 2, 3, 10}) {
      std::size_t total = 0;
      for (int index = 0; index < count; ++index) {
        TrialsOptions o{.trials = trials, .shard = {index, count}};
        std::size_t expected = 0;
        for (int t = 0; t < trials; ++t) expected += t % count == index;
        EXPECT_EQ(shard_trial_count(o), expected) << trials << " " << index << "/" << count;
        total += expected;
      }
      EXPECT_EQ(total, static_cast<std::size_t>(trials));
    }
  // A shard count near INT_MAX: one trial, not an index wrapped round.
  const TrialsOptions huge{.trials = 3, .shard = {0, std::numeric_limits<int>::max()}};
  EXPECT_EQ(run_trials(placed_at_random(), huge).size(), 1u);
}

TEST(Trials, BadOptionsAreRefusedNamingTheField) {
  const auto refused = [](TrialsOptions o) { return test::where_refused([&] { validate(o); }); };
  EXPECT_EQ(refused({.trials = 0}), "trials");
  EXPECT_EQ(refused({.trials = -3}), "trials");
  EXPECT_EQ(refused({.trials = max_trials + 1}), "trials");
  EXPECT_EQ(refused({.trials = max_trials}), "accepted");
  EXPECT_EQ(refused({.settings = {}}), "settings");
  EXPECT_EQ(refused({.settings = {{Algorithm::greedy}, {Algorithm::random}, {Algorithm::greedy}}}), "settings[2]");
  for (const Shard bad : {Shard{-1, 3}, Shard{3, 3}, Shard{0, 0}, Shard{1, -2}})
    EXPECT_EQ(refused({.shard = bad}), "shard") << bad.index << "/" << bad.count;
  EXPECT_EQ(refused({.execution = {.threads = 0}}), "threads");
  // run_trials refuses before running anything.
  bool called = false;
  const TrialScenario counted = [&](std::uint64_t, const TrialSetting&) {
    called = true;
    return Scenario{};
  };
  EXPECT_EQ(test::where_refused([&] { run_trials(counted, {.trials = 0}); }), "trials");
  EXPECT_FALSE(called);
}

TEST(Trials, AFailingTrialIsNamedInTheError) {
  // A filter driven out of the representable range (docs/robustness.md: a target out of every
  // robot's reach, its prediction growing without bound): the step's SolverError, with the trial
  // and its seed first.
  const TrialScenario diverging = [](std::uint64_t seed, const TrialSetting&) {
    return parse_scenario(R"(
steps: 200
sensing: {max_range: 5}
robots: [{pose: [0, 0, 0]}]
targets:
  - {motion: random_walk, position: [1, 1]}
  - {motion: random_walk, position: [100, 100], process_noise: 1e306}
tracker: {team_size: 1}
)",
                          "diverging.yaml", {.seed = seed});
  };
  try {
    run_trials(diverging, {.seed = 7, .trials = 2, .shard = {1, 2}});
    FAIL() << "accepted";
  } catch (const SolverError& error) {
    EXPECT_EQ(std::string(error.what()).rfind("trial 1 (seed 8): step ", 0), 0u) << error.what();
  }
}

}  // namespace
}  // namespace mrtt
