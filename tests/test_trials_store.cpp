// The store of `mrtt simulate --trials` (format/trials_store.hpp): exact round trips, the merge of
// shards into a single run's files, and shard files that are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/format/trials_store.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

namespace fs = std::filesystem;

/// What a run of `options` stores, its figures random doubles of every magnitude (not a
/// simulation: the store must keep any double exactly).
StoredTrials stored(const TrialsOptions& options, std::uint64_t draw = 1) {
  std::mt19937_64 rng(draw);
  std::uniform_real_distribution<double> exponent(-300.0, 300.0), mantissa(0.0, 1.0);
  const auto figure = [&] { return mantissa(rng) * std::pow(10.0, exponent(rng)); };
  StoredTrials t{to_json(resolve_scenario("paper-sufficient", {.seed = options.seed})), options, {}};
  for (std::int64_t trial = options.shard.index; trial < options.trials; trial += options.shard.count)
    for (const TrialSetting& setting : options.settings)
      t.rows.push_back({.trial = static_cast<int>(trial),
                        .seed = options.seed + static_cast<std::uint64_t>(trial),
                        .setting = setting,
                        .mean_trace = figure(),
                        .final_trace = 0.1 + 0.2,
                        .mean_error = figure(),
                        .final_error = std::numeric_limits<double>::denorm_min(),
                        .mean_gospa = figure(),
                        .track_switches = static_cast<int>(rng() % 1000),
                        .mean_delay = trial % 2 ? figure() : std::numeric_limits<double>::quiet_NaN(),
                        .never_confirmed = static_cast<int>(rng() % 10)});
  return t;
}

/// tracker.association set to `association` (none: known).
std::optional<std::optional<Association>> tracking(std::optional<Association> association) {
  return std::optional<std::optional<Association>>(std::in_place, association);
}

TrialsOptions options() {
  return {.seed = 11,
          .trials = 7,
          .settings = {{Algorithm::greedy, tracking(Association::gnn)}, {}, {Algorithm::random, tracking(std::nullopt)}}};
}

StoredTrials parsed(const StoredTrials& t) {
  const TrialsFiles files = trials_files(t);
  return parse_trials(files.options_json, "trials.json", files.trials_csv, "trials.csv");
}

TEST(TrialsStore, WritesAndReadsBackTheSameTrials) {
  const StoredTrials t = stored(options());
  const StoredTrials back = parsed(t);
  EXPECT_EQ(back.rows, t.rows) << "every double exactly";
  EXPECT_EQ(back.scenario_json, t.scenario_json);
  EXPECT_EQ(back.options.seed, 11u);
  EXPECT_EQ(back.options.trials, 7);
  EXPECT_EQ(back.options.settings, t.options.settings);
  EXPECT_EQ(trials_files(back).options_json, trials_files(t).options_json);
  EXPECT_EQ(trials_files(back).trials_csv, trials_files(t).trials_csv);
  const std::string csv = trials_files(t).trials_csv;
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "trial,seed,algorithm,association,mean_trace,final_trace,mean_error,final_error,mean_gospa,track_switches,"
            "mean_delay,never_confirmed");
  EXPECT_NE(csv.find("\n1,12,,,"), std::string::npos) << "a setting of none: the algorithm and association columns empty\n" << csv;
  EXPECT_NE(csv.find("\n0,11,greedy,gnn,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,11,random,known,"), std::string::npos) << "known is a setting, not the scenario's own\n" << csv;
  EXPECT_TRUE(std::isnan(back.rows[0].mean_delay)) << "no delay (NaN) is an empty field, read back as NaN";

  StoredTrials broken = t;
  broken.scenario_json = "{\"name\":";
  EXPECT_EQ(test::where_refused([&] { trials_files(broken); }), "scenario_json");

  const fs::path dir = fs::temp_directory_path() / ("mrtt-trials-store-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_trials_store(dir, t, false);
  EXPECT_EQ(read_trials(dir).rows, t.rows);
  EXPECT_THROW(write_trials_store(dir, t, false), IoError);
  fs::remove_all(dir);
}

TEST(TrialsStore, ShardsMergedEqualASingleRun) {
  const StoredTrials whole = stored(options());
  std::vector<StoredTrials> shards;
  for (int k : {2, 0, 1}) {  // in any order
    TrialsOptions o = options();
    o.shard = {k, 3};
    StoredTrials shard = parsed(whole);
    shard.options.shard = o.shard;
    std::erase_if(shard.rows, [&](const TrialRow& r) { return r.trial % 3 != k; });
    shards.push_back(parsed(shard));  // each shard as read back from its files
  }
  const StoredTrials merged = merge_trials(shards);
  EXPECT_EQ(trials_files(merged).trials_csv, trials_files(whole).trials_csv);
  EXPECT_EQ(trials_files(merged).options_json, trials_files(whole).options_json);

  const auto refusal = [&](std::vector<StoredTrials> parts) { return test::refusal_message([&] { merge_trials(parts); }); };
  EXPECT_EQ(refusal({shards[0], shards[1]}), "shards: shard 1/3 is missing");
  EXPECT_EQ(refusal({shards[0], shards[1], shards[0]}), "shards: shard 2/3 given twice");
  EXPECT_EQ(refusal({}), "shards: none given");
  StoredTrials other_scenario = shards[1];
  other_scenario.scenario_json = to_json(resolve_scenario("paper-limited", {.seed = 11}));
  EXPECT_EQ(refusal({shards[0], other_scenario, shards[2]}), "shards: shard 2/3 and shard 0/3 are of different runs: the scenario differ");
  StoredTrials other_settings = shards[2];
  other_settings.options.settings.pop_back();
  EXPECT_EQ(refusal({shards[0], shards[1], other_settings}),
            "shards: shard 2/3 and shard 1/3 are of different runs: the seed, trials or settings differ");
  StoredTrials other_split = shards[1];
  other_split.options.shard = {0, 2};
  EXPECT_EQ(refusal({shards[0], other_split}), "shards: of different splits: shard 2/3 and shard 0/2");
}

TEST(TrialsStore, BadShardFilesAreRefusedNamingFileAndField) {
  TrialsOptions o = options();
  o.shard = {1, 2};
  const TrialsFiles good = trials_files(stored(o));
  const auto csv_refused = [&](const std::string& csv) {
    return test::refusal_message([&] { parse_trials(good.options_json, "s/trials.json", csv, "s/trials.csv"); });
  };
  const auto json_refused = [&](const std::string& json) {
    return test::refusal_message([&] { parse_trials(json, "s/trials.json", good.trials_csv, "s/trials.csv"); });
  };
  // The first `from` after `after` replaced by `to`.
  const auto replaced = [](std::string text, const std::string& from, const std::string& to, const std::string& after = "") {
    const auto at = text.find(from, text.find(after));
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  EXPECT_EQ(csv_refused(good.trials_csv), "accepted");
  EXPECT_EQ(csv_refused("trial,seed\n"), "s/trials.csv:1: not a trials.csv header (expected "
                                         "trial,seed,algorithm,association,mean_trace,final_trace,mean_error,final_error,"
                                         "mean_gospa,track_switches,mean_delay,never_confirmed)");
  const std::string first_row = good.trials_csv.substr(0, good.trials_csv.find('\n', good.trials_csv.find('\n') + 1) + 1);
  EXPECT_EQ(csv_refused(first_row), "s/trials.csv: 1 rows, but shard 1/2 of these trials has 3 trials of 3 settings");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, "\n1,12,greedy,", "\n1,13,greedy,")),
            "s/trials.csv:2: expected the row of trial 1 (seed 12), greedy, gnn here");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, "\n1,12,,", "\n1,12,random,")),
            "s/trials.csv:3: expected the row of trial 1 (seed 12), as given here");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, "\n1,12,greedy,", "\n1,12,magic,")),
            "s/trials.csv:2: algorithm: unknown algorithm \"magic\"");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, "\n1,12,greedy,gnn,", "\n1,12,greedy,magic,")),
            "s/trials.csv:2: association: unknown association \"magic\" (expected known, gnn or jpda)");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, ",0.30000000000000004,", ",nan,")),
            "s/trials.csv:2: final_trace: expected a finite number, got \"nan\"");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, first_row, first_row.substr(0, first_row.size() - 1) + ",1\n")),
            "s/trials.csv:2: expected 12 comma-separated fields");
  EXPECT_EQ(csv_refused(replaced(good.trials_csv, "\n1,12,greedy,", "\n1,12\n")), "s/trials.csv:2: expected 12 comma-separated fields");

  EXPECT_EQ(json_refused(replaced(good.options_json, "\"trials\": 7", "\"trials\": 0")),
            "s/trials.json: trials: must be between 1 and 100000, got 0");
  EXPECT_EQ(json_refused(replaced(good.options_json, "\"trials\": 7", "\"trials\": 7.5")), "s/trials.json: trials: expected an integer");
  const std::string settings = "\"settings\"";  // past the scenario's own tracker.algorithm
  EXPECT_EQ(json_refused(replaced(good.options_json, "\"algorithm\": \"greedy\"", "\"algorithm\": \"magic\"", settings)).substr(0, 48),
            "s/trials.json: settings[0].algorithm: unknown al");
  EXPECT_EQ(json_refused(replaced(good.options_json, "\"algorithm\": \"greedy\"", "\"speed\": 1", settings)),
            "s/trials.json: settings[0].speed: unknown key");
  EXPECT_EQ(json_refused(replaced(replaced(good.options_json, "\"algorithm\": \"random\"", "\"algorithm\": \"greedy\"", settings),
                                  "\"association\": \"known\"", "\"association\": \"gnn\"", settings)),
            "s/trials.json: settings[2]: given twice");
  EXPECT_EQ(json_refused(replaced(good.options_json, "\"association\": \"gnn\"", "\"association\": \"psychic\"", settings))
                .substr(0, 50),
            "s/trials.json: settings[0].association: unknown as");
  EXPECT_EQ(json_refused(replaced(good.options_json, "\"seed\": 11,\n \"trials\"", "\"seed\": -1,\n \"trials\"")).substr(0, 21),
            "s/trials.json: seed: ");
  // 1/2 as 2/2 and as 1/0: refused, never a division by zero.
  const std::string shard = good.options_json.substr(good.options_json.find("\"shard\""));
  EXPECT_EQ(json_refused(replaced(good.options_json, shard, "\"shard\": [2, 2]\n}\n")),
            "s/trials.json: shard: expected i/k with 0 <= i < k, got 2/2");
  EXPECT_EQ(json_refused(replaced(good.options_json, shard, "\"shard\": [1, 0]\n}\n")),
            "s/trials.json: shard: expected i/k with 0 <= i < k, got 1/0");
  EXPECT_EQ(json_refused("{\n \"scenario\": 3" + good.options_json.substr(good.options_json.find(",\n \"seed\""))),
            "s/trials.json: scenario: expected an object (a scenario)");
}

}  // namespace
}  // namespace mrtt
