#pragma once
/// Closed-loop statistics (`mrtt simulate --trials K`): one scenario run on the seeds seed … seed + K − 1
/// in each of a list of settings, each run reduced to its summary as it goes.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/execution_settings.hpp"
#include "mrtt/experiment/compare.hpp"
#include "mrtt/sim/scenario.hpp"

namespace mrtt {

/// What one setting of the trials changes in the scenario; none: as the scenario gives it.
struct TrialSetting {
  std::optional<Algorithm> algorithm{};
  /// tracker.association (an inner none: known, the labelled measurements).
  std::optional<std::optional<Association>> association{};
  bool operator==(const TrialSetting&) const = default;
};

/// One setting per algorithm and association, algorithms outer, each list in its order; an empty
/// list: the scenario's own (so that every row names the algorithm and association it ran).
std::vector<TrialSetting> trial_settings(const Scenario& scenario, std::span<const Algorithm> algorithms,
                                         std::span<const std::optional<Association>> associations = {});

/// The scenario of one trial: the user's scenario with `seed` and the setting applied, as a
/// single `mrtt simulate --seed SEED` of it would run (robots given as a count are placed with
/// that seed). format/scenario_yaml.hpp's seeded_scenarios makes one from a scenario file.
using TrialScenario = std::function<Scenario(std::uint64_t seed, const TrialSetting& setting)>;

/// The most trials one run takes: 10⁵ (a shard's slice of them is what runs).
inline constexpr int max_trials = 100000;

struct TrialsOptions {
  std::uint64_t seed = 1;  ///< trial t runs seed + t (modulo 2⁶⁴)
  int trials = 10;         ///< K, in [1, max_trials]
  std::vector<TrialSetting> settings{TrialSetting{}};  ///< every trial runs once in each, in this order
  Shard shard{};           ///< the trials t ≡ index (mod count), as `mrtt compare --shard` splits its trials
  /// Its threads run trials in parallel, each trial on one thread (results do not depend on them),
  /// and share max_memory_bytes; max_evaluations is each step's, as in a single run. Once the stop
  /// is requested no new trial starts and the trials under way give up; they leave no rows.
  ExecutionSettings execution{};
};

/// Throws InvalidInput naming the field (`trials`, `settings`, `shard`) unless run_trials can run
/// these options.
void validate(const TrialsOptions& options);

/// The trials of this shard (all K for the default shard): what a run that was not stopped has
/// rows of, once per setting.
std::size_t shard_trial_count(const TrialsOptions& options);

/// One trial in one setting: the deterministic figures of its SimulationSummary (no timings).
struct TrialRow {
  int trial = 0;            ///< t in [0, K)
  std::uint64_t seed = 0;   ///< seed + t
  TrialSetting setting{};
  double mean_trace = 0.0, final_trace = 0.0;
  double mean_error = 0.0, final_error = 0.0;  ///< err_T, as summarize() reports it
  /// GOSPA, track switches and confirmation delays, as summarize() reports them; mean_delay is
  /// NaN when no target appeared after the start.
  double mean_gospa = 0.0;
  int track_switches = 0;
  double mean_delay = std::numeric_limits<double>::quiet_NaN();
  int never_confirmed = 0;
  bool operator==(const TrialRow& other) const;
};

/// Runs this shard's trials (all of them for the default shard), each trial's settings one after
/// another on one thread, up to options.execution.threads trials at a time; a trial keeps only its
/// summaries, never its step records. Rows ordered by (trial, setting order). `progress(done,
/// total)` is called after each trial, from one thread at a time. A trial whose scenario or run
/// fails ends the whole run with that error (InvalidInput, SolverError, LimitExceeded, ...).
std::vector<TrialRow> run_trials(const TrialScenario& scenario_of, const TrialsOptions& options,
                                 const std::function<void(int, int)>& progress = {});

/// Orders rows by (trial, position of the setting in `settings`).
void sort_trial_rows(std::vector<TrialRow>& rows, const std::vector<TrialSetting>& settings);

}  // namespace mrtt
