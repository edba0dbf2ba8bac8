#include <iostream>

#include "commands.hpp"
#include "mrtt/error.hpp"
#include "mrtt/quality/vector_isa.hpp"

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
                                    add_compare_merge_command(app), add_simulate_command(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? exit_ok : exit_bad_input;
  }
  try {
    for (const Subcommand& subcommand : subcommands)
      if (subcommand.app->parsed()) return subcommand.run();
  } catch (const mrtt::InvalidInput& e) {
    std::cerr << "mrtt: error: " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "mrtt: error: " << e.what() << '\n';
    return exit_failure;
  }
  return exit_failure;
}
