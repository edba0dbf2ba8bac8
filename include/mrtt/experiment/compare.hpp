#pragma once
/// The Monte-Carlo comparison of the paper's Sec. V-C (Figs. 8–9): random planning steps for a
/// range of target counts, every algorithm on each, values and times per trial.

#include <cstdint>
#include <functional>
#include <limits>
#include <stop_token>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mrtt/decentralized/network_report.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/resilient/robustness.hpp"
#include "mrtt/solve/solve.hpp"

namespace mrtt {

/// Which slice of the trials a run computes: the trials whose running index is ≡ index (mod count).
struct Shard {
  int index = 0;
  int count = 1;
};

struct CompareOptions {
  int team_size = 1;
  std::vector<int> target_counts{1, 2, 3, 4, 5, 6, 7, 8};  ///< M values; N = n·M robots
  int trials = 10;                                          ///< per M
  std::vector<Algorithm> algorithms{centralized_algorithms().begin(), centralized_algorithms().end()};
  std::vector<SensorKind> sensors{};  ///< as RandomInstanceOptions: empty = by team size
  std::uint64_t seed = 1;
  int threads = 1;  ///< trials run in parallel; results do not depend on it
  double max_combinations = 1e9;  ///< exhaustive is skipped above this many assignments (SolveOptions)
  double max_evaluations = 1e7;  ///< a resilient algorithm is skipped on trials needing more (SolveOptions::max_evaluations)
  std::optional<double> time_limit_seconds{};  ///< per optimal MILP, > 0 s; none: until proven
  Shard shard{};
  std::size_t max_memory_bytes = 0;  ///< shared by the threads' quality tables; 0: half the physical memory
  /// The radio of the decentralized algorithms (DESIGN.md §6), swept: each of them runs on every
  /// trial once per (comm range, drop probability, hop limit), in this order; the other
  /// algorithms once. Comm range inf: all-to-all; hop limit none: unlimited.
  std::vector<double> comm_ranges{std::numeric_limits<double>::infinity()};
  std::vector<double> drop_probabilities{0.0};
  std::vector<std::optional<int>> hop_limits{std::nullopt};
  /// An algorithm listed here is skipped on trials with more robots, e.g.
  /// optimal, whose MILP grows as C(N, n)·M.
  std::map<Algorithm, int> max_robots{};
  int spare_robots = 0;  ///< N = n·M + spare_robots robots: the backups of resilient plans (DESIGN.md §8)
  /// α robot failures (DESIGN.md §8), swept: every algorithm runs on every trial once per α
  /// (SolveOptions::attacks) and each row reports its plan's robustness; empty: no failures.
  std::vector<int> attacks{};
  double max_removal_sets = 1e6;  ///< the robustness is exact up to this many removal sets (SolveOptions)
};

/// One point of CompareOptions' radio sweep.
struct RadioSetting {
  double comm_range = std::numeric_limits<double>::infinity();
  double drop_probability = 0.0;
  std::optional<int> hops{};
  bool operator==(const RadioSetting&) const = default;
};

/// Every (comm range, drop probability, hop limit) of the sweep, comm range slowest.
std::vector<RadioSetting> radio_settings(const CompareOptions& options);

/// Whether a decentralized algorithm runs, so that the radio is swept.
bool sweeps_radio(const CompareOptions& options);

/// One of the settings an algorithm runs in on every trial: a radio setting for a decentralized
/// algorithm (none for the others), and an α of CompareOptions::attacks (none when it is empty).
struct RowSetting {
  std::optional<RadioSetting> radio{};
  std::optional<int> attacks{};
  bool operator==(const RowSetting&) const = default;
};

/// The settings `algorithm` runs in, in the rows' order: radio setting slowest, then α.
std::vector<RowSetting> row_settings(const CompareOptions& options, Algorithm algorithm);

/// Rows per trial: Σ over the algorithms of their row_settings.
std::size_t comparison_rows_per_trial(const CompareOptions& options);

/// Throws InvalidInput naming the field (`trials`, `shard`, `max_combinations`, ...) unless
/// run_comparison can run these options.
void validate(const CompareOptions& options);

/// The trials of this shard (all of them for the default shard): what a run that was not
/// stopped has rows of.
std::size_t shard_trial_count(const CompareOptions& options);

/// The paper's four experiments: "paper-sufficient-small" (n = 1, M = 1..8),
/// "paper-sufficient-large" (n = 1, M = 1..50), "paper-limited-small" (n = 2, M = 1..4),
/// "paper-limited-large" (n = 2, M = 1..25); 10 trials; the small ones include exhaustive.
/// The decentralized ones (docs/decentralized.md), n = 2: "decentralized-range" (comm range
/// swept, N up to 200) and "decentralized-loss" (drop probability 0, 0.1, 0.3, 0.5).
/// The resilient ones (docs/resilience.md), range-only pairs with 2 spare robots, α = 1, 2, 3:
/// "resilient-small" (M = 1, 2 with robust-optimal) and "resilient-large" (N up to 100, the
/// worst case by the greedy attack).
std::optional<CompareOptions> compare_preset(const std::string& name);
std::vector<std::string> compare_preset_names();

/// One algorithm on one trial.
struct ComparisonRow {
  int targets = 0;
  int trial = 0;
  Algorithm algorithm = Algorithm::greedy;
  double value = 0.0;
  double seconds = 0.0;
  std::optional<AssignmentStatus> status{};  ///< its assignment's; none: skipped, the reason in `note`
  std::string note{};
  std::optional<RadioSetting> radio{};  ///< decentralized algorithms' rows: the radio they ran over
  /// What the radio cost (DESIGN.md §6) when a decentralized algorithm ran, and how many robots
  /// its NetworkReport lists as duplicated and undecided.
  std::optional<NetworkCost> network{};
  int duplicated_robots = 0, undecided_robots = 0;
  std::optional<int> attacks{};             ///< α of the row's setting, when CompareOptions::attacks is swept
  std::optional<Robustness> robustness{};   ///< the plan's worst case under those α failures (none: no plan)

  bool skipped() const { return !status; }
  RowSetting setting() const { return {radio, attacks}; }
};

/// The instance of trial `trial` for `targets` targets: a function of (seed, targets, trial)
/// only, so every shard, thread count and order sees the same one.
Instance comparison_instance(const CompareOptions& options, int targets, int trial);

/// Runs this shard's trials (all of them for the default shard), each on one thread, up to
/// options.threads at a time; rows ordered by (targets, trial, algorithm order, radio setting).
/// `progress(done, total)` is called after each trial, from one thread at a time. Once `stop`
/// is requested no new trial starts and the trials under way give up at their algorithms' next
/// check (SolveOptions::stop); the rows of the trials that did not finish are left out.
std::vector<ComparisonRow> run_comparison(const CompareOptions& options,
                                          const std::function<void(int, int)>& progress = {},
                                          std::stop_token stop = {});

/// Orders rows by (targets, trial, position of the algorithm in `algorithms`).
void sort_comparison_rows(std::vector<ComparisonRow>& rows, const std::vector<Algorithm>& algorithms);

/// Mean ± sample standard deviation over trials of one algorithm at one M.
struct Statistic {
  double mean = 0.0;
  double std = 0.0;
  int count = 0;
};

/// The mean and sample standard deviation (0 for fewer than two values) of `values`.
Statistic statistic_of(std::span<const double> values);

struct ComparisonSummary {
  /// statistics[M][algorithm] over the trials that ran (not skipped)
  std::map<int, std::map<Algorithm, Statistic>> statistics;
  /// The paper's ratio for each pair that ran at some common M: the mean over those M of
  /// mean(a) / mean(b). ratio[a][b].
  std::map<Algorithm, std::map<Algorithm, double>> ratio;
};

/// Over the centralized algorithms' rows without failures; the decentralized ones, one per radio
/// setting, and the rows of each α are summarised by the comparison report.
ComparisonSummary summarize(const std::vector<ComparisonRow>& rows);

}  // namespace mrtt
