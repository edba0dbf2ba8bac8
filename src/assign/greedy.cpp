#include "mrtt/assign/greedy.hpp"

#include "assign/greedy_order.hpp"
#include "assign/greedy_teams.hpp"

namespace mrtt {

namespace {

/// The best still-available team of one target; ties go to the lower team index.
struct Candidate {
  int team = -1;
  double quality = 0.0;
};

bool precedes(const Candidate& a, int target_a, const Candidate& b, int target_b) {
  return detail::greedy_precedes(a.quality, a.team, target_a, b.quality, b.team, target_b);
}

}  // namespace

namespace detail {

std::vector<int> greedy_teams(int num_robots, int num_targets, int team_size, std::span<const int> members,
                              std::span<const double> weight_table, int rounds) {
  const int M = num_targets, K = static_cast<int>(members.size()) / team_size;
  const auto team_of = [&](int t) {
    return members.subspan(static_cast<std::size_t>(t) * static_cast<std::size_t>(team_size),
                           static_cast<std::size_t>(team_size));
  };
  const auto weight = [&](int t, int j) {
    return weight_table[static_cast<std::size_t>(t) * static_cast<std::size_t>(M) + static_cast<std::size_t>(j)];
  };
  // Whether each team's robots are all free, cleared through each robot's list of teams when the
  // robot is taken: a rescan then reads one byte per team instead of testing every member.
  std::vector<int> first_team(static_cast<std::size_t>(num_robots) + 1, 0), teams_of_robot(members.size());
  for (int r : members) ++first_team[static_cast<std::size_t>(r) + 1];
  for (std::size_t r = 0; r < static_cast<std::size_t>(num_robots); ++r) first_team[r + 1] += first_team[r];
  std::vector<int> filled(first_team.begin(), first_team.end() - 1);
  for (int t = 0; t < K; ++t)
    for (int r : team_of(t)) teams_of_robot[static_cast<std::size_t>(filled[static_cast<std::size_t>(r)]++)] = t;
  std::vector<char> team_free(static_cast<std::size_t>(K), 1);
  const auto available = [&](int t) { return team_free[static_cast<std::size_t>(t)] != 0; };

  // Each target caches its best available team; only targets whose cached team loses a robot
  // are rescanned. One pass over the table, then O(K) per rescan.
  std::vector<Candidate> best(static_cast<std::size_t>(M));
  for (int t = 0; t < K; ++t)
    for (int j = 0; j < M; ++j) {
      Candidate& b = best[static_cast<std::size_t>(j)];
      if (b.team < 0 || weight(t, j) > b.quality) b = {t, weight(t, j)};
    }
  const auto rescan = [&](int j) {
    Candidate b;
    for (int t = 0; t < K; ++t)
      if ((b.team < 0 || weight(t, j) > b.quality) && available(t)) b = {t, weight(t, j)};
    best[static_cast<std::size_t>(j)] = b;
  };

  std::vector<int> team_of_target(static_cast<std::size_t>(M), -1);
  for (int round = rounds; round > 0; --round) {
    int chosen = -1;
    for (int j = 0; j < M; ++j)
      if (team_of_target[static_cast<std::size_t>(j)] < 0 && best[static_cast<std::size_t>(j)].team >= 0 &&
          (chosen < 0 || precedes(best[static_cast<std::size_t>(j)], j, best[static_cast<std::size_t>(chosen)], chosen)))
        chosen = j;
    if (chosen < 0) break;
    const int team = best[static_cast<std::size_t>(chosen)].team;
    team_of_target[static_cast<std::size_t>(chosen)] = team;
    for (int r : team_of(team))
      for (int k = first_team[static_cast<std::size_t>(r)]; k < first_team[static_cast<std::size_t>(r) + 1]; ++k)
        team_free[static_cast<std::size_t>(teams_of_robot[static_cast<std::size_t>(k)])] = 0;
    for (int j = 0; j < M; ++j)
      if (team_of_target[static_cast<std::size_t>(j)] < 0 && best[static_cast<std::size_t>(j)].team >= 0 &&
          !available(best[static_cast<std::size_t>(j)].team))
        rescan(j);
  }
  return team_of_target;
}

}  // namespace detail

Assignment greedy(const QualityTable& table) {
  const std::vector<int> team_of_target =
      detail::greedy_teams(table.num_robots, table.num_targets, table.team_size, table.members, table.quality,
                           covered_target_count(table.num_robots, table.num_targets, table.team_size));
  Assignment result = assignment_from_teams(table, team_of_target);
  result.algorithm = Algorithm::greedy;
  return result;
}

}  // namespace mrtt
