#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "number_flags.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/assign/set_packing.hpp"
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
  std::string max_memory, max_input_size;
  // The radio of the decentralized algorithms: each flag given replaces the instance file's field.
  std::optional<double> comm_range, drop_probability;
  std::optional<int> hops, max_rounds;
  std::string quality_table = "auto";
};

/// The instance's radio with the flags on top; a flag out of range is named as the flag.
Communication radio(const SolveArguments& args, std::optional<Communication> from_file) {
  if (args.comm_range && !(*args.comm_range >= 0.0))
    throw InvalidInput("--comm-range", "must be >= 0 metres (inf: all robots hear each other)");
  if (args.drop_probability && !(*args.drop_probability >= 0.0 && *args.drop_probability <= 1.0))
    throw InvalidInput("--drop", "must be a probability in [0, 1]");
  if (args.hops && *args.hops < 1) throw InvalidInput("--hops", "must be >= 1; leave it out for unlimited");
  if (args.max_rounds && *args.max_rounds < 1) throw InvalidInput("--max-rounds", "must be >= 1");
  Communication c = from_file.value_or(Communication{});
  if (args.comm_range) c.comm_range = *args.comm_range;
  if (args.drop_probability) c.drop_probability = *args.drop_probability;
  if (args.hops) c.hops = *args.hops;
  if (args.max_rounds) c.max_rounds = *args.max_rounds;
  return c;
}

InstanceFile load_instance(const std::string& path, const InputLimits& limits) {
  if (path != "-") {
    try {
      return read_instance_file(path, limits);
    } catch (const InvalidInput&) {
      if (reads_as(path, [&](const std::string& p) { return load_scenario(p, {}, limits); }))
        throw InvalidInput(path, "a scenario, not an instance (one planning step); run it with `mrtt simulate " + path + "`");
      throw;
    }
  }
  return parse_instance_file(read_bounded(std::cin, "<stdin>", limits), "<stdin>", limits);
}

/// The radio's flags that were given, e.g. "--comm-range, --drop"; empty when none was.
std::string radio_flags_given(const SolveArguments& args) {
  std::string given;
  const auto add = [&](bool present, const char* flag) {
    if (present) given.append(given.empty() ? "" : ", ").append(flag);
  };
  add(args.comm_range.has_value(), "--comm-range");
  add(args.drop_probability.has_value(), "--drop");
  add(args.hops.has_value(), "--hops");
  add(args.max_rounds.has_value(), "--max-rounds");
  return given;
}

/// A radio flag means nothing to an algorithm without a radio: refused, naming the ones that have
/// one. --comm-range beside the instance's explicit links changes nothing: said, not refused.
void check_radio_flags(const SolveArguments& args, const std::optional<Communication>& from_file) {
  const std::string given = radio_flags_given(args);
  const auto algorithm = parse_algorithm(args.algorithm);
  if (!given.empty() && !(algorithm && is_decentralized(*algorithm))) {
    std::string names;
    for (Algorithm a : all_algorithms())
      if (is_decentralized(a)) names.append(names.empty() ? "" : ", ").append(to_string(a));
    throw InvalidInput(given, "only the decentralized algorithms (" + names + ") use the radio, not --algorithm " + args.algorithm);
  }
  if (args.comm_range && from_file && from_file->links)
    std::cerr << "mrtt: warning: --comm-range: not used, the instance's communication.links say who hears whom\n";
}

int run_solve(SolveArguments& args) {
  SolveOptions& options = args.options;
  options.time_limit_seconds = time_limit_seconds(args.time_limit);
  options.max_memory_bytes = max_memory_bytes(args.max_memory);
  const auto [instance, communication] = load_instance(args.instance_path, input_limits(args.max_input_size));
  check_radio_flags(args, communication);
  options.communication = radio(args, communication);
  if (args.quality_table != "auto") options.quality_table = args.quality_table == "sparse" ? TableKind::sparse : TableKind::dense;
  if (args.algorithm == "all") {
    const std::vector<AlgorithmRun> runs = solve_all(instance, options);
    if (args.format == "json")
      std::cout << results_to_json(runs);
    else
      print_comparison(std::cout, runs);
    return exit_ok;
  }
  options.algorithm = *parse_algorithm(args.algorithm);  // checked by CLI11
  const SolveResult result = solve(instance, options);
  if (args.format == "json")
    std::cout << result_to_json(result);
  else
    print_text_report(std::cout, instance, result);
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
      ->check(integer_check(1, max_threads))
      ->capture_default_str();
  add_time_limit_option(command, args->time_limit, "for the optimal MILP");
  command->add_option("--max-combinations", args->options.max_combinations,
                      "exhaustive refuses instances with more feasible assignments")
      ->check(positive_number)
      ->capture_default_str();
  command->add_option("--seed", args->options.seed, "Seed of the random assignment")->capture_default_str();
  command->add_option("--attacks", args->options.attacks,
                      "Robot failures: the resilient algorithms plan for them; every plan reports its worst case")
      ->check(integer_check(0, 100000));
  command->add_option("--max-evaluations", args->options.max_evaluations, "the resilient algorithms refuse larger instances")
      ->check(positive_number)
      ->capture_default_str();
  command->add_option("--max-removal-sets", args->options.max_removal_sets,
                      "with --attacks: the worst case is exact up to this many removal sets, the greedy attack's bound beyond")
      ->check(positive_number)
      ->capture_default_str();
  add_max_memory_option(command, args->max_memory);
  add_max_input_size_option(command, args->max_input_size);
  // The decentralized algorithms' radio (DESIGN.md §6); each flag overrides the instance's "communication".
  command->add_option("--comm-range", args->comm_range, "Robots this close hear each other (m; inf: all, the default)")
      ->check(real_number_or_inf);
  command->add_option("--drop", args->drop_probability, "Probability in [0, 1] that a delivery is lost (default 0)")
      ->check(real_number);
  command->add_option("--hops", args->hops, "Deliveries a message is relayed over, >= 1 (default unlimited)")
      ->check(integer_check());
  command->add_option("--max-rounds", args->max_rounds, "Rounds before undecided robots go idle (default: enough)")
      ->check(integer_check());
  command->add_option("--quality-table", args->quality_table,
                      "Table of greedy, optimal, lp-bound and relaxed-hungarian: sparse (robots in reach only), dense, or auto")
      ->check(CLI::IsMember({"auto", "dense", "sparse"}))
      ->capture_default_str();
  return {command, [args] { return run_solve(*args); }};
}

}  // namespace mrtt::cli
