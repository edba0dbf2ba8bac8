#include "mrtt/experiment/trials.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/sim/simulator.hpp"
#include "experiment/trial_execution.hpp"
#include "parallel.hpp"

namespace mrtt {

void validate(const TrialsOptions& o) {
  if (o.trials < 1 || o.trials > max_trials)
    throw InvalidInput("trials", "must be between 1 and " + std::to_string(max_trials) + ", got " + std::to_string(o.trials));
  if (o.settings.empty()) throw InvalidInput("settings", "no settings");
  for (std::size_t k = 0; k < o.settings.size(); ++k)
    if (std::find(o.settings.begin(), o.settings.begin() + static_cast<std::ptrdiff_t>(k), o.settings[k]) !=
        o.settings.begin() + static_cast<std::ptrdiff_t>(k))
      throw InvalidInput("settings[" + std::to_string(k) + "]", "given twice");
  if (o.shard.count < 1 || o.shard.index < 0 || o.shard.index >= o.shard.count)
    throw InvalidInput("shard", "expected i/k with 0 <= i < k, got " + std::to_string(o.shard.index) + "/" +
                                    std::to_string(o.shard.count));
  validate(o.execution);
}

std::vector<TrialSetting> trial_settings(const Scenario& scenario, std::span<const Algorithm> algorithms,
                                         std::span<const std::optional<Association>> associations) {
  const std::vector<Algorithm> own_algorithm{scenario.tracker.algorithm};
  const std::vector<std::optional<Association>> own_association{scenario.tracker.association};
  std::vector<TrialSetting> settings;
  for (const Algorithm a : algorithms.empty() ? std::span<const Algorithm>(own_algorithm) : algorithms)
    for (const std::optional<Association>& tracking :
         associations.empty() ? std::span<const std::optional<Association>>(own_association) : associations)
      settings.push_back({a, std::optional<std::optional<Association>>(std::in_place, tracking)});
  return settings;
}

bool TrialRow::operator==(const TrialRow& o) const {
  const auto same = [](double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); };
  return trial == o.trial && seed == o.seed && setting == o.setting && mean_trace == o.mean_trace &&
         final_trace == o.final_trace && mean_error == o.mean_error && final_error == o.final_error &&
         mean_gospa == o.mean_gospa && track_switches == o.track_switches && same(mean_delay, o.mean_delay) &&
         never_confirmed == o.never_confirmed;
}

std::size_t shard_trial_count(const TrialsOptions& o) {
  const auto all = static_cast<std::size_t>(std::max(o.trials, 0)), index = static_cast<std::size_t>(std::max(o.shard.index, 0)),
             count = static_cast<std::size_t>(std::max(o.shard.count, 1));
  return all > index ? (all - index + count - 1) / count : 0;
}

namespace {

/// The error being handled, a solver's failure or a refusal with the trial it ended named first
/// (keeping its class and a refusal's numbers); any other as it is.
[[noreturn]] void rethrow_in_trial(const std::string& trial) {
  try {
    throw;
  } catch (const SolverError& error) {
    throw SolverError(trial + ": " + error.what());
  } catch (const LimitExceeded& error) {
    throw LimitExceeded(error.kind(), error.needed(), error.limit(), trial + ": " + error.what());
  }
}

/// One run of a trial's scenario, summarised step by step: its records are dropped as they come.
TrialRow run_one(const Scenario& scenario, const SimulationOptions& options) {
  Simulator simulator(scenario, options);
  SimulationSummarizer summarizer(scenario.steps, scenario.tracker.gospa_cutoff);
  summarizer.add(simulator.current());
  while (!simulator.done()) {
    if (options.execution.stop.stop_requested()) throw Stopped();
    summarizer.add(simulator.step());
  }
  const SimulationSummary summary = summarizer.summary();
  const std::vector<double>& delays = summary.confirmation_delays;
  return {.mean_trace = summary.mean_trace,
          .final_trace = summary.final_trace,
          .mean_error = summary.mean_error,
          .final_error = summary.final_error,
          .mean_gospa = summary.mean_gospa,
          .track_switches = summary.track_switches,
          .mean_delay = delays.empty() ? std::numeric_limits<double>::quiet_NaN()
                                       : std::accumulate(delays.begin(), delays.end(), 0.0) / static_cast<double>(delays.size()),
          .never_confirmed = summary.never_confirmed};
}

}  // namespace

std::vector<TrialRow> run_trials(const TrialScenario& scenario_of, const TrialsOptions& options,
                                 const std::function<void(int, int)>& progress) {
  validate(options);
  std::vector<int> trials;
  // 64 bits: a shard count near INT_MAX must not wrap the index round.
  for (std::int64_t t = options.shard.index; t < options.trials; t += options.shard.count) trials.push_back(static_cast<int>(t));

  const std::size_t per_trial = options.settings.size();
  std::vector<TrialRow> rows(trials.size() * per_trial);
  std::vector<char> finished(trials.size(), 0);  // per trial: its rows are filled in
  const SimulationOptions simulation{.execution = detail::per_trial_execution(options.execution)};
  const std::stop_token& stop = options.execution.stop;
  std::mutex progress_mutex;
  int done = 0;
  detail::parallel_for(trials.size(), options.execution.threads, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end && !stop.stop_requested(); ++k) {
      const int trial = trials[k];
      const std::uint64_t seed = options.seed + static_cast<std::uint64_t>(trial);
      try {
        for (std::size_t s = 0; s < per_trial; ++s) {
          const TrialSetting& setting = options.settings[s];
          try {
            TrialRow& row = rows[k * per_trial + s];
            row = run_one(scenario_of(seed, setting), simulation);
            row.trial = trial;
            row.seed = seed;
            row.setting = setting;
          } catch (const Stopped&) {
            throw;
          } catch (...) {
            rethrow_in_trial("trial " + std::to_string(trial) + " (seed " + std::to_string(seed) + ")");
          }
        }
      } catch (const Stopped&) {  // the trial under way gave up: it leaves no rows
        break;
      }
      finished[k] = 1;
      if (progress) {
        std::lock_guard lock(progress_mutex);
        progress(++done, static_cast<int>(trials.size()));
      }
    }
  });
  std::vector<TrialRow> kept;
  kept.reserve(rows.size());
  for (std::size_t k = 0; k < trials.size(); ++k)
    if (finished[k])
      kept.insert(kept.end(), rows.begin() + static_cast<std::ptrdiff_t>(k * per_trial),
                  rows.begin() + static_cast<std::ptrdiff_t>((k + 1) * per_trial));
  return kept;
}

void sort_trial_rows(std::vector<TrialRow>& rows, const std::vector<TrialSetting>& settings) {
  const auto rank = [&](const TrialSetting& s) { return std::find(settings.begin(), settings.end(), s) - settings.begin(); };
  std::stable_sort(rows.begin(), rows.end(), [&](const TrialRow& a, const TrialRow& b) {
    if (a.trial != b.trial) return a.trial < b.trial;
    return rank(a.setting) < rank(b.setting);
  });
}

}  // namespace mrtt
