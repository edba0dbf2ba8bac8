#pragma once
/// The subcommands of the `mrtt` tool: each registers its options and returns the action to run.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <sstream>
#include <vector>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "mrtt/assign/algorithm.hpp"
#include "mrtt/error.hpp"
#include "mrtt/experiment/compare.hpp"
#include "mrtt/execution_settings.hpp"
#include "mrtt/format/input_limits.hpp"
#include "mrtt/memory_limit.hpp"
#include "number_flags.hpp"

namespace mrtt::cli {

/// A registered subcommand and what to run when it was given; `run` returns the exit code.
struct Subcommand {
  CLI::App* app;
  std::function<int()> run;
};

Subcommand add_solve_command(CLI::App& app);
Subcommand add_random_instance_command(CLI::App& app);
Subcommand add_compare_command(CLI::App& app);
Subcommand add_compare_merge_command(CLI::App& app);
Subcommand add_simulate_command(CLI::App& app);
Subcommand add_simulate_merge_command(CLI::App& app);
Subcommand add_track_command(CLI::App& app);

/// --threads INT, the same range in every command, so that a count the library would refuse is
/// refused here naming the flag.
inline void add_threads_option(CLI::App* command, int& threads, const std::string& description) {
  command->add_option("--threads", threads, description)->check(integer_check(1, max_threads))->capture_default_str();
}

/// --max-memory SIZE (e.g. 4G): registered with the text kept, parsed when the command runs so
/// that a bad value is reported like any other bad input.
inline void add_max_memory_option(CLI::App* command, std::string& text) {
  command->add_option("--max-memory", text,
                      "Refuse requests estimated to need more memory, e.g. 4G or 512M (default: half the physical memory)");
}

/// The bytes --max-memory gave; 0 (the default limit) when it was not given.
inline std::size_t max_memory_bytes(const std::string& text) {
  return text.empty() ? 0 : parse_bytes(text, "--max-memory");
}

/// --max-input-size SIZE: input files (and stdin) above it are refused before they are read.
inline void add_max_input_size_option(CLI::App* command, std::string& text) {
  command->add_option("--max-input-size", text, "Refuse larger input files, e.g. 256M (default: 64M)");
}

/// The limits of reading the command's input files: --max-input-size (kept as text, as
/// --max-memory), and the memory limit a scenario's expansion is held to.
inline InputLimits input_limits(const std::string& max_input_size, std::size_t max_memory = 0) {
  return {max_input_size.empty() ? default_max_input_bytes : parse_bytes(max_input_size, "--max-input-size"), max_memory};
}

/// --time-limit SECONDS: absent means no limit, as in the library; 0 or less is refused here
/// so that the message names the flag.
inline void add_time_limit_option(CLI::App* command, std::optional<double>& seconds, const std::string& what) {
  command->add_option("--time-limit", seconds, "Seconds " + what + " (n >= 2), > 0; default: until proven optimal");
}

inline std::optional<double> time_limit_seconds(std::optional<double> seconds) {
  if (seconds && !(*seconds > 0.0))
    throw InvalidInput("--time-limit", "must be positive seconds; leave it out for no limit");
  return seconds;
}

/// --shard i/k (compare and simulate --trials): two decimal integers, 0 <= i < k; anything else
/// ("x", "-1/3", "3/3", "1/0", "nan/2", "1/3 ") is refused naming --shard.
inline Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const IntegerText index = decimal_integer(std::string_view(text).substr(0, slash)),
                    count = slash == std::string::npos ? IntegerText{0, IntegerText::Error::malformed}
                                                       : decimal_integer(std::string_view(text).substr(slash + 1));
  if (index.error != IntegerText::Error::none || count.error != IntegerText::Error::none || count.value < 1 ||
      index.value < 0 || index.value >= count.value)
    throw InvalidInput("--shard", "expected i/k with integers 0 <= i < k, got \"" + text + "\"");
  return {index.value, count.value};
}

/// The items of a comma-separated list ("1.5,3,inf"), each read by `parse` into a value or a
/// refusal naming it; a value given twice counts once (as --targets and --algorithms do), so
/// that no setting runs twice.
template <typename Parse>
auto parse_list(const std::string& text, const std::string& flag, const std::string& what, Parse parse) {
  std::vector<typename decltype(parse(std::string_view()))::value_type> values;
  const auto refuse = [&](std::string_view item) {
    return InvalidInput(flag, "expected a comma-separated list of " + what + ", got \"" + std::string(item) + "\"");
  };
  if (text.empty() || text.back() == ',') throw refuse(text);
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    const auto value = parse(std::string_view(item));
    if (!value) throw refuse(item);
    if (std::find(values.begin(), values.end(), *value) == values.end()) values.push_back(*value);
  }
  return values;
}

/// A comma-separated list of algorithm names (--algorithms, simulate's --algorithm), each once in
/// the order first given; an unknown or empty name is refused naming `flag`.
inline std::vector<Algorithm> parse_algorithm_list(const std::string& text, const std::string& flag) {
  std::vector<Algorithm> algorithms;
  std::stringstream list(text);
  std::string name;
  const auto unknown = [&] { return InvalidInput(flag, "unknown algorithm \"" + name + "\""); };
  while (std::getline(list, name, ',')) {
    const auto a = parse_algorithm(name);
    if (!a) throw unknown();
    if (std::find(algorithms.begin(), algorithms.end(), *a) == algorithms.end()) algorithms.push_back(*a);
  }
  name.clear();
  if (algorithms.empty() || text.back() == ',') throw unknown();
  return algorithms;
}

/// True when `read(path)` succeeds: a file given to the wrong command is then named for what it is.
template <class Read>
bool reads_as(const std::string& path, Read read) {
  try {
    read(path);
    return true;
  } catch (const Error&) {
    return false;
  }
}

/// Exit codes shared by every subcommand (docs/robustness.md lists them): one per error class.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;         ///< SolverError or any other failure
inline constexpr int exit_bad_input = 2;       ///< InvalidInput, and options CLI11 rejects
inline constexpr int exit_limit_exceeded = 3;  ///< LimitExceeded: refused above a limit
inline constexpr int exit_io_error = 4;        ///< IoError: a file cannot be read or written, or exists
inline constexpr int exit_unsupported = 5;     ///< Unsupported: this machine cannot do it

/// A command that combines the output directories of shards into what one run writes
/// (compare-merge, simulate-merge): `read(dir, limits)` each, `merge` them, `write(out, merged, force)`.
template <class Read, class Merge, class Write>
Subcommand add_merge_command(CLI::App& app, const std::string& name, const std::string& description, Read read, Merge merge,
                             Write write) {
  struct Arguments {
    std::vector<std::string> shards;
    std::string out, max_input_size;
    bool force = false;
  };
  auto args = std::make_shared<Arguments>();
  CLI::App* command = app.add_subcommand(name, description);
  command->add_option("shards", args->shards, "The shard output directories")->required();
  command->add_option("--out", args->out, "Output directory")->required();
  command->add_flag("--force", args->force, "Overwrite existing output files");
  add_max_input_size_option(command, args->max_input_size);
  return {command, [args, read, merge, write] {
            const InputLimits limits = input_limits(args->max_input_size);
            std::vector<decltype(read(std::string(), limits))> parts;
            for (const std::string& dir : args->shards) parts.push_back(read(dir, limits));
            const auto merged = merge(parts);
            write(args->out, merged, args->force);
            std::cout << "merged " << parts.size() << " shards into " << args->out << ": " << merged.rows.size() << " rows\n";
            return exit_ok;
          }};
}

}  // namespace mrtt::cli
