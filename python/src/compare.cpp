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

/// The CLI's rules: a preset is the base, options given explicitly refine it.
struct CompareArguments {
  std::optional<std::string> preset{};
  std::optional<int> team_size{};
  std::optional<std::vector<int>> targets{};
  std::optional<int> trials{};
  std::optional<std::vector<std::string>> algorithms{};
};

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
    for (const std::string& name : *args.algorithms) {
      const Algorithm a = to_algorithm(name, "algorithms");
      if (std::find(options.algorithms.begin(), options.algorithms.end(), a) == options.algorithms.end())
        options.algorithms.push_back(a);
    }
  }
  return options;
}

py::list to_rows(const std::vector<ComparisonRow>& rows) {
  using namespace pybind11::literals;
  py::list list;
  for (const ComparisonRow& r : rows)
    list.append(py::dict("targets"_a = r.targets, "trial"_a = r.trial, "algorithm"_a = to_string(r.algorithm),
                         "value"_a = r.value, "seconds"_a = r.seconds, "status"_a = r.status, "note"_a = r.note));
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
         bool force) {
        CompareOptions options = to_options({preset, team_size, std::move(targets), trials, std::move(algorithms)});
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
      "max_memory"_a = py::none(), "out"_a = py::none(), "force"_a = false, R"doc(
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

Returns one dict per (M, trial, algorithm), in that order, with the columns of results.csv:
targets, trial, algorithm, value, seconds, status ("ok", "optimal", "time-limit", "bound" or
"skipped"), note. The GIL is released while it runs.
)doc");
}

}  // namespace mrtt::python
