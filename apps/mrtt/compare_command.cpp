#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string_view>

#include "commands.hpp"
#include "interrupt.hpp"
#include "number_flags.hpp"
#include "progress_bar.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/output_file.hpp"
#include "mrtt/nearest_name.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/report/comparison_report.hpp"

namespace mrtt::cli {

namespace {

struct CompareArguments {
  std::string preset;
  std::string targets;
  std::string algorithms;
  std::string sensor = "default";
  std::string shard = "0/1";
  std::string out;
  std::optional<double> time_limit;
  std::string max_memory;
  bool force = false;
  std::string comm_ranges, drop_probabilities, hop_limits;  ///< comma-separated; "inf": unlimited
  std::string attacks;                                      ///< comma-separated α
  CompareOptions options;
};

/// An int list item; one beyond int is refused here, naming its range.
std::optional<int> int_item(std::string_view item, const std::string& flag) {
  const IntegerText parsed = decimal_integer(item);
  if (parsed.error == IntegerText::Error::out_of_range)
    throw InvalidInput(flag, "\"" + std::string(item) + "\" is out of range (at most " + std::to_string(std::numeric_limits<int>::max()) + ")");
  if (parsed.error != IntegerText::Error::none) return std::nullopt;
  return parsed.value;
}

/// "1:8" (inclusive range) or "1,2,5", merged and sorted.
std::vector<int> parse_targets(const std::string& text) {
  std::vector<int> values;
  if (const auto colon = text.find(':'); colon != std::string::npos) {
    const std::optional<int> first = int_item(std::string_view(text).substr(0, colon), "--targets"),
                             last = int_item(std::string_view(text).substr(colon + 1), "--targets");
    if (!first || !last) throw InvalidInput("--targets", "expected FIRST:LAST or a comma-separated list, got \"" + text + "\"");
    if (*first > *last) throw InvalidInput("--targets", "empty range \"" + text + "\"");
    for (int m = *first; m <= *last; ++m) values.push_back(m);
  } else {
    values = parse_list(text, "--targets", "integers (or FIRST:LAST)", [](std::string_view item) { return int_item(item, "--targets"); });
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

int run_compare(CompareArguments& args, const CLI::App& command) {
  CompareOptions options = args.options;
  if (!args.preset.empty()) {
    const auto preset = compare_preset(args.preset);
    if (!preset)
      throw InvalidInput("--preset", "unknown preset \"" + args.preset + "\"" +
                                         did_you_mean(args.preset, compare_preset_names()));
    const CompareOptions given = options;
    options = *preset;
    // Explicit options refine the preset.
    if (command.count("--team-size")) options.team_size = given.team_size;
    if (command.count("--trials")) options.trials = given.trials;
    options.seed = given.seed;
    options.execution.threads = given.execution.threads;
    if (command.count("--max-combinations")) options.max_combinations = given.max_combinations;
    if (command.count("--max-removal-sets")) options.max_removal_sets = given.max_removal_sets;
    if (command.count("--spare-robots")) options.spare_robots = given.spare_robots;
    if (command.count("--max-evaluations")) options.execution.max_evaluations = given.execution.max_evaluations;
  }
  if (!args.targets.empty()) options.target_counts = parse_targets(args.targets);
  if (!args.algorithms.empty()) options.algorithms = parse_algorithm_list(args.algorithms, "--algorithms");
  // A list given empty is refused, not taken for the default.
  const auto finite = [](std::string_view item) {
    const std::optional<double> value = decimal_number(item);
    return value && std::isfinite(*value) ? value : std::nullopt;
  };
  if (command.count("--comm-range"))
    options.comm_ranges = parse_list(args.comm_ranges, "--comm-range", "numbers or inf", decimal_number);
  if (command.count("--drop")) options.drop_probabilities = parse_list(args.drop_probabilities, "--drop", "numbers", finite);
  if (command.count("--hops"))
    options.hop_limits =
        parse_list(args.hop_limits, "--hops", "integers or inf", [](std::string_view item) -> std::optional<std::optional<int>> {
          if (item == "inf") return std::optional<std::optional<int>>(std::in_place);  // unlimited: no hop limit
          const std::optional<int> hops = int_item(item, "--hops");
          return hops ? std::optional<std::optional<int>>(std::in_place, *hops) : std::nullopt;
        });
  if (command.count("--attacks"))
    options.attacks = parse_list(args.attacks, "--attacks", "integers", [](std::string_view item) { return int_item(item, "--attacks"); });
  // A swept radio means nothing without an algorithm that uses it.
  std::string radio_flags;
  for (const char* flag : {"--comm-range", "--drop", "--hops"})
    if (command.count(flag)) radio_flags.append(radio_flags.empty() ? "" : ", ").append(flag);
  if (!radio_flags.empty() && !sweeps_radio(options))
    throw InvalidInput(radio_flags, "only the decentralized algorithms (gather, distributed-greedy, auction) use the radio; none is in --algorithms");
  // The message names the flag: validate() would name the option's field.
  for (int a : options.attacks)
    if (a < 0) throw InvalidInput("--attacks", "must be robot failures >= 0, e.g. 1,2,3");
  for (double r : options.comm_ranges)
    if (!(r >= 0.0)) throw InvalidInput("--comm-range", "must be >= 0 metres (inf: all-to-all)");
  for (double p : options.drop_probabilities)
    if (!(p >= 0.0 && p <= 1.0)) throw InvalidInput("--drop", "must be probabilities in [0, 1]");
  for (const std::optional<int>& h : options.hop_limits) check_hop_or_round_limit(h, "--hops");
  options.sensors = parse_sensor_choice(args.sensor, "--sensor");
  options.shard = parse_shard(args.shard);
  options.execution.time_limit_seconds = time_limit_seconds(args.time_limit);
  options.execution.max_memory_bytes = max_memory_bytes(args.max_memory);

  validate(options);  // before the output directory is made
  const auto start = std::chrono::steady_clock::now();
  // Refuse an occupied or unwritable output directory before the run, not after it.
  const std::vector<std::string> files = comparison_report_files(options);
  std::string file_list;
  for (const std::string& name : files) file_list += (file_list.empty() ? "" : ", ") + name;
  prepare_output_directory(args.out, files, args.force);
  const InterruptWatcher interrupt;
  options.execution.stop = interrupt.token();
  std::vector<ComparisonRow> rows;
  {
    ProgressBar progress("trials");
    rows = run_comparison(options, std::ref(progress));
  }
  const std::size_t trials_done = rows.size() / comparison_rows_per_trial(options), trials = shard_trial_count(options);
  if (interrupt.interrupted() && trials_done < trials) {
    // A partial grid would summarise, and merge with other shards, as if it were complete.
    std::cerr << "mrtt: " << interrupt.signal_name() << ": stopped after " << trials_done << " of " << trials
              << " trials; nothing written, so " << args.out << "/{" << file_list
              << "} are missing (split long runs with --shard)\n";
    return interrupt.exit_code();
  }
  write_comparison(args.out, {options, rows}, args.force);
  if (interrupt.interrupted()) {  // too late to stop anything: every trial had finished
    std::cerr << "mrtt: " << interrupt.signal_name() << ": every trial had finished; wrote " << args.out << "/{"
              << file_list << "}\n";
    return interrupt.exit_code();
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << args.out << "/{" << file_list << "}: " << rows.size()
            << " rows in " << seconds << " s\n";
  return exit_ok;
}

}  // namespace

Subcommand add_compare_command(CLI::App& app) {
  auto args = std::make_shared<CompareArguments>();
  CompareOptions& o = args->options;
  CLI::App* command = app.add_subcommand("compare", "Monte-Carlo comparison of the algorithms (the paper's Figs. 8-9)");
  std::string presets;
  for (const std::string& name : compare_preset_names()) presets += (presets.empty() ? "" : ", ") + name;
  command->add_option("--preset", args->preset, "One of: " + presets);
  command->add_option("--team-size", o.team_size, "Robots per target n (N = n·M robots)")->check(integer_check(1, 10))->capture_default_str();
  command->add_option("--targets", args->targets, "Target counts: FIRST:LAST or a list, e.g. 1:8 or 2,4,8 (default 1:8)");
  command->add_option("--trials", o.trials, "Trials per target count")->check(integer_check(1, 1000000))->capture_default_str();
  command->add_option("--algorithms", args->algorithms,
                      "Comma-separated: greedy,optimal,exhaustive,relaxed-hungarian,lp-bound,random (the default: all "
                      "of these), gather,distributed-greedy,auction, resilient-greedy,backup-greedy,robust-local-search,robust-optimal");
  command->add_option("--sensor", args->sensor, "range, bearing, range_bearing, mixed or default")->capture_default_str();
  command->add_option("--seed", o.seed, "Seed of the whole comparison")->capture_default_str();
  add_threads_option(command, o.execution.threads, "Trials run in parallel (results do not depend on it)");
  command->add_option("--shard", args->shard, "Run the deterministic slice i of k (i/k); merge with compare-merge")
      ->capture_default_str();
  command->add_option("--max-combinations", o.max_combinations, "exhaustive is skipped above this many assignments")
      ->check(positive_number)
      ->capture_default_str();
  command->add_option("--max-evaluations", o.execution.max_evaluations, "a resilient algorithm is skipped on trials needing more evaluations")
      ->check(positive_number)
      ->capture_default_str();
  command->add_option("--max-removal-sets", o.max_removal_sets,
                      "with --attacks: the worst case is exact up to this many removal sets, the greedy attack's bound beyond")
      ->check(positive_number)
      ->capture_default_str();
  add_time_limit_option(command, args->time_limit, "per optimal MILP");
  command->add_option("--out", args->out, "Output directory")->required();
  add_max_memory_option(command, args->max_memory);
  command->add_flag("--force", args->force, "Overwrite existing output files");
  // Swept for gather, distributed-greedy and auction: each runs once per combination.
  command->add_option("--comm-range", args->comm_ranges, "Comm ranges (m), e.g. 1.5,3,inf (default inf: all-to-all)");
  command->add_option("--drop", args->drop_probabilities, "Drop probabilities, e.g. 0,0.1,0.3 (default 0)");
  command->add_option("--hops", args->hop_limits, "Hop limits, e.g. 1,2,inf (default inf: unlimited)");
  // Every algorithm runs once per α and reports its plan's worst case (DESIGN.md §8).
  command->add_option("--attacks", args->attacks, "Robot failures α, e.g. 1,2,3 (default: none)");
  command->add_option("--spare-robots", o.spare_robots, "Robots beyond n·M, the resilient plans' backups")
      ->check(integer_check(0, 10000))
      ->capture_default_str();
  return {command, [args, command] { return run_compare(*args, *command); }};
}

Subcommand add_compare_merge_command(CLI::App& app) {
  return add_merge_command(app, "compare-merge", "Combine the outputs of `compare --shard i/k` runs", read_comparison,
                           merge_comparisons, write_comparison);
}

}  // namespace mrtt::cli
