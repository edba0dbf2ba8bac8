#pragma once
/// The subcommands of the `mrtt` tool: each registers its options and returns the action to run.

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

#include "mrtt/memory_limit.hpp"
#include "mrtt/model/sensor.hpp"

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

/// --sensor: "default" (empty: by team size), "mixed", or one sensor kind.
std::vector<SensorKind> sensor_choice(const std::string& name);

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

/// Exit codes shared by every subcommand.
inline constexpr int exit_ok = 0;
inline constexpr int exit_failure = 1;
inline constexpr int exit_bad_input = 2;

}  // namespace mrtt::cli
