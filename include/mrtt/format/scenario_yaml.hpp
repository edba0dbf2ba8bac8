#pragma once
/// Scenario files: YAML in (docs/simulation.md documents the format), JSON out, and the
/// scenarios shipped in scenarios/, compiled in.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/experiment/trials.hpp"
#include "mrtt/format/figure_settings.hpp"
#include "mrtt/format/input_limits.hpp"
#include "mrtt/sim/scenario.hpp"

namespace mrtt {

/// Values given on the command line, applied before robots are placed at random.
struct ScenarioOverrides {
  std::optional<std::uint64_t> seed{};
  std::optional<int> steps{};
  std::optional<Algorithm> algorithm{};
  /// tracker.association: an outer value replaces the file's (an inner none: known).
  std::optional<std::optional<Association>> association{};
};

/// A scenario file: the scenario, and how its figures look (its `outputs` section).
struct ScenarioFile {
  Scenario scenario{};
  FigureSettings figures{};
};

/// Parses and validates a YAML scenario. `source` names it in errors, which read
/// "<source>:<line>: <field>: <problem>" (InvalidInput). Robots given as a count are placed
/// uniformly at random in the world with the (possibly overridden) seed. Refused before it is
/// loaded: a text above limits.max_file_bytes (LimitExceeded, Limit::input_bytes), one whose
/// nodes, YAML aliases expanded, would need more than limits.max_memory_bytes to read
/// (LimitExceeded, Limit::memory_bytes), and nesting deeper than max_input_nesting (InvalidInput).
ScenarioFile parse_scenario_file(std::string_view yaml, const std::string& source, const ScenarioOverrides& overrides = {},
                                 const InputLimits& limits = {});
/// parse_scenario_file's scenario, for a caller that draws no figures.
Scenario parse_scenario(std::string_view yaml, const std::string& source, const ScenarioOverrides& overrides = {},
                        const InputLimits& limits = {});

/// Reads and parses a scenario file; a missing or unreadable file is an IoError, one above
/// limits.max_file_bytes is refused before it is read.
Scenario load_scenario(const std::filesystem::path& path, const ScenarioOverrides& overrides = {},
                       const InputLimits& limits = {});

/// The YAML of the scenarios shipped in scenarios/, compiled into the library, by file stem
/// ("paper-sufficient", ...); empty when there is none of that name.
std::optional<std::string_view> builtin_scenario(std::string_view name);
std::vector<std::string_view> builtin_scenario_names();

/// The scenario a user names, the same way in every front end (CLI argument, Python argument,
/// ROS parameter): the file `name_or_path` when one exists, else the shipped scenario of that
/// name, so a user's own file is never shadowed by a shipped one. InvalidInput, listing the
/// shipped names, when it is neither.
ScenarioFile resolve_scenario_file(const std::string& name_or_path, const ScenarioOverrides& overrides = {},
                                   const InputLimits& limits = {});
Scenario resolve_scenario(const std::string& name_or_path, const ScenarioOverrides& overrides = {},
                          const InputLimits& limits = {});

/// The trials' scenarios (experiment/trials.hpp) of the scenario a user names: the file or shipped
/// scenario is read once (resolve_scenario_file's rule and refusals), and each call parses it
/// again with the trial's seed and the setting over `overrides`, so that trial t is what
/// resolve_scenario with that seed returns (robots given as a count placed with it).
TrialScenario seeded_scenarios(const std::string& name_or_path, const ScenarioOverrides& overrides = {},
                               const InputLimits& limits = {});
/// seeded_scenarios of a scenario's YAML text; `source` names it in errors.
TrialScenario seeded_scenarios_of_text(std::string yaml, std::string source, const ScenarioOverrides& overrides = {},
                                       const InputLimits& limits = {});

/// The scenario with every default filled in and every robot placed, and its figure settings,
/// as JSON (a subset of YAML, so parse_scenario_file reads it back to the same file).
std::string to_json(const Scenario& scenario, const FigureSettings& figures = {});

}  // namespace mrtt
