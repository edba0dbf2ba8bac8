// resolve_scenario (format/scenario_yaml.hpp): which scenario a name or path stands for.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/nearest_name.hpp"
#include "input_file.hpp"

namespace mrtt {

namespace {

/// The text of the scenario a user names and the source naming it in errors: the file
/// `name_or_path` when one exists, else the shipped scenario of that name.
std::pair<std::string, std::string> scenario_text(const std::string& name_or_path, const InputLimits& limits) {
  if (std::error_code unreadable; std::filesystem::exists(name_or_path, unreadable))
    return {detail::read_input_file(name_or_path, limits), name_or_path};
  if (const std::optional<std::string_view> yaml = builtin_scenario(name_or_path)) return {std::string(*yaml), name_or_path};
  std::string names;
  std::vector<std::string> shipped;
  for (const std::string_view name : builtin_scenario_names()) {
    names.append(names.empty() ? "" : ", ").append(name);
    shipped.emplace_back(name);
  }
  throw InvalidInput(name_or_path, "no such file, and not a shipped scenario (" + names + ")" +
                                       did_you_mean(std::filesystem::path(name_or_path).filename().string(), shipped));
}

}  // namespace

ScenarioFile resolve_scenario_file(const std::string& name_or_path, const ScenarioOverrides& overrides,
                                   const InputLimits& limits) {
  const auto [yaml, source] = scenario_text(name_or_path, limits);
  return parse_scenario_file(yaml, source, overrides, limits);
}

TrialScenario seeded_scenarios(const std::string& name_or_path, const ScenarioOverrides& overrides, const InputLimits& limits) {
  auto [yaml, source] = scenario_text(name_or_path, limits);
  return seeded_scenarios_of_text(std::move(yaml), std::move(source), overrides, limits);
}

TrialScenario seeded_scenarios_of_text(std::string yaml, std::string source, const ScenarioOverrides& overrides,
                                       const InputLimits& limits) {
  return [yaml = std::move(yaml), source = std::move(source), overrides, limits](std::uint64_t seed, const TrialSetting& setting) {
    ScenarioOverrides trial = overrides;
    trial.seed = seed;
    if (setting.algorithm) trial.algorithm = setting.algorithm;
    if (setting.association) trial.association = setting.association;
    return parse_scenario(yaml, source, trial, limits);
  };
}

Scenario resolve_scenario(const std::string& name_or_path, const ScenarioOverrides& overrides, const InputLimits& limits) {
  return resolve_scenario_file(name_or_path, overrides, limits).scenario;
}

}  // namespace mrtt
