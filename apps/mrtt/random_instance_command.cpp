#include <iostream>

#include "commands.hpp"
#include "number_flags.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/output_file.hpp"

namespace mrtt::cli {

namespace {

struct RandomInstanceArguments {
  RandomInstanceOptions options;
  std::string sensor = "default";
  std::string output;
  bool force = false;
};

int run_random_instance(RandomInstanceArguments& args) {
  args.options.sensors = parse_sensor_choice(args.sensor, "--sensor");
  const std::string json = instance_to_json(random_instance(args.options));
  if (args.output.empty() || args.output == "-")
    std::cout << json;
  else
    write_output_file(args.output, json, args.force);
  return exit_ok;
}

}  // namespace

Subcommand add_random_instance_command(CLI::App& app) {
  auto args = std::make_shared<RandomInstanceArguments>();
  RandomInstanceOptions& o = args->options;
  CLI::App* command =
      app.add_subcommand("random-instance", "Write a random instance drawn like the paper's comparison");
  command->add_option("--robots", o.robots, "Number of robots N")->required()->check(integer_check(0, 1000000));
  command->add_option("--targets", o.targets, "Number of targets M")->required()->check(integer_check(0, 1000000));
  command->add_option("--team-size", o.team_size, "Robots per target n")->required()->check(integer_check(1, 1000));
  command->add_option("--sensor", args->sensor,
                      "range, bearing, range_bearing, mixed, or default (range_bearing for n = 1, else range)")
      ->check(CLI::IsMember({"default", "range", "bearing", "range_bearing", "mixed"}))
      ->capture_default_str();
  command->add_option("--seed", o.seed, "Random seed")->capture_default_str();
  command->add_option("--world", o.world, "Side of the square world in metres")
      ->check(positive_number)
      ->capture_default_str();
  command->add_option("--density", o.robot_density,
                      "Robots per square metre; sets the world's side to sqrt(robots / density) (replaces --world)")
      ->check(positive_number)
      ->excludes(command->get_option("--world"));
  command->add_option("--max-range", o.max_range, "The robots' sensing range in metres (inf: unlimited)")
      ->check(positive_number_or_inf)
      ->capture_default_str();
  command->add_option("-o,--output", args->output, "Write to this file instead of stdout");
  command->add_flag("--force", args->force, "Overwrite an existing output file");
  return {command, [args] { return run_random_instance(*args); }};
}

}  // namespace mrtt::cli
