// mrtt.simulate: the closed tracking loop, its per-step records as numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/error.hpp"
#include "mrtt/experiment/trials.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/report/simulation_files.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt::python {

namespace {

// mrtt.RobotStatus (mrtt/__init__.py) spells these codes.
static_assert(static_cast<int>(RobotStatus::assigned) == 0 && static_cast<int>(RobotStatus::idle) == 1 &&
              static_cast<int>(RobotStatus::failed) == 2);

/// A simulation's records, laid out as arrays once, when it finishes.
struct Simulation {
  SimulationResult result;
  FigureSettings figures;  // the scenario file's, for save()
  py::array_t<double> time, truth, estimate, covariance, poses, planned_value, planning_seconds;
  py::array_t<std::int8_t> status;
  py::array_t<int> action, target;
  py::array_t<double> beliefs, belief_covariances, spread;  // the decentralized loop's per-robot beliefs
  py::array_t<std::int64_t> rounds, bytes;
};

Simulation to_simulation(SimulationResult result, const FigureSettings& figures) {
  const auto steps = static_cast<py::ssize_t>(result.steps.size());
  const auto robots = static_cast<py::ssize_t>(result.scenario.fleet.robots.size());
  const auto targets = static_cast<py::ssize_t>(result.scenario.world.targets.size());
  // One array at a time into a complete object: when numpy cannot allocate one (or cannot be
  // imported), the exception unwinds an ordinary object. Brace-initialising the aggregate with
  // the arrays freed the already-built ones twice with g++ 12 (issue 15).
  Simulation s;
  s.time = py::array_t<double>(steps);
  s.truth = py::array_t<double>({steps, targets, py::ssize_t{2}});
  s.estimate = py::array_t<double>({steps, targets, py::ssize_t{2}});
  s.covariance = py::array_t<double>({steps, targets, py::ssize_t{2}, py::ssize_t{2}});
  s.poses = py::array_t<double>({steps, robots, py::ssize_t{3}});
  s.planned_value = py::array_t<double>(steps);
  s.planning_seconds = py::array_t<double>(steps);
  s.status = py::array_t<std::int8_t>({steps, robots});
  s.action = py::array_t<int>({steps, robots});
  s.target = py::array_t<int>({steps, robots});
  s.beliefs = py::array_t<double>({steps, robots, targets, py::ssize_t{2}});
  s.belief_covariances = py::array_t<double>({steps, robots, targets, py::ssize_t{2}, py::ssize_t{2}});
  s.spread = py::array_t<double>({steps, targets});
  s.rounds = py::array_t<std::int64_t>(steps);
  s.bytes = py::array_t<std::int64_t>(steps);
  auto time = s.time.mutable_unchecked<1>();
  auto truth = s.truth.mutable_unchecked<3>();
  auto estimate = s.estimate.mutable_unchecked<3>();
  auto covariance = s.covariance.mutable_unchecked<4>();
  auto poses = s.poses.mutable_unchecked<3>();
  auto planned_value = s.planned_value.mutable_unchecked<1>();
  auto planning_seconds = s.planning_seconds.mutable_unchecked<1>();
  auto status = s.status.mutable_unchecked<2>();
  auto action = s.action.mutable_unchecked<2>();
  auto target = s.target.mutable_unchecked<2>();
  auto beliefs = s.beliefs.mutable_unchecked<4>();
  auto belief_covariances = s.belief_covariances.mutable_unchecked<5>();
  auto spread = s.spread.mutable_unchecked<2>();
  auto rounds = s.rounds.mutable_unchecked<1>();
  auto bytes = s.bytes.mutable_unchecked<1>();
  for (py::ssize_t k = 0; k < steps; ++k) {
    const StepRecord& step = result.steps[static_cast<std::size_t>(k)];
    time(k) = step.time;
    planned_value(k) = step.planned_value;
    planning_seconds(k) = step.planning_seconds;
    for (py::ssize_t j = 0; j < targets; ++j) {
      const TargetRecord& t = step.targets[static_cast<std::size_t>(j)];
      for (py::ssize_t a = 0; a < 2; ++a) {
        truth(k, j, a) = t.truth(a);
        estimate(k, j, a) = t.estimate.mean(a);
        for (py::ssize_t b = 0; b < 2; ++b) covariance(k, j, a, b) = t.estimate.covariance(a, b);
      }
    }
    for (py::ssize_t i = 0; i < robots; ++i) {
      const RobotRecord& r = step.robots[static_cast<std::size_t>(i)];
      poses(k, i, 0) = r.pose.x;
      poses(k, i, 1) = r.pose.y;
      poses(k, i, 2) = r.pose.theta;
      status(k, i) = static_cast<std::int8_t>(r.status);
      action(k, i) = r.action;
      target(k, i) = r.target;
      // Without a radio, every robot holds the team's one estimate.
      for (py::ssize_t j = 0; j < targets; ++j) {
        const Estimate& belief = step.beliefs.empty() ? step.targets[static_cast<std::size_t>(j)].estimate
                                                      : step.beliefs[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        for (py::ssize_t a = 0; a < 2; ++a) {
          beliefs(k, i, j, a) = belief.mean(a);
          for (py::ssize_t b = 0; b < 2; ++b) belief_covariances(k, i, j, a, b) = belief.covariance(a, b);
        }
      }
    }
    for (py::ssize_t j = 0; j < targets; ++j) spread(k, j) = step.targets[static_cast<std::size_t>(j)].spread;
    rounds(k) = step.radio ? step.radio->planning.rounds : 0;
    bytes(k) = step.radio ? step.radio->bytes() : 0;
  }
  s.result = std::move(result);
  s.figures = figures;
  return s;
}

/// A dict (JSON is YAML), YAML text, or what resolve_scenario reads: a file, else a shipped
/// scenario's name.
ScenarioFile to_scenario(py::handle source, const ScenarioOverrides& overrides, const InputLimits& limits) {
  if (py::isinstance<py::dict>(source)) {
    const std::string json = dump_json(source);  // a non-finite number: named by its path already
    try {
      return parse_scenario_file(json, "<dict>", overrides, limits);
    } catch (const InvalidInput& error) {
      // The dict went through one line of JSON: "<dict>:1: robots[0].max_range" names the field alone.
      const std::string& where = error.where();
      const auto field = where.find(": ");
      throw InvalidInput(field == std::string::npos ? "scenario" : where.substr(field + 2), error.problem());
    }
  }
  const auto path = as_path(source);
  if (!path) throw py::type_error("expected a scenario path, a shipped scenario's name, YAML text or a dict");
  // YAML text spans lines; file names do not.
  if (py::isinstance<py::str>(source) && path->find('\n') != std::string::npos)
    return parse_scenario_file(*path, "<string>", overrides, limits);
  return resolve_scenario_file(*path, overrides, limits);
}

/// The trials' scenarios (seeded_scenarios) of a source to_scenario has read.
TrialScenario to_seeded_scenarios(py::handle source, const ScenarioOverrides& overrides, const InputLimits& limits) {
  if (py::isinstance<py::dict>(source)) return seeded_scenarios_of_text(dump_json(source), "<dict>", overrides, limits);
  const std::string path = *as_path(source);
  if (py::isinstance<py::str>(source) && path.find('\n') != std::string::npos)
    return seeded_scenarios_of_text(path, "<string>", overrides, limits);
  return seeded_scenarios(path, overrides, limits);
}

/// An association's name ("known", "gnn" or "jpda"), or InvalidInput naming `field`.
std::optional<Association> to_association(const std::string& name, const std::string& field) {
  const std::optional<std::optional<Association>> association = parse_scenario_association(name);
  if (!association) throw InvalidInput(field, "unknown association \"" + name + "\" (expected known, gnn or jpda)");
  return *association;
}

py::dict summary_dict(const SimulationResult& result) {
  using namespace pybind11::literals;
  const SimulationSummary s = summarize(result);
  return py::dict("mean_covariance_trace"_a = s.mean_trace, "final_covariance_trace"_a = s.final_trace,
                  "mean_estimation_error"_a = s.mean_error, "final_estimation_error"_a = s.final_error,
                  "median_planning_seconds"_a = s.median_planning_seconds,
                  "max_planning_seconds"_a = s.max_planning_seconds, "mean_rounds"_a = s.mean_rounds,
                  "max_rounds"_a = s.max_rounds, "mean_bytes_per_robot"_a = s.mean_bytes_per_robot,
                  "max_spread"_a = s.max_spread, "mean_gospa"_a = s.mean_gospa,
                  "mean_gospa_localisation"_a = s.mean_gospa_localisation, "mean_gospa_missed"_a = s.mean_gospa_missed,
                  "mean_gospa_false"_a = s.mean_gospa_false, "track_switches"_a = s.track_switches,
                  "confirmation_delays"_a = s.confirmation_delays, "never_confirmed"_a = s.never_confirmed);
}

}  // namespace

void bind_simulate(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<Simulation>(m, "Simulation", R"doc(
A finished closed-loop run: T + 1 records (step 0 is the initial state), N robots, M targets.

Arrays (fresh copies owned by this object): ``time`` float64 (T+1,); ``truth`` and ``estimate``
float64 (T+1, M, 2); ``covariance`` float64 (T+1, M, 2, 2); ``poses`` float64 (T+1, N, 3) as
(x, y, theta) after each step's action; ``status`` int8 (T+1, N), mrtt.RobotStatus codes;
``action`` int32 (T+1, N), the executed action index (-1: none); ``target`` int32 (T+1, N), the
target whose team the robot is in (-1: none); ``planned_value`` and ``planning_seconds`` float64
(T+1,), 0 at step 0. Each robot's own beliefs (a scenario with a ``communication`` section;
otherwise every robot holds the team's estimate): ``beliefs`` float64 (T+1, N, M, 2) and
``belief_covariances`` float64 (T+1, N, M, 2, 2); ``spread`` float64 (T+1, M), the largest
distance between two robots' estimates of a target (robots up; 0 without a radio); ``rounds``
and ``bytes`` int64 (T+1,), the planners' rounds and all bytes sent per step (0 without a radio).
)doc")
      .def_readonly("time", &Simulation::time)
      .def_readonly("truth", &Simulation::truth)
      .def_readonly("estimate", &Simulation::estimate)
      .def_readonly("covariance", &Simulation::covariance)
      .def_readonly("poses", &Simulation::poses)
      .def_readonly("status", &Simulation::status)
      .def_readonly("action", &Simulation::action)
      .def_readonly("target", &Simulation::target)
      .def_readonly("planned_value", &Simulation::planned_value)
      .def_readonly("planning_seconds", &Simulation::planning_seconds)
      .def_readonly("beliefs", &Simulation::beliefs)
      .def_readonly("belief_covariances", &Simulation::belief_covariances)
      .def_readonly("spread", &Simulation::spread)
      .def_readonly("rounds", &Simulation::rounds)
      .def_readonly("bytes", &Simulation::bytes)
      .def_property_readonly("steps", [](const Simulation& s) { return s.result.scenario.steps; },
                             "T, the number of planning steps.")
      .def_property_readonly("scenario", [](const Simulation& s) { return load_json(mrtt::to_json(s.result.scenario, s.figures)); },
                             "The scenario as resolved (defaults filled in, robots placed), as a dict.")
      .def_property_readonly("summary", [](const Simulation& s) { return summary_dict(s.result); },
                             "The figures of summary.json, named as there: mean and final covariance trace and "
                             "estimation error (means over targets), median and max planning seconds; the radio's "
                             "mean and max rounds, mean bytes per robot per step and max spread (0 without one); mean GOSPA "
                             "and its parts (known association: the targets against their estimates), and, tracking "
                             "from detections, track switches, confirmation delays (s) and targets never confirmed.")
      .def(
          "save",
          [](const Simulation& s, const std::filesystem::path& directory, bool force) {
            const py::gil_scoped_release release;
            return write_simulation_files(s.result, directory, force, s.figures);
          },
          "directory"_a, py::kw_only(), "force"_a = false,
          "Writes the files of `mrtt simulate` (steps.csv, robots.csv, summary.json, snapshots.svg, "
          "tracking.svg, replay.html) into `directory`; returns their paths. Refuses a non-empty "
          "directory unless force.");

  m.def(
      "simulate",
      [](py::handle scenario, std::optional<std::uint64_t> seed, std::optional<int> steps,
         std::optional<std::string> algorithm, std::optional<std::string> association, int threads, py::handle max_memory,
         py::handle max_input_size, double max_evaluations) {
        ScenarioOverrides overrides{
            .seed = seed,
            .steps = steps,
            .algorithm = algorithm ? std::optional(to_algorithm(*algorithm, "algorithm")) : std::nullopt};
        if (association) {
          overrides.association = to_association(*association, "association");
        }
        const std::size_t max_memory_bytes = to_max_memory(max_memory);
        const ScenarioFile resolved = to_scenario(scenario, overrides, to_input_limits(max_input_size, max_memory_bytes));
        const SimulationOptions options{.execution = {
            .threads = checked_threads(threads), .max_memory_bytes = max_memory_bytes, .max_evaluations = max_evaluations}};
        SimulationResult result;
        {
          const py::gil_scoped_release release;
          result = simulate(resolved.scenario, options);
        }
        return to_simulation(std::move(result), resolved.figures);
      },
      "scenario"_a = "paper-sufficient", py::kw_only(), "seed"_a = py::none(), "steps"_a = py::none(),
      "algorithm"_a = py::none(), "association"_a = py::none(), "threads"_a = 1, "max_memory"_a = py::none(), "max_input_size"_a = py::none(),
      "max_evaluations"_a = ExecutionSettings{}.max_evaluations, R"doc(
Runs a closed-loop tracking scenario, like ``mrtt simulate`` (docs/simulation.md).

``scenario`` is a YAML file's path, the name of a shipped scenario ("paper-sufficient",
"paper-limited", ...), YAML text, or a dict of the same fields. ``seed``, ``steps``,
``algorithm`` and ``association`` ("known", "gnn" or "jpda") override the scenario's. ``threads`` parallelises the quality table (results do
not depend on it). ``max_memory`` (bytes or a size such as "4G"; None: half the physical
memory) limits the scenario once its YAML aliases are expanded, the run's records and each
step's quality table or network (mrtt.LimitExceeded above it); ``max_input_size`` (as
``max_memory``; None: 64 MiB) caps the scenario file or text; ``max_evaluations`` is the
resilient algorithms' limit per step (mrtt.LimitExceeded above it), as in ``solve``.
The GIL is released while it runs. Returns an mrtt.Simulation.
)doc");

  m.def(
      "simulate_trials",
      [](py::handle scenario, int trials, const std::optional<std::vector<std::string>>& algorithms,
         const std::optional<std::vector<std::string>>& associations, std::optional<std::uint64_t> seed,
         std::optional<int> steps, std::pair<int, int> shard, int threads, py::handle max_memory, py::handle max_input_size,
         double max_evaluations) {
        std::vector<Algorithm> chosen;
        for (const std::string& name : algorithms.value_or(std::vector<std::string>{})) chosen.push_back(to_algorithm(name, "algorithms"));
        std::vector<std::optional<Association>> tracking;
        for (const std::string& name : associations.value_or(std::vector<std::string>{}))
          tracking.push_back(to_association(name, "associations"));
        const std::size_t max_memory_bytes = to_max_memory(max_memory);
        const InputLimits limits = to_input_limits(max_input_size, max_memory_bytes);
        const ScenarioOverrides overrides{.seed = seed, .steps = steps};
        const Scenario first = to_scenario(scenario, overrides, limits).scenario;
        TrialsOptions options{.seed = first.seed,
                              .trials = trials,
                              .settings = trial_settings(first, chosen, tracking),
                              .shard = {shard.first, shard.second},
                              .execution = {.threads = checked_threads(threads),
                                            .max_memory_bytes = max_memory_bytes,
                                            .max_evaluations = max_evaluations}};
        validate(options);
        // Each algorithm the scenario cannot run is refused now, its field named as simulate() names it.
        for (const TrialSetting& setting : options.settings)
          to_scenario(scenario, {.seed = seed, .steps = steps, .algorithm = setting.algorithm, .association = setting.association},
                      limits);
        const TrialScenario scenario_of = to_seeded_scenarios(scenario, {.steps = steps}, limits);
        std::vector<TrialRow> rows;
        {
          const py::gil_scoped_release release;
          rows = run_trials(scenario_of, options);
        }
        py::list out;
        for (const TrialRow& r : rows)
          out.append(py::dict("trial"_a = r.trial, "seed"_a = r.seed, "algorithm"_a = std::string(to_string(*r.setting.algorithm)),
                              "association"_a = std::string(association_name(*r.setting.association)),
                              "mean_covariance_trace"_a = r.mean_trace, "final_covariance_trace"_a = r.final_trace,
                              "mean_estimation_error"_a = r.mean_error, "final_estimation_error"_a = r.final_error,
                              "mean_gospa"_a = r.mean_gospa, "track_switches"_a = r.track_switches,
                              "mean_confirmation_delay"_a = std::isnan(r.mean_delay) ? py::none() : py::cast(r.mean_delay), "never_confirmed"_a = r.never_confirmed));
        return out;
      },
      "scenario"_a = "paper-sufficient", py::kw_only(), "trials"_a, "algorithms"_a = py::none(), "associations"_a = py::none(),
      "seed"_a = py::none(),
      "steps"_a = py::none(), "shard"_a = std::pair<int, int>{0, 1}, "threads"_a = 1, "max_memory"_a = py::none(),
      "max_input_size"_a = py::none(), "max_evaluations"_a = ExecutionSettings{}.max_evaluations, R"doc(
Closed-loop statistics, like ``mrtt simulate --trials`` (docs/simulation.md): the scenario run on
the seeds seed, seed + 1, ..., seed + trials - 1 (``seed`` None: the scenario's), once per algorithm
of ``algorithms`` (None: the scenario's own) and of ``associations`` ("known", "gnn", "jpda";
None: the scenario's own), each run reduced to its summary as it goes.

``scenario``, ``seed``, ``steps``, ``max_memory``, ``max_input_size`` and ``max_evaluations`` are
as in :func:`simulate`; trial t is exactly ``simulate(scenario, seed=seed + t, algorithm=a,
association=s)``'s summary (robots given as a count placed with that seed). ``trials`` is in
[1, 100000]; ``shard=(i, k)`` runs only the trials t with t % k == i, as ``compare`` splits them.
``threads`` runs trials in parallel (results do not depend on it). The GIL is released while it
runs. Returns one dict per trial, algorithm and association, in (trial, algorithm, association)
order: ``trial``, ``seed``, ``algorithm``, ``association`` and the summary's
``mean_covariance_trace``, ``final_covariance_trace``, ``mean_estimation_error``,
``final_estimation_error``, ``mean_gospa`` (known: the targets against their estimates),
``track_switches``, ``mean_confirmation_delay`` (s; None when no target appeared after the start)
and ``never_confirmed`` (``pandas.DataFrame(rows)`` tabulates them).
)doc");
}

}  // namespace mrtt::python
