#include "mrtt/assign/greedy.hpp"

#include <algorithm>

namespace mrtt {

namespace {

/// The best still-available team of one target; ties go to the lower team index.
struct Candidate {
  int team = -1;
  double quality = 0.0;
};

/// True when `a` comes before `b` in greedy order: larger quality, then lower team, then lower target.
bool precedes(const Candidate& a, int target_a, const Candidate& b, int target_b) {
  if (a.quality != b.quality) return a.quality > b.quality;
  if (a.team != b.team) return a.team < b.team;
  return target_a < target_b;
}

}  // namespace

Assignment greedy(const QualityTable& table) {
  const int M = table.num_targets, K = table.num_teams();
  std::vector<bool> robot_used(static_cast<std::size_t>(table.num_robots), false);
  const auto available = [&](int t) {
    const auto team = table.team(t);
    return std::none_of(team.begin(), team.end(), [&](int r) { return robot_used[static_cast<std::size_t>(r)]; });
  };

  // Each target caches its best available team; only targets whose cached team loses a robot
  // are rescanned. One pass over the table, then O(K) per rescan.
  std::vector<Candidate> best(static_cast<std::size_t>(M));
  for (int t = 0; t < K; ++t)
    for (int j = 0; j < M; ++j) {
      Candidate& b = best[static_cast<std::size_t>(j)];
      if (b.team < 0 || table.weight(t, j) > b.quality) b = {t, table.weight(t, j)};
    }
  const auto rescan = [&](int j) {
    Candidate b;
    for (int t = 0; t < K; ++t)
      if ((b.team < 0 || table.weight(t, j) > b.quality) && available(t)) b = {t, table.weight(t, j)};
    best[static_cast<std::size_t>(j)] = b;
  };

  std::vector<int> team_of_target(static_cast<std::size_t>(M), -1);
  for (int round = covered_target_count(table.num_robots, M, table.team_size); round > 0; --round) {
    int chosen = -1;
    for (int j = 0; j < M; ++j)
      if (team_of_target[static_cast<std::size_t>(j)] < 0 && best[static_cast<std::size_t>(j)].team >= 0 &&
          (chosen < 0 || precedes(best[static_cast<std::size_t>(j)], j, best[static_cast<std::size_t>(chosen)], chosen)))
        chosen = j;
    if (chosen < 0) break;
    const int team = best[static_cast<std::size_t>(chosen)].team;
    team_of_target[static_cast<std::size_t>(chosen)] = team;
    for (int r : table.team(team)) robot_used[static_cast<std::size_t>(r)] = true;
    for (int j = 0; j < M; ++j)
      if (team_of_target[static_cast<std::size_t>(j)] < 0 && best[static_cast<std::size_t>(j)].team >= 0 &&
          !available(best[static_cast<std::size_t>(j)].team))
        rescan(j);
  }
  Assignment result = assignment_from_teams(table, team_of_target);
  result.algorithm = "greedy";
  return result;
}

}  // namespace mrtt
