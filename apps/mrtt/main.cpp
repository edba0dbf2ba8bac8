#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "mrtt/error.hpp"
#include "mrtt/vector_isa.hpp"

namespace {

/// The library words no remedy; this is the CLI's, in its flags.
std::string remedy(const mrtt::LimitExceeded& refusal) {
  switch (refusal.kind()) {
    case mrtt::Limit::memory_bytes: return "raise the limit with --max-memory";
    case mrtt::Limit::assignments: return "raise the limit with --max-combinations, or use --algorithm optimal";
    case mrtt::Limit::evaluations: return "raise the limit with --max-evaluations, or use a cheaper algorithm (robust-local-search, backup-greedy, greedy)";
    case mrtt::Limit::input_bytes: return "raise the limit with --max-input-size";
    case mrtt::Limit::tracks: return "raise max_tracks in the tracker file (--tracker), or lower the clutter the scans hold";
    case mrtt::Limit::search_cells: return "give the scenario's search map larger cells (search.cell), or raise search.max_cells";
  }
  return "";
}

/// The flag of a library option the CLI sets from one (SolveOptions, CompareOptions), so that a
/// refused value is named as the user typed it; any other location as it is.
std::string as_flag(const std::string& where) {
  for (const char* option : {"max_combinations", "max_evaluations", "max_removal_sets"})
    if (where == option) {
      std::string flag = "--" + where;
      std::replace(flag.begin(), flag.end(), '_', '-');
      return flag;
    }
  return where;
}

int report(const std::string& message, int exit_code) {
  std::cerr << "mrtt: error: " << message << '\n';
  return exit_code;
}

/// A command's exit code, unless its output did not all reach stdout: a closed pipe whose SIGPIPE
/// is ignored (by default SIGPIPE ends the process, as it does every tool), or a full disk.
int flushed(int exit_code) {
  if (std::cout.flush()) return exit_code;
  return report("standard output: could not write all of the output", mrtt::cli::exit_io_error);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mrtt::cli;
  CLI::App app{"mrtt: assign robots with actions to track targets"};
  app.set_version_flag("--version", std::string("mrtt ")
                                        .append(MRTT_VERSION)
                                        .append(" (quality kernels: ")
                                        .append(mrtt::to_string(mrtt::vector_isa()))
                                        .append(")"));
  app.require_subcommand(1);
  const Subcommand subcommands[] = {add_solve_command(app), add_random_instance_command(app), add_compare_command(app),
                                    add_compare_merge_command(app), add_simulate_command(app), add_simulate_merge_command(app),
                                    add_track_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_bad_input;
  }
  try {
    for (const Subcommand& subcommand : subcommands)
      if (subcommand.app->parsed()) return flushed(subcommand.run());
  } catch (const mrtt::InvalidInput& e) {
    return report(e.where().empty() ? e.problem() : as_flag(e.where()) + ": " + e.problem(), exit_bad_input);
  } catch (const mrtt::LimitExceeded& e) {
    return report(std::string(e.what()) + "; " + remedy(e), exit_limit_exceeded);
  } catch (const mrtt::IoError& e) {
    const bool exists = e.code() == std::errc::file_exists;
    return report(std::string(e.what()) + (exists ? " (use --force to overwrite)" : ""), exit_io_error);
  } catch (const mrtt::Unsupported& e) {
    return report(e.what(), exit_unsupported);
  } catch (const mrtt::SolverError& e) {
    return report(e.what(), exit_failure);
  } catch (const std::exception& e) {  // anything unforeseen
    return report(e.what(), exit_failure);
  }
  return exit_failure;
}
