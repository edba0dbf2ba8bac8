// mrtt.compare: the Monte-Carlo comparison of `mrtt compare`, rows as dicts.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <filesystem>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/error.hpp"
#include "mrtt/nearest_name.hpp"
#include "mrtt/report/comparison_report.hpp"

namespace mrtt::python {

namespace {

/// The CLI's rules: a preset is the base, options given explicitly refine it; a value listed
/// twice counts once.
struct CompareArguments {
  std::optional<std::string> preset{};
  std::optional<int> team_size{};
  std::optional<std::vector<int>> targets{};
  std::optional<int> trials{};
  std::optional<std::vector<std::string>> algorithms{};
  std::optional<std::vector<int>> attacks{};
  std::optional<int> spare_robots{};
  std::optional<std::vector<double>> comm_range{};
  std::optional<std::vector<double>> drop{};
  std::optional<std::vector<std::optional<int>>> hops{};
  std::optional<double> max_evaluations{};
  std::optional<double> max_removal_sets{};
};

/// `values` without repeats, first occurrences in order.
template <typename T>
std::vector<T> unique_in_order(const std::vector<T>& values) {
  std::vector<T> kept;
  for (const T& v : values)
    if (std::find(kept.begin(), kept.end(), v) == kept.end()) kept.push_back(v);
  return kept;
}

CompareOptions to_options(const CompareArguments& args) {
  CompareOptions options;
  if (args.preset) {
    const auto preset = compare_preset(*args.preset);
    if (!preset)
      throw InvalidInput("preset", std::string("unknown preset \"") + *args.preset + "\" (one of " +
                                       joined(compare_preset_names()) + ")" +
                                       did_you_mean(*args.preset, compare_preset_names()));
    options = *preset;
  }
  if (args.team_size) options.team_size = *args.team_size;
  if (args.targets) {
    options.target_counts = *args.targets;
    std::sort(options.target_counts.begin(), options.target_counts.end());
    options.target_counts.erase(std::unique(options.target_counts.begin(), options.target_counts.end()),
                                options.target_counts.end());
  }
  if (args.trials) options.trials = *args.trials;
  if (args.algorithms) {
    options.algorithms.clear();
    for (const std::string& name : *args.algorithms) options.algorithms.push_back(to_algorithm(name, "algorithms"));
    options.algorithms = unique_in_order(options.algorithms);
  }
  // The keywords' names in the messages (validate() would name CompareOptions' fields).
  if (args.attacks) {
    for (int a : *args.attacks)
      if (a < 0) throw InvalidInput("attacks", "must be robot failures >= 0, got " + std::to_string(a));
    options.attacks = unique_in_order(*args.attacks);
  }
  if (args.spare_robots) {
    if (*args.spare_robots < 0) throw InvalidInput("spare_robots", "must be >= 0, got " + std::to_string(*args.spare_robots));
    options.spare_robots = *args.spare_robots;
  }
  if (args.comm_range) {
    for (double r : *args.comm_range)
      if (!(r >= 0.0)) throw InvalidInput("comm_range", "must be >= 0 metres (inf: all-to-all), got " + std::to_string(r));
    options.comm_ranges = unique_in_order(*args.comm_range);
  }
  if (args.drop) {
    for (double p : *args.drop)
      if (!(p >= 0.0 && p <= 1.0)) throw InvalidInput("drop", "must be probabilities in [0, 1], got " + std::to_string(p));
    options.drop_probabilities = unique_in_order(*args.drop);
  }
  if (args.hops) {
    for (const std::optional<int>& h : *args.hops)
      if (h && *h < 1) throw InvalidInput("hops", "must be >= 1 (None: unlimited), got " + std::to_string(*h));
    options.hop_limits = unique_in_order(*args.hops);
  }
  if ((args.comm_range || args.drop || args.hops) && !sweeps_radio(options))
    throw InvalidInput("comm_range, drop, hops",
                       "only the decentralized algorithms (gather, distributed-greedy, auction) use the radio; none is in algorithms");
  // Checked with the other count limits by run_comparison's validate().
  if (args.max_evaluations) options.max_evaluations = *args.max_evaluations;
  if (args.max_removal_sets) options.max_removal_sets = *args.max_removal_sets;
  return options;
}

/// None for an empty CSV field: a row of another kind, or no plan to attack.
template <typename T>
py::object or_none(const std::optional<T>& value) {
  return value ? py::cast(*value) : py::none();
}

/// The columns of results.csv: the radio's when a decentralized algorithm ran, the attack's when
/// α was swept (None in the other rows), as the CLI writes them.
py::list to_rows(const std::vector<ComparisonRow>& rows) {
  using namespace pybind11::literals;
  const bool with_radio = std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.radio.has_value(); });
  const bool with_attacks = std::any_of(rows.begin(), rows.end(), [](const ComparisonRow& r) { return r.attacks.has_value(); });
  py::list list;
  for (const ComparisonRow& r : rows) {
    py::dict row("targets"_a = r.targets, "trial"_a = r.trial, "algorithm"_a = to_string(r.algorithm),
                 "value"_a = r.value, "seconds"_a = r.seconds, "status"_a = comparison_status_name(r.status));
    if (with_radio) {
      // A skipped decentralized row has the counts of no run (0; diameter None), as in results.csv.
      const NetworkCost n = r.network.value_or(NetworkCost{});
      const auto radio = [&](auto value) { return r.radio ? py::cast(value) : py::none(); };
      row["comm_range"] = r.radio ? py::cast(r.radio->comm_range) : py::none();
      row["drop_probability"] = r.radio ? py::cast(r.radio->drop_probability) : py::none();
      row["hops"] = r.radio ? or_none(r.radio->hops) : py::none();
      row["rounds"] = radio(n.rounds);
      row["diameter"] = r.radio && n.diameter >= 0 ? py::cast(n.diameter) : py::none();  // None: disconnected
      row["broadcasts"] = radio(n.broadcasts);
      row["deliveries"] = radio(n.deliveries);
      row["bytes"] = radio(n.bytes);
      row["evaluations_max"] = radio(n.evaluations_max);
      row["evaluations_total"] = radio(n.evaluations_total);
      row["duplicated"] = radio(r.duplicated_robots);
      row["undecided"] = radio(r.undecided_robots);
    }
    if (with_attacks) {
      row["attacks"] = or_none(r.attacks);
      row["robust_value"] = r.robustness ? py::cast(r.robustness->robust_value) : py::none();
      row["attack_exact"] = r.robustness ? py::cast(r.robustness->attack_exact) : py::none();
      row["attack"] = r.robustness ? py::cast(r.robustness->attack) : py::none();
    }
    row["note"] = r.note;
    list.append(std::move(row));
  }
  return list;
}

}  // namespace

void bind_compare(py::module_& m) {
  using namespace pybind11::literals;
  m.def(
      "compare",
      [](std::optional<std::string> preset, std::optional<int> team_size, std::optional<std::vector<int>> targets,
         std::optional<int> trials, std::optional<std::vector<std::string>> algorithms, py::handle sensor,
         std::uint64_t seed, int threads, std::pair<int, int> shard, double max_combinations,
         std::optional<double> time_limit, py::handle max_memory, std::optional<std::filesystem::path> out,
         bool force, std::optional<std::vector<int>> attacks, std::optional<int> spare_robots,
         std::optional<std::vector<double>> comm_range, std::optional<std::vector<double>> drop,
         std::optional<std::vector<std::optional<int>>> hops, std::optional<double> max_evaluations,
         std::optional<double> max_removal_sets) {
        CompareOptions options = to_options({preset, team_size, std::move(targets), trials, std::move(algorithms),
                                             std::move(attacks), spare_robots, std::move(comm_range), std::move(drop),
                                             std::move(hops), max_evaluations, max_removal_sets});
        options.sensors = to_sensors(sensor);
        options.seed = seed;
        options.threads = checked_threads(threads);
        options.shard = {shard.first, shard.second};
        options.max_combinations = max_combinations;
        options.time_limit_seconds = checked_time_limit(time_limit);
        options.max_memory_bytes = to_max_memory(max_memory);
        std::vector<ComparisonRow> rows;
        {
          const py::gil_scoped_release release;
          rows = run_comparison(options);
          if (out) write_comparison(*out, {options, rows}, force);
        }
        return to_rows(rows);
      },
      py::kw_only(), "preset"_a = py::none(), "team_size"_a = py::none(), "targets"_a = py::none(),
      "trials"_a = py::none(), "algorithms"_a = py::none(), "sensor"_a = "default", "seed"_a = 1, "threads"_a = 1,
      "shard"_a = std::pair{0, 1}, "max_combinations"_a = 1e9, "time_limit"_a = py::none(),
      "max_memory"_a = py::none(), "out"_a = py::none(), "force"_a = false, "attacks"_a = py::none(),
      "spare_robots"_a = py::none(), "comm_range"_a = py::none(), "drop"_a = py::none(), "hops"_a = py::none(),
      "max_evaluations"_a = py::none(), "max_removal_sets"_a = py::none(), R"doc(
The Monte-Carlo comparison of ``mrtt compare`` (the paper's Sec. V-C): for each target count M,
``trials`` random planning steps with N = team_size·M robots, every algorithm on each.

``preset`` ("paper-sufficient-small", ...) sets the base; ``team_size`` (default 1),
``targets`` (target counts, default 1..8), ``trials`` (default 10) and ``algorithms`` (names,
default all) refine it. ``sensor`` as in random_instance; ``shard`` = (i, k) runs the trials
with running index ≡ i (mod k); ``threads`` runs trials in parallel (results do not depend on
it); ``time_limit`` (seconds, > 0; None: until proven) bounds each optimal MILP; ``max_memory``
(bytes or a size such as "4G"; None: half the physical memory) limits the quality tables the
threads hold at once. With ``out`` the CLI's files (results.csv,
summary.md, comparison.svg, comparison.json) are written there too (``force`` overwrites).

The CLI's sweeps, each refining a preset too: ``attacks`` (α values: every algorithm runs once
per α and reports its plan's worst case), ``spare_robots`` (robots beyond n·M, the resilient
plans' backups), ``comm_range`` (metres, ``float("inf")``: all-to-all), ``drop`` (delivery loss
probabilities) and ``hops`` (hop limits, None: unlimited) for gather, distributed-greedy and
auction, which run once per combination; ``max_evaluations`` (a resilient algorithm is skipped on
trials above it) and ``max_removal_sets`` (the worst cases are exact up to that many removal
sets, the greedy attack's bound beyond). A value listed twice counts once.

Returns one dict per (M, trial, algorithm, setting), in that order, with the columns of
results.csv: targets, trial, algorithm, value, seconds, status ("ok", "optimal", "time-limit",
"bound" or "skipped"), then, when a decentralized algorithm ran, comm_range, drop_probability,
hops, rounds, diameter (None: disconnected), broadcasts, deliveries, bytes, evaluations_max,
evaluations_total, duplicated, undecided, and when α was swept, attacks, robust_value,
attack_exact, attack (None where the row has no such setting or no plan), then note. The GIL is
released while it runs.
)doc");
}

}  // namespace mrtt::python
