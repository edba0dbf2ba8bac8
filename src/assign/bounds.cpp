#include "mrtt/assign/bounds.hpp"

#include <algorithm>
#include <mutex>

#include "mrtt/assign/lsap.hpp"
#include "mrtt/assign/set_packing.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "assign/top_rows.hpp"
#include "quality/joint_action_sweep.hpp"

namespace mrtt {

namespace {

/// One (team, joint action) row of the relaxed bound; `action` is the joint action's
/// lexicographic (mixed-radix) index.
struct Row {
  int team;
  long long action;
  auto operator<=>(const Row&) const = default;
};

/// Robot lists of the teams, as in QualityTable::members.
struct Teams {
  std::vector<int> members;
  int size;
  std::span<const int> team(int t) const {
    return {members.data() + static_cast<std::size_t>(t) * static_cast<std::size_t>(size), static_cast<std::size_t>(size)};
  }
};

using TopRows = detail::TopRows<Row>;

template <class Score>
std::vector<TopRows> best_rows_per_target(const detail::SweepInput& input, const Teams& teams, int threads) {
  const std::size_t M = input.priors.size();
  std::vector<TopRows> best(M, TopRows(M));
  std::mutex merge;
  detail::sweep_teams_and_targets(
      input, teams.members, teams.size, threads,
      [&](std::size_t begin, std::size_t end, int first, int last, const detail::InformationTerms& terms,
          const detail::BlockInformation& priors, detail::SearchWorkspace& ws) {
        const std::size_t B = static_cast<std::size_t>(last - first);
        std::vector<TopRows> local(B, TopRows(M));
        detail::with_vector_lanes([&](auto lanes) {
          for (std::size_t t = begin; t < end; ++t)
            detail::for_each_target_group<decltype(lanes)::value>(B, [&](auto group, std::size_t offset) {
              using Group = decltype(group);
              detail::for_each_joint_action<Group>(
                  terms, priors, teams.team(static_cast<int>(t)), offset, ws, [&](long long index, const Group& y) {
                    for (std::size_t i = 0; i < Group::size && offset + i < B; ++i) {
                      const auto [a, b, c, d] = y.target(i);
                      const double numerator = Score::numerator(a, b, c, d), denominator = Score::denominator(a, b, c, d);
                      TopRows& top = local[offset + i];
                      if (top.would_keep(numerator, denominator))
                        top.offer({numerator / denominator, {static_cast<int>(t), index}});
                    }
                  });
            });
        });
        std::lock_guard lock(merge);
        for (std::size_t j = 0; j < B; ++j)
          for (const detail::ScoredRow<Row>& row : local[j].rows()) best[static_cast<std::size_t>(first) + j].offer(row);
      });
  return best;
}

}  // namespace

Assignment relaxed_hungarian(const Instance& instance, int threads) {
  validate(instance);
  const Teams teams{enumerate_teams(static_cast<int>(instance.robots.size()), instance.team_size), instance.team_size};
  const detail::SweepInput input(instance);
  std::vector<TopRows> best;
  detail::with_score(instance.metric, [&](auto score) {
    best = best_rows_per_target<decltype(score)>(input, teams, threads);
  });

  std::vector<Row> rows;
  for (const TopRows& top : best)
    for (const detail::ScoredRow<Row>& r : top.rows()) rows.push_back(r.row);
  std::sort(rows.begin(), rows.end());
  rows.erase(std::unique(rows.begin(), rows.end()), rows.end());

  const int M = static_cast<int>(instance.targets.size());
  std::vector<std::vector<int>> row_actions;
  std::vector<double> weight;
  weight.reserve(rows.size() * static_cast<std::size_t>(M));
  for (const Row& row : rows) {
    const auto team = teams.team(row.team);
    std::vector<int> counts, actions(team.size());
    for (int robot : team) counts.push_back(static_cast<int>(robot_actions(instance, robot).size()));
    detail::decode_joint_action(row.action, counts, actions);
    row_actions.push_back(std::move(actions));
    for (int j = 0; j < M; ++j) weight.push_back(team_quality(instance, j, teams.team(row.team), row_actions.back()));
  }
  const LinearAssignment lsap = solve_linear_assignment(weight, static_cast<int>(rows.size()), M, Sense::maximize);

  Assignment result;
  result.algorithm = Algorithm::relaxed_hungarian;
  result.team_size = instance.team_size;
  result.status = AssignmentStatus::upper_bound;
  std::vector<bool> busy(instance.robots.size(), false);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int j = lsap.column_of_row[r];
    if (j < 0) continue;
    const auto team = teams.team(rows[r].team);
    for (int robot : team) busy[static_cast<std::size_t>(robot)] = true;
    result.teams.push_back({j, {team.begin(), team.end()}, row_actions[r], weight[r * static_cast<std::size_t>(M) + static_cast<std::size_t>(j)]});
    result.value += result.teams.back().quality;
  }
  std::sort(result.teams.begin(), result.teams.end(), [](const auto& a, const auto& b) { return a.target < b.target; });
  for (std::size_t i = 0; i < busy.size(); ++i)
    if (!busy[i]) result.idle_robots.push_back(static_cast<int>(i));
  return result;
}

Assignment lp_bound(const QualityTable& table) {
  Assignment result;
  result.algorithm = Algorithm::lp_bound;
  result.team_size = table.team_size;
  result.status = AssignmentStatus::upper_bound;
  result.value = set_packing_lp_bound({table.num_robots, table.num_targets, table.team_size, table.members, table.quality});
  return result;
}

}  // namespace mrtt
