#include <algorithm>
#include <numeric>

#include "assign/greedy_teams.hpp"
#include "mrtt/error.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "resilient/plan_members.hpp"
#include "stop_request.hpp"

namespace mrtt {

namespace {

using detail::flattened;
using detail::Member;
using detail::Members;

/// The primary teams of a greedy on the teams of `table` without an excluded robot; as in
/// greedy, a team of quality 0 is not formed (DESIGN.md §7).
Members greedy_primary_teams(const QualityTable& table, const std::vector<bool>& excluded) {
  std::vector<int> kept, members;
  std::vector<double> weights;
  for (int t = 0; t < table.num_teams(); ++t) {
    const std::span<const int> team = table.team(t);
    if (std::any_of(team.begin(), team.end(), [&](int r) { return excluded[static_cast<std::size_t>(r)]; })) continue;
    kept.push_back(t);
    members.insert(members.end(), team.begin(), team.end());
    for (int j = 0; j < table.num_targets; ++j) weights.push_back(table.weight(t, j));
  }
  const int free = static_cast<int>(std::count(excluded.begin(), excluded.end(), false));
  const std::vector<int> team_of_target =
      detail::greedy_teams(table.num_robots, table.num_targets, table.team_size, members, weights,
                           covered_target_count(free, table.num_targets, table.team_size));
  Members primary(static_cast<std::size_t>(table.num_targets));
  for (int j = 0; j < table.num_targets; ++j) {
    const int k = team_of_target[static_cast<std::size_t>(j)];
    if (k < 0) continue;
    const int t = kept[static_cast<std::size_t>(k)];
    if (table.weight(t, j) == 0.0) continue;
    for (int m = 0; m < table.team_size; ++m)
      primary[static_cast<std::size_t>(j)].push_back({j, table.team(t)[static_cast<std::size_t>(m)], table.actions(t, j)[static_cast<std::size_t>(m)]});
  }
  return primary;
}

/// Robots in no member list, increasing.
std::vector<int> unplaced_robots(const Instance& instance, const Members& members) {
  std::vector<bool> placed(instance.robots.size(), false);
  for (const Member& m : flattened(members)) placed[static_cast<std::size_t>(m.robot)] = true;
  std::vector<int> robots;
  for (int r = 0; r < static_cast<int>(placed.size()); ++r)
    if (!placed[static_cast<std::size_t>(r)]) robots.push_back(r);
  return robots;
}

/// Adds the robots of `spares` as backups, one at a time: the (robot, covered target, action)
/// of largest greedy-attack value, then of largest value with no failure, among those whose
/// measurement informs the target. Spares that inform no covered target stay idle.
void add_backups(const Instance& instance, Members& members, std::vector<int> spares, int attacks,
                 const std::stop_token& stop) {
  std::vector<Member> all = flattened(members);
  if (all.empty()) return;
  while (!spares.empty()) {
    Member best{0, -1, 0};
    std::size_t best_spare = 0;
    double best_attacked = -1.0, best_value = -1.0;
    for (std::size_t s = 0; s < spares.size(); ++s)
      for (int j = 0; j < static_cast<int>(members.size()); ++j) {
        if (members[static_cast<std::size_t>(j)].empty()) continue;
        detail::throw_if_stopped(stop);
        for (int a = 0; a < static_cast<int>(robot_actions(instance, spares[s]).size()); ++a) {
          if (!detail::informs(instance, {j, spares[s], a})) continue;
          all.push_back({j, spares[s], a});
          const detail::PlanMembers plan(instance, all);
          all.pop_back();
          const double attacked = detail::greedy_removal(plan, attacks).value;
          if (attacked > best_attacked || (attacked == best_attacked && plan.value() > best_value)) {
            best = {j, spares[s], a};
            best_spare = s;
            best_attacked = attacked;
            best_value = plan.value();
          }
        }
      }
    if (best.robot < 0) return;
    members[static_cast<std::size_t>(best.target)].push_back(best);
    all.push_back(best);
    spares.erase(spares.begin() + static_cast<std::ptrdiff_t>(best_spare));
  }
}

/// The robot's best single robot-action and its quality, over the covered targets of `members`
/// (every target when none is covered); robot -1 and quality 0 when it senses none of them.
std::pair<Member, double> best_alone(const Instance& instance, int robot, const Members& members) {
  const bool any_covered = std::any_of(members.begin(), members.end(), [](const auto& own) { return !own.empty(); });
  std::pair<Member, double> best{{0, -1, 0}, 0.0};
  for (int j = 0; j < static_cast<int>(instance.targets.size()); ++j) {
    if (any_covered && members[static_cast<std::size_t>(j)].empty()) continue;
    for (int a = 0; a < static_cast<int>(robot_actions(instance, robot).size()); ++a) {
      if (!detail::informs(instance, {j, robot, a})) continue;
      const double q = team_quality(instance, j, std::vector{robot}, std::vector{a});
      if (q > best.second) best = {{j, robot, a}, q};
    }
  }
  return best;
}

}  // namespace

namespace detail {

double backup_greedy_evaluations(const Instance& instance, int attacks) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const int covered = covered_target_count(N, M, instance.team_size), primary = instance.team_size * covered;
  return backup_evaluations(primary, N - primary, covered, most_actions(instance), attacks);
}

double resilient_greedy_evaluations(const Instance& instance, int attacks) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const int covered = covered_target_count(N, M, instance.team_size), primary = instance.team_size * covered;
  const int baits = std::min(std::max(attacks, 0), N - primary), actions = most_actions(instance);
  return static_cast<double>(N) * M * actions + static_cast<double>(baits) * covered * actions +  // choosing and placing the baits
         backup_evaluations(primary + baits, N - primary - baits, covered, actions, attacks);
}

}  // namespace detail

ResilientPlan backup_greedy(const Instance& instance, const QualityTable& table, int attacks, const ResilientLimits& limits) {
  detail::check_evaluations("backup-greedy", detail::backup_greedy_evaluations(instance, attacks), instance, attacks,
                            limits.max_evaluations);
  Members members = greedy_primary_teams(table, std::vector<bool>(instance.robots.size(), false));
  add_backups(instance, members, unplaced_robots(instance, members), attacks, limits.stop);
  return detail::plan_from_members(instance, members, Algorithm::backup_greedy);
}

ResilientPlan resilient_greedy(const Instance& instance, const QualityTable& table, int attacks, const ResilientLimits& limits) {
  detail::check_evaluations("resilient-greedy", detail::resilient_greedy_evaluations(instance, attacks), instance, attacks,
                            limits.max_evaluations);
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const int spares = N - instance.team_size * covered_target_count(N, M, instance.team_size);
  // Phase 1, the baits: the robots whose best single robot-action is the best, the ones an
  // attacker removes first.
  std::vector<double> alone(static_cast<std::size_t>(N));
  for (int r = 0; r < N; ++r) {
    detail::throw_if_stopped(limits.stop);
    alone[static_cast<std::size_t>(r)] = best_alone(instance, r, Members(static_cast<std::size_t>(M))).second;
  }
  std::vector<int> order(static_cast<std::size_t>(N));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return alone[static_cast<std::size_t>(a)] > alone[static_cast<std::size_t>(b)]; });
  std::vector<bool> bait(static_cast<std::size_t>(N), false);
  for (int k = 0; k < std::min(std::max(attacks, 0), spares); ++k) bait[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])] = true;

  // Phase 2: greedy on the others forms the primary teams; the baits join the covered target
  // where they alone do most, with that action; the other spares become backups.
  Members members = greedy_primary_teams(table, bait);
  const Members covered = members;
  for (int r = 0; r < N; ++r)
    if (bait[static_cast<std::size_t>(r)]) {
      const Member placed = best_alone(instance, r, covered).first;
      if (placed.robot == r && !covered[static_cast<std::size_t>(placed.target)].empty()) members[static_cast<std::size_t>(placed.target)].push_back(placed);
    }
  add_backups(instance, members, unplaced_robots(instance, members), attacks, limits.stop);
  return detail::plan_from_members(instance, members, Algorithm::resilient_greedy);
}

}  // namespace mrtt
