#include <iostream>
#include <iterator>

#include "commands.hpp"
#include "mrtt/assign/solve.hpp"
#include "mrtt/error.hpp"
#include "mrtt/io/instance_json.hpp"
#include "text_report.hpp"

namespace mrtt::cli {

namespace {

struct SolveArguments {
  std::string instance_path;
  std::string algorithm = "greedy";
  std::string format = "text";
  int threads = 1;
};

Instance load_instance(const std::string& path) {
  if (path != "-") return read_instance_json(path);
  const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
  return parse_instance_json(text, "<stdin>");
}

int run_solve(const SolveArguments& args) {
  const auto algorithm = parse_algorithm(args.algorithm);
  if (!algorithm) throw InvalidInput("--algorithm", "unknown algorithm \"" + args.algorithm + "\"");
  const Instance instance = load_instance(args.instance_path);
  const Assignment assignment = solve(instance, {.algorithm = *algorithm, .threads = args.threads});
  if (args.format == "json")
    std::cout << assignment_to_json(assignment);
  else
    print_text_report(std::cout, instance, assignment);
  return exit_ok;
}

}  // namespace

Subcommand add_solve_command(CLI::App& app) {
  auto args = std::make_shared<SolveArguments>();
  CLI::App* command = app.add_subcommand("solve", "Assign robots with actions to the targets of one planning step");
  command->add_option("instance", args->instance_path, "Instance file (JSON, see docs/formats.md); - reads stdin")
      ->required();
  command->add_option("--algorithm", args->algorithm, "Assignment algorithm")
      ->check(CLI::IsMember({"greedy"}))
      ->capture_default_str();
  command->add_option("--format", args->format, "Output format")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();
  command->add_option("--threads", args->threads, "Worker threads (results do not depend on it)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  return {command, [args] { return run_solve(*args); }};
}

}  // namespace mrtt::cli
