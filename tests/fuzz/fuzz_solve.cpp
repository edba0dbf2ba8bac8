// Read, then solve with greedy: on every small instance the reader accepts, the assignment is
// feasible (distinct robots, one team per target, team size n) and its value is the finite sum of
// its teams' table entries.
#include <cmath>
#include <string_view>
#include <vector>

#include "fuzz_target.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using mrtt::fuzz::require;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mrtt::Instance instance;
  try {
    instance = mrtt::parse_instance_file(text, "fuzz.json").instance;
  } catch (const mrtt::InvalidInput&) {
    return 0;
  }
  const std::size_t robots = instance.robots.size(), targets = instance.targets.size();
  if (robots > 10 || targets > 6 || instance.team_size > 3 || instance.actions.size() > 16) return 0;
  const mrtt::Assignment plan = mrtt::solve(instance).assignment;
  require(std::isfinite(plan.value), "greedy value is not finite");
  if (instance.metric == mrtt::Metric::trace) require(plan.value >= 0.0, "trace quality is negative");
  std::vector<bool> robot_used(robots, false), target_used(targets, false);
  double sum = 0.0;
  for (const mrtt::TeamAssignment& team : plan.teams) {
    require(team.target >= 0 && static_cast<std::size_t>(team.target) < targets, "target out of range");
    require(!target_used[static_cast<std::size_t>(team.target)], "a target has two teams");
    target_used[static_cast<std::size_t>(team.target)] = true;
    require(team.robots.size() == static_cast<std::size_t>(instance.team_size), "wrong team size");
    require(team.actions.size() == team.robots.size(), "one action per member");
    for (const int r : team.robots) {
      require(r >= 0 && static_cast<std::size_t>(r) < robots, "robot out of range");
      require(!robot_used[static_cast<std::size_t>(r)], "a robot in two teams");
      robot_used[static_cast<std::size_t>(r)] = true;
    }
    require(std::isfinite(team.quality), "team quality is not finite");
    sum += team.quality;
  }
  require(std::abs(sum - plan.value) <= 1e-9 * (1.0 + std::abs(plan.value)), "value is not the sum of its teams");
  return 0;
}
