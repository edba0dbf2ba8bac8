// The scenario YAML reader: any input is a scenario that validates, InvalidInput, or a refusal
// of its size with its YAML aliases expanded (LimitExceeded, above the 64 MiB held here, so an
// alias bomb is refused before it is expanded). An accepted scenario, aliases expanded, reads
// back from its JSON to the same scenario. Small scenarios are also simulated for a few steps,
// which must keep every number finite.
#include <cmath>
#include <string>
#include <string_view>

#include "fuzz_target.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"

namespace {

bool finite(const mrtt::StepRecord& step) {
  for (const mrtt::TargetRecord& t : step.targets)
    if (!t.truth.allFinite() || !t.estimate.mean.allFinite() || !t.estimate.covariance.allFinite()) return false;
  for (const mrtt::RobotRecord& r : step.robots)
    if (!std::isfinite(r.pose.x) || !std::isfinite(r.pose.y) || !std::isfinite(r.pose.theta)) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const mrtt::InputLimits limits{.max_memory_bytes = std::size_t{64} << 20};
    mrtt::Scenario scenario = mrtt::parse_scenario(text, "fuzz.yaml", {}, limits);
    mrtt::validate(scenario);
    const std::string written = mrtt::to_json(scenario);
    mrtt::fuzz::require(mrtt::to_json(mrtt::parse_scenario(written, "again.json", {}, limits)) == written,
                        "a scenario read back from its JSON differs");
    const bool small = scenario.fleet.robots.size() <= 8 && scenario.world.targets.size() <= 4 && scenario.tracker.team_size <= 2 &&
                       scenario.fleet.actions.size() <= 16;
    if (!small) return 0;
    mrtt::Simulator simulator(scenario);
    for (int k = 0; k < 3 && !simulator.done(); ++k)
      mrtt::fuzz::require(finite(simulator.step()), "a simulated step produced a non-finite number");
  } catch (const mrtt::InvalidInput&) {
  } catch (const mrtt::LimitExceeded& refusal) {
    mrtt::fuzz::require(refusal.kind() == mrtt::Limit::memory_bytes && refusal.needed() > refusal.limit(),
                        "a scenario refused other than by its expanded size above the limit");
  }
  return 0;
}
