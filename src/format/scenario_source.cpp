// resolve_scenario (format/scenario_yaml.hpp): which scenario a name or path stands for.
#include <filesystem>
#include <string>
#include <vector>

#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/nearest_name.hpp"
#include "input_file.hpp"

namespace mrtt {

ScenarioFile resolve_scenario_file(const std::string& name_or_path, const ScenarioOverrides& overrides,
                                   const InputLimits& limits) {
  if (std::error_code unreadable; std::filesystem::exists(name_or_path, unreadable))
    return parse_scenario_file(detail::read_input_file(name_or_path, limits), name_or_path, overrides, limits);
  if (const std::optional<std::string_view> yaml = builtin_scenario(name_or_path))
    return parse_scenario_file(*yaml, name_or_path, overrides, limits);
  std::string names;
  std::vector<std::string> shipped;
  for (const std::string_view name : builtin_scenario_names()) {
    names.append(names.empty() ? "" : ", ").append(name);
    shipped.emplace_back(name);
  }
  throw InvalidInput(name_or_path, "no such file, and not a shipped scenario (" + names + ")" +
                                       did_you_mean(std::filesystem::path(name_or_path).filename().string(), shipped));
}

Scenario resolve_scenario(const std::string& name_or_path, const ScenarioOverrides& overrides, const InputLimits& limits) {
  return resolve_scenario_file(name_or_path, overrides, limits).scenario;
}

}  // namespace mrtt
