#include "mrtt/experiment/compare.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>

#include "mrtt/error.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/memory_limit.hpp"
#include "count_limit.hpp"
#include "experiment/trial_execution.hpp"
#include "parallel.hpp"

namespace mrtt {

namespace {

/// SplitMix64 finaliser: decorrelates the per-trial seeds derived from (seed, M, trial).
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::vector<int> range(int first, int last) {
  std::vector<int> values(static_cast<std::size_t>(last - first + 1));
  std::iota(values.begin(), values.end(), first);
  return values;
}

}  // namespace

void validate(const CompareOptions& o) {
  if (o.team_size < 1) throw InvalidInput("team_size", "must be >= 1");
  if (o.trials < 1) throw InvalidInput("trials", "must be >= 1");
  if (o.target_counts.empty()) throw InvalidInput("target_counts", "no target counts");
  for (int m : o.target_counts)
    if (m < 1) throw InvalidInput("target_counts", "target counts must be >= 1, got " + std::to_string(m));
  if (o.algorithms.empty()) throw InvalidInput("algorithms", "no algorithms");
  if (o.shard.count < 1 || o.shard.index < 0 || o.shard.index >= o.shard.count)
    throw InvalidInput("shard", "expected i/k with 0 <= i < k, got " + std::to_string(o.shard.index) + "/" +
                                    std::to_string(o.shard.count));
  validate(o.execution);
  if (o.comm_ranges.empty() || o.drop_probabilities.empty() || o.hop_limits.empty())
    throw InvalidInput("comm_ranges, drop_probabilities, hop_limits", "each needs at least one value");
  for (double r : o.comm_ranges)
    if (!(r >= 0.0)) throw InvalidInput("comm_ranges", "must be >= 0 (inf: all-to-all), got " + std::to_string(r));
  for (double p : o.drop_probabilities)
    if (!(p >= 0.0 && p <= 1.0)) throw InvalidInput("drop_probabilities", "must be in [0, 1], got " + std::to_string(p));
  for (const std::optional<int>& h : o.hop_limits) check_hop_or_round_limit(h, "hop_limits");
  for (const auto& [algorithm, limit] : o.max_robots)
    if (limit < 1) throw InvalidInput("max_robots", std::string(to_string(algorithm)) + ": must be >= 1");
  if (o.spare_robots < 0) throw InvalidInput("spare_robots", "must be >= 0, got " + std::to_string(o.spare_robots));
  for (int a : o.attacks)
    if (a < 0) throw InvalidInput("attacks", "must be >= 0, got " + std::to_string(a));
  detail::check_count_limit(o.max_combinations, "max_combinations");
  detail::check_count_limit(o.max_removal_sets, "max_removal_sets");
}

std::size_t shard_trial_count(const CompareOptions& o) {
  const std::size_t all = o.target_counts.size() * static_cast<std::size_t>(std::max(o.trials, 0));
  const auto index = static_cast<std::size_t>(o.shard.index), count = static_cast<std::size_t>(std::max(o.shard.count, 1));
  return all > index ? (all - index + count - 1) / count : 0;
}

namespace {

/// Each α of the sweep; none when there is no sweep.
std::vector<std::optional<int>> attack_settings(const CompareOptions& o) {
  if (o.attacks.empty()) return {std::nullopt};
  return {o.attacks.begin(), o.attacks.end()};
}

}  // namespace

std::vector<RowSetting> row_settings(const CompareOptions& o, Algorithm algorithm) {
  std::vector<std::optional<RadioSetting>> radios{std::nullopt};
  if (is_decentralized(algorithm)) {
    const std::vector<RadioSetting> swept = radio_settings(o);
    radios.assign(swept.begin(), swept.end());
  }
  std::vector<RowSetting> settings;
  for (const std::optional<RadioSetting>& radio : radios)
    for (const std::optional<int>& alpha : attack_settings(o)) settings.push_back({radio, alpha});
  return settings;
}

std::size_t comparison_rows_per_trial(const CompareOptions& o) {
  std::size_t rows = 0;
  for (Algorithm a : o.algorithms) rows += row_settings(o, a).size();
  return rows;
}

bool sweeps_radio(const CompareOptions& o) { return std::any_of(o.algorithms.begin(), o.algorithms.end(), is_decentralized); }

std::vector<RadioSetting> radio_settings(const CompareOptions& o) {
  std::vector<RadioSetting> settings;
  for (double range : o.comm_ranges)
    for (double drop : o.drop_probabilities)
      for (const std::optional<int>& hops : o.hop_limits) settings.push_back({range, drop, hops});
  return settings;
}

std::vector<std::string> compare_preset_names() {
  return {"paper-sufficient-small", "paper-sufficient-large", "paper-limited-small", "paper-limited-large",
          "decentralized-range", "decentralized-loss", "resilient-small", "resilient-large"};
}

std::optional<CompareOptions> compare_preset(const std::string& name) {
  CompareOptions o;
  // Decentralized: the paper's limited-sensing set-up in its 10 m world, the radio swept.
  if (name == "decentralized-range") {
    o.team_size = 2;
    o.target_counts = {2, 5, 10, 25, 50, 100};  // N = 4 .. 200
    o.trials = 2;
    o.algorithms = {Algorithm::greedy, Algorithm::optimal, Algorithm::gather, Algorithm::distributed_greedy,
                    Algorithm::auction};
    o.comm_ranges = {1.5, 3.0, std::numeric_limits<double>::infinity()};  // 15 %, 30 % of the world, all
    // Optimal's MILP grows as C(N, 2)·M, and every gather robot computes the whole table.
    o.max_robots = {{Algorithm::optimal, 50}, {Algorithm::gather, 50}};
    return o;
  }
  if (name == "decentralized-loss") {
    o.team_size = 2;
    o.target_counts = {5, 10, 25};
    o.trials = 5;
    o.algorithms = {Algorithm::greedy, Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction};
    o.comm_ranges = {3.0};  // 30 % of the world
    o.drop_probabilities = {0.0, 0.1, 0.3, 0.5, 0.7, 0.9};
    return o;
  }
  // Resilient: the paper's limited-sensing set-up (range-only pairs) with two spare robots.
  if (name == "resilient-small" || name == "resilient-large") {
    o.team_size = 2;
    o.spare_robots = 2;
    o.attacks = {1, 2, 3};
    o.algorithms = {Algorithm::greedy, Algorithm::resilient_greedy, Algorithm::backup_greedy,
                    Algorithm::robust_local_search};
    if (name == "resilient-small") {
      o.target_counts = {1, 2};  // N = 4, 6: robust-optimal's brute force finishes in seconds
      o.algorithms.push_back(Algorithm::robust_optimal);
    } else {
      o.target_counts = {5, 10, 25, 49};  // N = 12 .. 100
      o.trials = 5;
      o.max_removal_sets = 1.0;  // every worst case by the greedy attack (an upper bound)
    }
    return o;
  }
  const bool small = name.ends_with("-small");
  if (name == "paper-sufficient-small" || name == "paper-sufficient-large") {
    o.team_size = 1;
    o.target_counts = small ? range(1, 8) : range(1, 50);
  } else if (name == "paper-limited-small" || name == "paper-limited-large") {
    o.team_size = 2;
    o.target_counts = small ? range(1, 4) : range(1, 25);
  } else {
    return std::nullopt;
  }
  if (!small) std::erase(o.algorithms, Algorithm::exhaustive);  // the paper's large runs use the bound only
  return o;
}

namespace {

std::uint64_t trial_seed(const CompareOptions& options, int targets, int trial) {
  return mix(mix(mix(options.seed) ^ static_cast<std::uint64_t>(targets)) ^ static_cast<std::uint64_t>(trial));
}

}  // namespace

Instance comparison_instance(const CompareOptions& options, int targets, int trial) {
  return random_instance({.robots = options.team_size * targets + options.spare_robots,
                          .targets = targets,
                          .team_size = options.team_size,
                          .sensors = options.sensors,
                          .seed = trial_seed(options, targets, trial)});
}

std::vector<ComparisonRow> run_comparison(const CompareOptions& options, const std::function<void(int, int)>& progress) {
  validate(options);
  struct Trial {
    int targets, trial;
  };
  std::vector<Trial> trials;
  int index = 0;
  for (int m : options.target_counts)
    for (int t = 0; t < options.trials; ++t, ++index)
      if (index % options.shard.count == options.shard.index) trials.push_back({m, t});

  const std::size_t per_trial = comparison_rows_per_trial(options);
  std::vector<ComparisonRow> rows(trials.size() * per_trial);
  std::vector<char> finished(trials.size(), 0);  // per trial: its rows are filled in
  const ExecutionSettings per_trial_execution = detail::per_trial_execution(options.execution);
  const std::stop_token& stop = options.execution.stop;
  std::mutex progress_mutex;
  int done = 0;
  detail::parallel_for(trials.size(), options.execution.threads, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end && !stop.stop_requested(); ++k) {
      try {
        const Instance instance = comparison_instance(options, trials[k].targets, trials[k].trial);
        const std::uint64_t seed = mix(trial_seed(options, trials[k].targets, trials[k].trial));
        SolveOptions solve_options{.execution = per_trial_execution,
                                   .max_combinations = options.max_combinations,
                                   .seed = seed,
                                   .max_removal_sets = options.max_removal_sets};
        const int robots = static_cast<int>(instance.robots.size());
        const auto too_large = [&](Algorithm a) {
          const auto limit = options.max_robots.find(a);
          return limit != options.max_robots.end() && robots > limit->second;
        };
        const std::string too_large_note = "more than the comparison's max_robots for it";
        std::vector<Algorithm> centralized = options.algorithms;
        std::erase_if(centralized, [&](Algorithm a) { return is_decentralized(a) || too_large(a); });
        // The centralized algorithms once per α, sharing a quality table.
        std::map<std::optional<int>, std::vector<AlgorithmRun>> runs;
        for (const std::optional<int>& alpha : attack_settings(options)) {
          solve_options.attacks = alpha;
          runs[alpha] = solve_all(instance, solve_options, centralized);
        }
        ComparisonRow* row = &rows[k * per_trial];
        const auto record = [&](const AlgorithmRun& run, const RowSetting& setting) {
          *row = {.targets = trials[k].targets,
                  .trial = trials[k].trial,
                  .algorithm = run.algorithm,
                  .radio = setting.radio,
                  .attacks = setting.attacks};
          if (run.result) {
            const Assignment& assignment = run.result->assignment;
            row->value = assignment.value;
            row->seconds = assignment.seconds;
            row->status = assignment.status;
            if (const std::optional<NetworkReport>& network = run.result->network) {
              row->network = *network;
              row->duplicated_robots = static_cast<int>(network->duplicated_robots.size());
              row->undecided_robots = static_cast<int>(network->undecided_robots.size());
            }
            row->robustness = run.result->robustness;
          } else {
            row->note = run.skipped;
          }
          ++row;
        };
        for (const Algorithm algorithm : options.algorithms)
          for (const RowSetting& setting : row_settings(options, algorithm)) {
            if (too_large(algorithm)) {
              record({algorithm, std::nullopt, too_large_note}, setting);
              continue;
            }
            if (!setting.radio) {
              const std::vector<AlgorithmRun>& ran = runs.at(setting.attacks);
              record(*std::find_if(ran.begin(), ran.end(), [&](const AlgorithmRun& r) { return r.algorithm == algorithm; }),
                     setting);
              continue;
            }
            solve_options.algorithm = algorithm;
            solve_options.attacks = setting.attacks;
            solve_options.communication = {.comm_range = setting.radio->comm_range,
                                           .drop_probability = setting.radio->drop_probability,
                                           .hops = setting.radio->hops,
                                           .seed = mix(seed)};
            AlgorithmRun run{algorithm, std::nullopt, {}};
            try {
              run.result = solve(instance, solve_options);
            } catch (const LimitExceeded& refusal) {
              run.skipped = refusal.what();
            }
            record(run, setting);
          }
        finished[k] = 1;
        if (progress) {
          std::lock_guard lock(progress_mutex);
          progress(++done, static_cast<int>(trials.size()));
        }
      } catch (const Stopped&) {  // the trial under way gave up: it leaves no rows
        break;
      }
    }
  });
  std::vector<ComparisonRow> kept;
  for (std::size_t k = 0; k < trials.size(); ++k)
    if (finished[k])
      kept.insert(kept.end(), std::make_move_iterator(rows.begin() + static_cast<std::ptrdiff_t>(k * per_trial)),
                  std::make_move_iterator(rows.begin() + static_cast<std::ptrdiff_t>((k + 1) * per_trial)));
  rows = std::move(kept);
  sort_comparison_rows(rows, options.algorithms);
  return rows;
}

void sort_comparison_rows(std::vector<ComparisonRow>& rows, const std::vector<Algorithm>& algorithms) {
  std::vector<std::size_t> rank(all_algorithms().size());
  for (std::size_t k = 0; k < algorithms.size(); ++k) rank[static_cast<std::size_t>(algorithms[k])] = k;
  std::stable_sort(rows.begin(), rows.end(), [&](const ComparisonRow& a, const ComparisonRow& b) {
    if (a.targets != b.targets) return a.targets < b.targets;
    if (a.trial != b.trial) return a.trial < b.trial;
    return rank[static_cast<std::size_t>(a.algorithm)] < rank[static_cast<std::size_t>(b.algorithm)];
  });
}

Statistic statistic_of(std::span<const double> values) {
  Statistic s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.count;
  double squares = 0.0;
  for (double x : values) squares += (x - s.mean) * (x - s.mean);
  s.std = s.count > 1 ? std::sqrt(squares / (s.count - 1)) : 0.0;
  return s;
}

ComparisonSummary summarize(const std::vector<ComparisonRow>& rows) {
  std::map<int, std::map<Algorithm, std::vector<double>>> values;
  for (const ComparisonRow& row : rows)
    if (!row.skipped() && !row.radio && !row.attacks) values[row.targets][row.algorithm].push_back(row.value);
  ComparisonSummary summary;
  for (const auto& [m, by_algorithm] : values)
    for (const auto& [algorithm, v] : by_algorithm) summary.statistics[m][algorithm] = statistic_of(v);
  std::map<Algorithm, std::map<Algorithm, std::pair<double, int>>> sums;
  for (const auto& [m, by_algorithm] : summary.statistics)
    for (const auto& [a, sa] : by_algorithm)
      for (const auto& [b, sb] : by_algorithm)
        if (a != b && sb.mean != 0.0) {
          auto& [sum, count] = sums[a][b];
          sum += sa.mean / sb.mean;
          ++count;
        }
  for (const auto& [a, by_b] : sums)
    for (const auto& [b, sc] : by_b) summary.ratio[a][b] = sc.first / sc.second;
  return summary;
}

}  // namespace mrtt
