#include "mrtt/assign/random_assignment.hpp"

#include <algorithm>
#include <numeric>

#include "mrtt/quality/team_quality.hpp"
#include "portable_random.hpp"

namespace mrtt {

namespace {

std::vector<int> shuffled_indices(std::size_t count, detail::PortableRandom& random) {
  std::vector<int> indices(count);
  std::iota(indices.begin(), indices.end(), 0);
  for (std::size_t k = count; k > 1; --k) std::swap(indices[k - 1], indices[random.below(k)]);  // Fisher–Yates
  return indices;
}

}  // namespace

Assignment random_assignment(const Instance& instance, std::uint64_t seed) {
  validate(instance);
  detail::PortableRandom random(seed);
  const std::size_t n = static_cast<std::size_t>(instance.team_size);
  const std::vector<int> robots = shuffled_indices(instance.robots.size(), random);
  std::vector<int> targets = shuffled_indices(instance.targets.size(), random);
  targets.resize(static_cast<std::size_t>(
      covered_target_count(static_cast<int>(instance.robots.size()), static_cast<int>(instance.targets.size()), instance.team_size)));
  std::sort(targets.begin(), targets.end());

  Assignment result;
  result.algorithm = Algorithm::random;
  result.team_size = instance.team_size;
  std::vector<bool> busy(instance.robots.size(), false);
  for (std::size_t k = 0; k < targets.size(); ++k) {
    TeamAssignment team{targets[k], {robots.begin() + static_cast<std::ptrdiff_t>(k * n), robots.begin() + static_cast<std::ptrdiff_t>((k + 1) * n)}, {}, 0.0};
    std::sort(team.robots.begin(), team.robots.end());
    for (int r : team.robots) team.actions.push_back(static_cast<int>(random.below(robot_actions(instance, r).size())));
    team.quality = team_quality(instance, team.target, team.robots, team.actions);
    if (team.quality == 0.0) continue;  // a team that senses nothing is not formed (DESIGN.md §7)
    for (int r : team.robots) busy[static_cast<std::size_t>(r)] = true;
    result.value += team.quality;
    result.teams.push_back(std::move(team));
  }
  for (std::size_t i = 0; i < busy.size(); ++i)
    if (!busy[i]) result.idle_robots.push_back(static_cast<int>(i));
  std::vector<bool> covered(instance.targets.size(), false);
  for (const TeamAssignment& team : result.teams) covered[static_cast<std::size_t>(team.target)] = true;
  for (std::size_t j = 0; j < covered.size(); ++j)
    if (!covered[j]) result.uncovered_targets.push_back(static_cast<int>(j));
  return result;
}

}  // namespace mrtt
