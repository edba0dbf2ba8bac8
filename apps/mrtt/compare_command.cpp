#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <sstream>

#include "commands.hpp"
#include "interrupt.hpp"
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

/// "1.5,3,inf": each item parsed by `parse` (throws std::logic_error on a bad one), "inf" as
/// `unlimited`; InvalidInput naming `flag` for anything else.
template <typename Value, typename Parse>
std::vector<Value> parse_list(const std::string& text, const std::string& flag, Value unlimited, Parse parse) {
  std::vector<Value> values;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    std::size_t used = 0;
    try {
      values.push_back(item == "inf" ? unlimited : parse(item, &used));
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (item != "inf" && (used == 0 || used != item.size()))
      throw InvalidInput(flag, "expected a comma-separated list of numbers or inf, got \"" + item + "\"");
  }
  if (values.empty()) throw InvalidInput(flag, "expected at least one value");
  return values;
}

/// "1:8" (inclusive range) or "1,2,5".
std::vector<int> parse_targets(const std::string& text) {
  std::vector<int> values;
  try {
    if (const auto colon = text.find(':'); colon != std::string::npos) {
      const int first = std::stoi(text.substr(0, colon)), last = std::stoi(text.substr(colon + 1));
      if (first > last) throw InvalidInput("--targets", "empty range \"" + text + "\"");
      for (int m = first; m <= last; ++m) values.push_back(m);
    } else {
      std::stringstream list(text);
      for (std::string item; std::getline(list, item, ',');) values.push_back(std::stoi(item));
    }
  } catch (const std::logic_error&) {
    throw InvalidInput("--targets", "expected FIRST:LAST or a comma-separated list, got \"" + text + "\"");
  }
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<Algorithm> parse_algorithms(const std::string& text) {
  std::vector<Algorithm> algorithms;
  std::stringstream list(text);
  for (std::string name; std::getline(list, name, ',');) {
    const auto a = parse_algorithm(name);
    if (!a) throw InvalidInput("--algorithms", "unknown algorithm \"" + name + "\"");
    if (std::find(algorithms.begin(), algorithms.end(), *a) == algorithms.end()) algorithms.push_back(*a);
  }
  return algorithms;
}

Shard parse_shard(const std::string& text) {
  int index = 0, count = 0;
  char slash = 0;
  std::stringstream in(text);
  if (!(in >> index >> slash >> count) || slash != '/' || !in.eof())
    throw InvalidInput("--shard", "expected i/k, got \"" + text + "\"");
  return {index, count};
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
    options.threads = given.threads;
    if (command.count("--max-combinations")) options.max_combinations = given.max_combinations;
    if (command.count("--max-removal-sets")) options.max_removal_sets = given.max_removal_sets;
    if (command.count("--spare-robots")) options.spare_robots = given.spare_robots;
  }
  if (!args.targets.empty()) options.target_counts = parse_targets(args.targets);
  if (!args.algorithms.empty()) options.algorithms = parse_algorithms(args.algorithms);
  const double inf = std::numeric_limits<double>::infinity();
  const auto real = [](const std::string& item, std::size_t* used) { return std::stod(item, used); };
  if (!args.comm_ranges.empty()) options.comm_ranges = parse_list(args.comm_ranges, "--comm-range", inf, real);
  if (!args.drop_probabilities.empty()) options.drop_probabilities = parse_list(args.drop_probabilities, "--drop", inf, real);
  if (!args.hop_limits.empty())
    options.hop_limits = parse_list(args.hop_limits, "--hops", std::optional<int>{},
                                    [](const std::string& item, std::size_t* used) { return std::optional(std::stoi(item, used)); });
  if (!args.attacks.empty())
    options.attacks = parse_list(args.attacks, "--attacks", -1, [](const std::string& item, std::size_t* used) { return std::stoi(item, used); });
  // The message names the flag: validate() would name the option's field.
  for (int a : options.attacks)
    if (a < 0) throw InvalidInput("--attacks", "must be robot failures >= 0, e.g. 1,2,3");
  for (double r : options.comm_ranges)
    if (!(r >= 0.0)) throw InvalidInput("--comm-range", "must be >= 0 metres (inf: all-to-all)");
  for (double p : options.drop_probabilities)
    if (!(p >= 0.0 && p <= 1.0)) throw InvalidInput("--drop", "must be probabilities in [0, 1]");
  for (const std::optional<int>& h : options.hop_limits)
    if (h && *h < 1) throw InvalidInput("--hops", "must be >= 1 (inf: unlimited)");
  options.sensors = parse_sensor_choice(args.sensor, "--sensor");
  options.shard = parse_shard(args.shard);
  options.time_limit_seconds = time_limit_seconds(args.time_limit);
  options.max_memory_bytes = max_memory_bytes(args.max_memory);

  validate(options);  // before the output directory is made
  const auto start = std::chrono::steady_clock::now();
  // Refuse an occupied or unwritable output directory before the run, not after it.
  const std::vector<std::string> files = comparison_report_files(options);
  std::string file_list;
  for (const std::string& name : files) file_list += (file_list.empty() ? "" : ", ") + name;
  prepare_output_directory(args.out, files, args.force);
  const InterruptWatcher interrupt;
  std::vector<ComparisonRow> rows;
  {
    ProgressBar progress("trials");
    rows = run_comparison(options, std::ref(progress), interrupt.token());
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
  command->add_option("--team-size", o.team_size, "Robots per target n (N = n·M robots)")->check(CLI::Range(1, 10))->capture_default_str();
  command->add_option("--targets", args->targets, "Target counts: FIRST:LAST or a list, e.g. 1:8 or 2,4,8 (default 1:8)");
  command->add_option("--trials", o.trials, "Trials per target count")->check(CLI::Range(1, 1000000))->capture_default_str();
  command->add_option("--algorithms", args->algorithms,
                      "Comma-separated: greedy,optimal,exhaustive,relaxed-hungarian,lp-bound,random (the default: all "
                      "of these), gather,distributed-greedy,auction, resilient-greedy,backup-greedy,robust-local-search,robust-optimal");
  command->add_option("--sensor", args->sensor, "range, bearing, range_bearing, mixed or default")->capture_default_str();
  command->add_option("--seed", o.seed, "Seed of the whole comparison")->capture_default_str();
  command->add_option("--threads", o.threads, "Trials run in parallel (results do not depend on it)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  command->add_option("--shard", args->shard, "Run the deterministic slice i of k (i/k); merge with compare-merge")
      ->capture_default_str();
  command->add_option("--max-combinations", o.max_combinations, "exhaustive is skipped above this many assignments")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  command->add_option("--max-removal-sets", o.max_removal_sets,
                      "with --attacks: the worst case is exact up to this many removal sets, the greedy attack's bound beyond")
      ->check(CLI::PositiveNumber)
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
      ->check(CLI::Range(0, 10000))
      ->capture_default_str();
  return {command, [args, command] { return run_compare(*args, *command); }};
}

Subcommand add_compare_merge_command(CLI::App& app) {
  auto shards = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand("compare-merge", "Combine the outputs of `compare --shard i/k` runs");
  command->add_option("shards", *shards, "The shard output directories")->required();
  command->add_option("--out", *out, "Output directory")->required();
  command->add_flag("--force", *force, "Overwrite existing output files");
  return {command, [shards, out, force] {
            std::vector<StoredComparison> parts;
            for (const std::string& dir : *shards) parts.push_back(read_comparison(dir));
            const StoredComparison merged = merge_comparisons(parts);
            write_comparison(*out, merged, *force);
            std::cout << "merged " << parts.size() << " shards into " << *out << ": " << merged.rows.size() << " rows\n";
            return exit_ok;
          }};
}

}  // namespace mrtt::cli
