#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>

#include "commands.hpp"
#include "number_flags.hpp"
#include "mrtt/error.hpp"
#include "mrtt/experiment/trials.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/output_file.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/report/simulation_files.hpp"
#include "mrtt/report/trials_report.hpp"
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
  std::optional<int> trials;  ///< --trials K: the closed-loop statistics instead of one run
  std::string shard;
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

/// --association: known (none) or a detection tracker, each given once; empty: not given.
std::vector<std::optional<Association>> associations_of(const SimulateArguments& args) {
  if (args.association.empty()) return {};
  return parse_list(args.association, "--association", "known, gnn or jpda", parse_scenario_association);
}

/// `mrtt simulate SCENARIO --trials K`: the seeds seed … seed + K − 1 (this shard's), once per
/// --algorithm and --association, into trials.csv, summary.md, trials.svg and trials.json.
int run_trials(const SimulateArguments& args, const std::vector<Algorithm>& algorithms, ExecutionSettings execution) {
  const InputLimits limits = input_limits(args.max_input_size, execution.max_memory_bytes);
  const std::vector<std::optional<Association>> associations = associations_of(args);
  const Scenario scenario = read_scenario(args.scenario, {args.seed, args.steps}, limits).scenario;
  TrialsOptions options{.seed = scenario.seed,
                        .trials = *args.trials,
                        .settings = trial_settings(scenario, algorithms, associations),
                        .execution = execution};
  if (!args.shard.empty()) options.shard = parse_shard(args.shard);
  validate(options);
  const TrialScenario scenario_of = seeded_scenarios(args.scenario, {std::nullopt, args.steps}, limits);
  for (const TrialSetting& setting : options.settings) scenario_of(options.seed, setting);  // refused now, not in a trial
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path("out/simulate") / (scenario.name + "-trials") : std::filesystem::path(args.out);
  // Refuse an occupied or unwritable output directory before the run, not after it.
  const std::vector<std::string> files = trials_report_files();
  std::string file_list;
  for (const std::string& name : files) file_list += (file_list.empty() ? "" : ", ") + name;
  prepare_output_directory(out, files, args.force);

  const InterruptWatcher interrupt;
  options.execution.stop = interrupt.token();
  const auto start = std::chrono::steady_clock::now();
  StoredTrials trials{to_json(scenario), options, {}};
  {
    ProgressBar progress("trials");
    trials.rows = run_trials(scenario_of, options, std::ref(progress));
  }
  const std::size_t done = trials.rows.size() / options.settings.size(), wanted = shard_trial_count(options);
  if (done < wanted) {
    // A partial set would summarise, and merge with other shards, as if it were complete.
    std::cerr << "mrtt: " << interrupt.signal_name() << ": stopped after " << done << " of " << wanted
              << " trials; nothing written, so " << out.string() << "/{" << file_list << "} are missing (split long runs with --shard)\n";
    return interrupt.exit_code();
  }
  write_trials(out, trials, args.force);
  if (interrupt.interrupted()) {  // too late to stop anything: every trial had finished
    std::cerr << "mrtt: " << interrupt.signal_name() << ": every trial had finished; wrote " << out.string() << "/{"
              << file_list << "}\n";
    return interrupt.exit_code();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << scenario.name << ": " << done << " trials of " << scenario.steps << " steps, seeds " << options.seed << " + t";
  if (options.shard.count > 1) std::cout << " (shard " << options.shard.index << "/" << options.shard.count << ")";
  std::cout << ", in " << seconds << " s\n";
  for (const TrialSetting& setting : options.settings) {
    std::vector<double> errors;
    for (const TrialRow& row : trials.rows)
      if (row.setting == setting) errors.push_back(row.mean_error);
    const Statistic error = statistic_of(errors);
    std::cout << setting_name(setting) << ": mean estimation error " << error.mean << " ± " << error.std << " m";
    if (setting.association && setting.association->has_value()) {
      std::vector<double> distances;
      for (const TrialRow& row : trials.rows)
        if (row.setting == setting) distances.push_back(row.mean_gospa);
      const Statistic gospa = statistic_of(distances);
      std::cout << ", mean GOSPA " << gospa.mean << " ± " << gospa.std << " m";
    }
    std::cout << '\n';
  }
  std::cout << "wrote " << out.string() << "/{" << file_list << "}\n";
  return exit_ok;
}

int run_simulate(const SimulateArguments& args) {
  ExecutionSettings execution = args.execution;
  execution.max_memory_bytes = max_memory_bytes(args.max_memory);
  const std::vector<Algorithm> algorithms =
      args.algorithm.empty() ? std::vector<Algorithm>{} : parse_algorithm_list(args.algorithm, "--algorithm");
  if (args.trials) return run_trials(args, algorithms, execution);
  if (!args.shard.empty()) throw InvalidInput("--shard", "splits the trials of --trials K; a single run has none");
  if (algorithms.size() > 1) throw InvalidInput("--algorithm", "a list of algorithms needs --trials K (one run has one algorithm)");
  const std::vector<std::optional<Association>> associations = associations_of(args);
  if (associations.size() > 1)
    throw InvalidInput("--association", "a list of associations needs --trials K (one run tracks one way)");
  ScenarioOverrides overrides{args.seed, args.steps, std::nullopt};
  if (!algorithms.empty()) overrides.algorithm = algorithms.front();
  if (!associations.empty()) overrides.association = associations.front();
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
                      "Overrides tracker.algorithm: " + planners +
                          " (gather, distributed-greedy and auction need the scenario's communication section); with --trials a "
                          "comma-separated list, each run on every trial");
  command->add_option("--association", args->association,
                      "Overrides tracker.association: known (labelled measurements), gnn or jpda (unlabelled detections); "
                      "with --trials a comma-separated list, each run on every trial");
  command->add_option("--seed", args->seed, "Overrides the scenario's seed; with --trials the first trial's");
  command->add_option("--steps", args->steps, "Overrides the scenario's number of steps")
      ->check(integer_check(0, std::numeric_limits<int>::max()));
  command->add_option("--trials", args->trials,
                      "Closed-loop statistics: run the seeds seed .. seed+K-1 into trials.csv, summary.md, trials.svg and "
                      "trials.json (default --out out/simulate/<name>-trials)")
      ->check(integer_check(1, max_trials));
  command->add_option("--shard", args->shard, "With --trials: run the deterministic slice i of k (i/k); merge with simulate-merge");
  add_threads_option(command, args->execution.threads,
                     "Threads for the quality table, with --trials trials run in parallel (results do not depend on it)");
  add_max_memory_option(command, args->max_memory);
  command->add_option("--max-evaluations", args->execution.max_evaluations, "a resilient algorithm refuses a step needing more")
      ->check(positive_number)
      ->capture_default_str();
  add_max_input_size_option(command, args->max_input_size);
  command->add_flag("--force", args->force, "Replace the outputs in a non-empty output directory");
  return {command, [args] { return run_simulate(*args); }};
}

Subcommand add_simulate_merge_command(CLI::App& app) {
  return add_merge_command(app, "simulate-merge", "Combine the outputs of `simulate --trials K --shard i/k` runs", read_trials,
                           merge_trials, write_trials);
}

}  // namespace mrtt::cli
