#include <filesystem>
#include <iostream>
#include <limits>

#include "commands.hpp"
#include "number_flags.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/report/simulation_files.hpp"
#include "mrtt/sim/simulator.hpp"
#include "interrupt.hpp"
#include "progress_bar.hpp"

namespace mrtt::cli {

namespace {

struct SimulateArguments {
  std::string scenario = "paper-sufficient";
  std::string out;
  std::string algorithm;
  std::string association;
  std::optional<std::uint64_t> seed;
  std::optional<int> steps;
  ExecutionSettings execution{};  ///< --threads and --max-evaluations; --max-memory is kept as text
  std::string max_memory, max_input_size;
  bool force = false;
};

/// "bearing-pairs, failures, ...": the shipped scenarios, for help and error messages.
std::string shipped_scenarios() {
  std::string names;
  for (const std::string_view name : builtin_scenario_names()) {
    if (!names.empty()) names += ", ";
    names += name;
  }
  return names;
}

/// Refuses, before a long run, an output directory that cannot be made because a file stands
/// where one of its parents should be. Creating it now would leave it behind after a refusal.
void require_creatable(const std::filesystem::path& dir) {
  for (std::filesystem::path parent = dir; !parent.empty(); parent = parent.parent_path()) {
    if (std::filesystem::exists(parent)) {
      if (!std::filesystem::is_directory(parent))
        throw IoError(dir.string(), "cannot create directory: " + parent.string() + " is not a directory",
                      std::make_error_code(std::errc::not_a_directory));
      return;
    }
    if (parent == parent.parent_path()) return;
  }
}

/// resolve_scenario_file, naming an instance file given by mistake as one.
ScenarioFile read_scenario(const std::string& name_or_path, const ScenarioOverrides& overrides, const InputLimits& limits) {
  try {
    return resolve_scenario_file(name_or_path, overrides, limits);
  } catch (const InvalidInput&) {
    if (reads_as(name_or_path, [&](const std::string& p) { return read_instance_file(p, limits); }))
      throw InvalidInput(name_or_path, "an instance (one planning step), not a scenario; assign it with `mrtt solve " +
                                           name_or_path + "`");
    throw;
  }
}

int run_simulate(const SimulateArguments& args) {
  ExecutionSettings execution = args.execution;
  execution.max_memory_bytes = max_memory_bytes(args.max_memory);
  ScenarioOverrides overrides{args.seed, args.steps, std::nullopt};
  if (!args.algorithm.empty()) {
    overrides.algorithm = parse_algorithm(args.algorithm);
    if (!overrides.algorithm) throw InvalidInput("--algorithm", "unknown algorithm \"" + args.algorithm + "\"");
  }
  if (!args.association.empty()) {
    overrides.association = parse_scenario_association(args.association);
    if (!overrides.association)
      throw InvalidInput("--association", "unknown association \"" + args.association + "\" (expected known, gnn or jpda)");
  }
  const ScenarioFile file = read_scenario(args.scenario, overrides, input_limits(args.max_input_size, execution.max_memory_bytes));
  const Scenario& scenario = file.scenario;
  const std::filesystem::path out = args.out.empty() ? std::filesystem::path("out/simulate") / scenario.name : std::filesystem::path(args.out);
  // Refuse before simulating, so a long run is not lost to an occupied directory.
  check_simulation_directory(out, args.force);
  require_creatable(out);

  const InterruptWatcher interrupt;
  execution.stop = interrupt.token();
  SimulationResult result;
  std::exception_ptr error;  // a step that failed: the steps before it are written, then it is reported
  {
    ProgressBar progress("steps");
    result = simulate(scenario, {.execution = execution, .progress = std::ref(progress)}, &error);
  }
  const SimulationSummary summary = summarize(result);
  const auto files = write_simulation_files(result, out, args.force, file.figures);
  std::cout << scenario.name << ": " << scenario.fleet.robots.size() << " robots, " << scenario.world.targets.size()
            << " targets, team size " << scenario.tracker.team_size << ", " << to_string(scenario.tracker.algorithm)
            << ", " << scenario.steps << " steps of " << scenario.dt << " s\n"
            << "mean covariance trace " << summary.mean_trace << " (final " << summary.final_trace
            << "), mean estimation error " << summary.mean_error << " m (final " << summary.final_error << " m)\n"
            << "planning per step: median " << summary.median_planning_seconds * 1e3 << " ms, max "
            << summary.max_planning_seconds * 1e3 << " ms\n";
  if (tracks_detections(scenario))
    std::cout << association_name(scenario.tracker.association) << ": mean GOSPA " << summary.mean_gospa
              << " m (localisation " << summary.mean_gospa_localisation << ", missed " << summary.mean_gospa_missed
              << ", false " << summary.mean_gospa_false << " m²), " << summary.track_switches << " track switches\n";
  if (scenario.fleet.communication)
    std::cout << "radio: mean " << summary.mean_rounds << " rounds (max " << summary.max_rounds << "), "
              << summary.mean_bytes_per_robot << " bytes per robot per step, worst belief spread "
              << summary.max_spread << " m\n";
  std::cout << "outputs in " << out.string() << ":";
  for (const auto& file : files) std::cout << ' ' << file.filename().string();
  std::cout << '\n';
  if (error) {
    std::cerr << "mrtt: step " << result.steps_completed() + 1 << " failed; the outputs cover steps 0.."
              << result.steps_completed() << '\n';
    std::rethrow_exception(error);
  }
  if (result.steps_completed() < scenario.steps) {
    std::cerr << "mrtt: " << interrupt.signal_name() << ": stopped after step " << result.steps_completed() << " of "
              << scenario.steps << "; the outputs cover steps 0.." << result.steps_completed() << '\n';
    return interrupt.exit_code();
  }
  return exit_ok;
}

}  // namespace

Subcommand add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArguments>();
  CLI::App* command = app.add_subcommand("simulate", "Closed-loop tracking simulation of a scenario (the paper's Figs. 4-7)");
  command->add_option("scenario", args->scenario, "Scenario file (YAML, see docs/simulation.md), or when no such file exists a shipped one: " +
                                                    shipped_scenarios())
      ->capture_default_str();
  command->add_option("--out", args->out, "Output directory (default out/simulate/<scenario name>)");
  std::string planners;
  for (Algorithm a : all_algorithms())
    if (!is_bound(a)) planners.append(planners.empty() ? "" : ", ").append(to_string(a));
  command->add_option("--algorithm", args->algorithm,
                      "Overrides tracker.algorithm: " + planners + " (gather, distributed-greedy and auction need the scenario's communication section)");
  command->add_option("--association", args->association,
                      "Overrides tracker.association: known (labelled measurements), gnn or jpda (unlabelled detections)");
  command->add_option("--seed", args->seed, "Overrides the scenario's seed");
  command->add_option("--steps", args->steps, "Overrides the scenario's number of steps")
      ->check(integer_check(0, std::numeric_limits<int>::max()));
  add_threads_option(command, args->execution.threads, "Threads for the quality table (results do not depend on it)");
  add_max_memory_option(command, args->max_memory);
  command->add_option("--max-evaluations", args->execution.max_evaluations, "a resilient algorithm refuses a step needing more")
      ->check(positive_number)
      ->capture_default_str();
  add_max_input_size_option(command, args->max_input_size);
  command->add_flag("--force", args->force, "Replace the outputs in a non-empty output directory");
  return {command, [args] { return run_simulate(*args); }};
}

}  // namespace mrtt::cli
