// mrtt.solve and its result types, mrtt.Result and mrtt.TeamAssignment.
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/result_json.hpp"

namespace mrtt::python {

void bind_solve(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<TeamAssignment>(m, "TeamAssignment", "One target's team, with each member's action.")
      .def_readonly("target", &TeamAssignment::target)
      .def_readonly("robots", &TeamAssignment::robots, "Robot indices, increasing.")
      .def_readonly("actions", &TeamAssignment::actions, "Each robot's action index into its action set.")
      .def_readonly("quality", &TeamAssignment::quality, "w(robots, target).")
      .def("__repr__", [](const TeamAssignment& t) {
        return py::str("mrtt.TeamAssignment(target={}, robots={}, actions={}, quality={})")
            .format(t.target, t.robots, t.actions, t.quality);
      });

  // The assignment's fields and the reports beside it, in one Python object.
  const auto of = [](auto field) { return [field](const SolveResult& r) { return r.assignment.*field; }; };
  py::class_<SolveResult>(m, "Result", "What an algorithm assigned; to_dict() is `mrtt solve --format json`.")
      .def_property_readonly("algorithm", [](const SolveResult& r) { return std::string(to_string(r.assignment.algorithm)); })
      .def_property_readonly("team_size", of(&Assignment::team_size))
      .def_property_readonly("value", of(&Assignment::value), "Summed quality; for an upper bound, the bound.")
      .def_property_readonly("seconds", of(&Assignment::seconds), "Wall time, quality table included.")
      .def_property_readonly(
          "relaxed", [](const SolveResult& r) { return r.assignment.status == AssignmentStatus::upper_bound; },
          "True for upper bounds that are not feasible assignments.")
      .def_property_readonly(
          "proven_optimal",
          [](const SolveResult& r) {
            return r.assignment.from_exact_solver() ? std::optional(r.assignment.status == AssignmentStatus::proven_optimal)
                                                    : std::nullopt;
          },
          "Set by exact solvers (False when a time limit stopped the search), else None.")
      .def_property_readonly(
          "gap", [](const SolveResult& r) { return r.assignment.from_exact_solver() ? std::optional(r.assignment.gap) : std::nullopt; },
          "Relative gap to the best proven bound when proven_optimal is set, else None.")
      .def_property_readonly("teams", of(&Assignment::teams), "The teams, ordered by target.")
      .def_property_readonly("idle_robots", of(&Assignment::idle_robots))
      .def_property_readonly("uncovered_targets", of(&Assignment::uncovered_targets))
      .def_property_readonly(
          "uncovered_reasons",
          [](const SolveResult& r) {
            std::map<int, std::string> reasons;
            for (const auto& [target, reason] : r.assignment.uncovered_reasons) reasons[target] = std::string(to_string(reason));
            return reasons;
          },
          "Why an uncovered target has no team, by target, e.g. {3: 'nothing in reach'}.")
      .def_readonly("network", &SolveResult::network, "The decentralized algorithms' mrtt.NetworkReport, else None.")
      .def_readonly("backups", &SolveResult::backups, "The resilient algorithms' mrtt.Backup list, by target.")
      .def_readonly("robustness", &SolveResult::robustness, "mrtt.Robustness when attacks were given, else None.")
      .def_property_readonly(
          "quality_table",
          [](const SolveResult& r) { return r.assignment.table_kind == TableKind::sparse ? "sparse" : "dense"; },
          "The table the algorithm ran on: 'dense' or 'sparse' (robots in reach only).")
      .def("to_json", &result_to_json, "DESIGN.md §3's result object, as `mrtt solve --format json` prints it.")
      .def("to_dict", [](const SolveResult& r) { return load_json(result_to_json(r)); },
           "The result object of `mrtt solve --format json`, as a dict.")
      .def("__repr__", [](const SolveResult& r) {
        return py::str("mrtt.Result(algorithm={!r}, value={}, teams={})")
            .format(to_string(r.assignment.algorithm), r.assignment.value, r.assignment.teams.size());
      });

  m.def(
      "solve",
      [](py::handle instance, const std::string& algorithm, int threads, std::optional<double> time_limit,
         double max_combinations, std::uint64_t seed, py::handle max_memory, py::handle communication,
         std::optional<int> attacks, double max_evaluations, const std::string& quality_table, py::handle max_input_size,
         double max_removal_sets) {
        if (quality_table != "auto" && quality_table != "dense" && quality_table != "sparse")
          throw InvalidInput("quality_table", "must be auto, dense or sparse, got " + quality_table);
        const InstanceFile step = to_instance_file(instance, to_input_limits(max_input_size));
        const SolveOptions options{.algorithm = to_algorithm(algorithm, "algorithm"),
                                   .threads = checked_threads(threads),
                                   .time_limit_seconds = checked_time_limit(time_limit),
                                   .max_combinations = max_combinations,
                                   .seed = seed,
                                   .max_memory_bytes = to_max_memory(max_memory),
                                   .communication = to_communication(communication, step),
                                   .attacks = attacks,
                                   .max_evaluations = max_evaluations,
                                   .max_removal_sets = max_removal_sets,
                                   .quality_table = quality_table == "auto"    ? std::nullopt
                                                    : quality_table == "dense" ? std::optional{TableKind::dense}
                                                                               : std::optional{TableKind::sparse}};
        const py::gil_scoped_release release;
        return solve(step.instance, options);
      },
      "instance"_a, "algorithm"_a = "greedy", py::kw_only(), "threads"_a = 1, "time_limit"_a = py::none(),
      "max_combinations"_a = 1e9, "seed"_a = 1, "max_memory"_a = py::none(), "communication"_a = py::none(),
      "attacks"_a = py::none(), "max_evaluations"_a = 1e7, "quality_table"_a = "auto", "max_input_size"_a = py::none(),
      "max_removal_sets"_a = 1e6, R"doc(
Assigns robots with actions to the targets of one planning step, like ``mrtt solve``.

``instance`` is an mrtt.Instance or anything mrtt.Instance() accepts. ``algorithm`` is one of
"greedy", "optimal", "exhaustive", "relaxed-hungarian", "lp-bound", "random", "gather",
"distributed-greedy", "auction". ``threads`` parallelises the quality table (results do not
depend on it); ``time_limit`` (seconds, > 0; None: until proven) bounds the optimal MILP for
team_size ≥ 2; ``max_combinations`` caps
exhaustive; ``seed`` is random's; ``max_memory`` (bytes or a size such as "4G"; None: half the
physical memory) caps the quality table and the decentralized network; ``max_input_size`` (as
``max_memory``; None: 64 MiB) caps an instance file or text. Above a limit it raises
mrtt.LimitExceeded.
``communication`` is the radio of "gather", "distributed-greedy" and "auction": a dict of the
instance JSON's "communication" fields (comm_range, drop_probability, hops, max_rounds, links,
seed; comm_range None or math.inf: all robots hear each other); None takes the instance's own
object, or the defaults. Their results carry ``network``, an mrtt.NetworkReport.
``attacks`` (α ≥ 0) is what "resilient-greedy", "backup-greedy", "robust-local-search" and
"robust-optimal" plan for; with it every feasible result carries ``robustness``, an
mrtt.Robustness, exact up to ``max_removal_sets`` removal sets and the greedy attack's bound
beyond (``attack_exact`` False). ``max_evaluations`` caps the resilient algorithms. Every limit
must be a number > 0 (ValueError naming it otherwise: NaN, 0 or a negative). ``quality_table`` ("auto", "dense" or
"sparse") is the table greedy, optimal, lp-bound and relaxed-hungarian run on, as
``mrtt solve --quality-table``.
The GIL is released while solving.
)doc");
}

}  // namespace mrtt::python
