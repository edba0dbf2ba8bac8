#include <iomanip>
#include <iostream>
#include <iterator>

#include "commands.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/result_json.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "text_report.hpp"

namespace mrtt::cli {

namespace {

struct SolveArguments {
  std::string instance_path;
  std::string algorithm = "greedy";
  std::string format = "text";
  SolveOptions options;
  std::optional<double> time_limit;
  std::string max_memory;
};

Instance load_instance(const std::string& path) {
  if (path != "-") {
    try {
      return read_instance_json(path);
    } catch (const InvalidInput&) {
      if (reads_as(path, [](const std::string& p) { return load_scenario(p); }))
        throw InvalidInput(path, "a scenario, not an instance (one planning step); run it with `mrtt simulate " + path + "`");
      throw;
    }
  }
  const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  return parse_instance_json(text, "<stdin>");
}

int run_solve(SolveArguments& args) {
  SolveOptions& options = args.options;
  options.time_limit_seconds = time_limit_seconds(args.time_limit);
  options.max_memory_bytes = max_memory_bytes(args.max_memory);
  const Instance instance = load_instance(args.instance_path);
  if (args.algorithm == "all") {
    const std::vector<AlgorithmRun> runs = solve_all(instance, options);
    if (args.format == "json")
      std::cout << comparison_to_json(runs);
    else
      print_comparison(std::cout, runs);
    return exit_ok;
  }
  options.algorithm = *parse_algorithm(args.algorithm);  // checked by CLI11
  const Assignment assignment = solve(instance, options);
  if (args.format == "json")
    std::cout << assignment_to_json(assignment);
  else
    print_text_report(std::cout, instance, assignment);
  return exit_ok;
}

}  // namespace

Subcommand add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArguments>();
  std::vector<std::string> algorithm_names;
  for (Algorithm a : all_algorithms()) algorithm_names.emplace_back(to_string(a));
  algorithm_names.emplace_back("all");

  CLI::App* command = app.add_subcommand("solve", "Assign robots with actions to the targets of one planning step");
  command->add_option("instance", args->instance_path, "Instance file (JSON, see docs/formats.md); - reads stdin")
      ->required();
  command->add_option("--algorithm", args->algorithm, "Assignment algorithm or bound; all: every one that fits the limits")
      ->check(CLI::IsMember(algorithm_names))
      ->capture_default_str();
  command->add_option("--format", args->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  command->add_option("--threads", args->options.threads, "Worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  add_time_limit_option(command, args->time_limit, "for the optimal MILP");
  command->add_option("--max-combinations", args->options.max_combinations,
                      "exhaustive refuses instances with more feasible assignments")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--seed", args->options.seed, "Seed of the random assignment")->capture_default_str();
  add_max_memory_option(command, args->max_memory);
  return {command, [args] { return run_solve(*args); }};
}

}  // namespace mrtt::cli
