#include <algorithm>
#include <cmath>
#include <limits>

#include "binomial.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "resilient/plan_members.hpp"

namespace mrtt {

namespace {

using detail::Member;
using detail::Members;

/// Up to this many removal sets the search compares exact worst cases, beyond it greedy attacks.
constexpr double exact_removal_sets = 1e4;

/// What the search maximises: the worst case, then the value with no failure.
struct Score {
  double worst = -1.0, intact = -1.0;
  bool improves_on(const Score& other) const {
    constexpr double epsilon = 1e-12;
    const double scale = std::max(1.0, std::abs(other.worst));
    if (worst > other.worst + epsilon * scale) return true;
    return worst >= other.worst - epsilon * scale && intact > other.intact + epsilon * std::max(1.0, std::abs(other.intact));
  }
};

Score score(const Instance& instance, const Members& members, int attacks, const std::stop_token& stop) {
  const detail::PlanMembers plan(instance, detail::flattened(members));
  const bool exact = detail::binomial<double>(plan.size(), std::min(attacks, plan.size())) <= exact_removal_sets;
  return {exact ? detail::worst_removal(plan, attacks, exact_removal_sets, stop).value
                : detail::greedy_removal(plan, attacks, stop).value,
          plan.value()};
}

/// The evaluations of one score of a plan of `members` members on `covered` targets.
double score_evaluations(int members, int covered, int attacks) {
  const int removed = std::min(attacks, members);
  const double sets = detail::binomial<double>(members, removed);
  return members + covered + (sets <= exact_removal_sets ? sets : static_cast<double>(removed) * members);
}

/// An upper bound on the evaluations of one pass of moves over a plan of `members` members
/// (`backups` of them backups) on `covered` targets: every action change, backup move and
/// exchange, each scored after choosing the best actions.
double pass_evaluations(int members, int backups, int covered, int actions, int attacks) {
  const double moves = static_cast<double>(members) * (actions - 1) + static_cast<double>(backups) * (covered - 1) +
                       static_cast<double>(members) * members / 2.0;
  return moves * (members + score_evaluations(members, covered, attacks) + 2.0 * actions);
}

/// The action of `robot` that adds most to target j's other members (no failure).
int best_action_joining(const Instance& instance, const std::vector<Member>& others, int j, int robot) {
  std::vector<int> robots, actions;
  for (const Member& m : others) {
    robots.push_back(m.robot);
    actions.push_back(m.action);
  }
  robots.push_back(robot);
  actions.push_back(0);
  int best = 0;
  double best_quality = -1.0;
  for (int a = 0; a < static_cast<int>(robot_actions(instance, robot).size()); ++a) {
    actions.back() = a;
    const double q = team_quality(instance, j, robots, actions);
    if (q > best_quality) {
      best = a;
      best_quality = q;
    }
  }
  return best;
}

class LocalSearch {
 public:
  LocalSearch(const Instance& instance, Members members, int attacks, std::stop_token stop)
      : instance_(instance),
        members_(std::move(members)),
        attacks_(attacks),
        stop_(std::move(stop)),
        score_(score(instance_, members_, attacks_, stop_)) {}

  /// At most `max_passes`, each of which improves.
  Members run(int max_passes) {
    for (int pass = 0; pass < max_passes && (change_actions() || move_backups() || exchange_members()); ++pass) {}
    return members_;
  }

 private:
  int targets() const { return static_cast<int>(members_.size()); }
  std::vector<Member>& at(int j) { return members_[static_cast<std::size_t>(j)]; }

  /// Keeps `candidate` when it scores better.
  bool try_plan(Members candidate) {
    const Score s = score(instance_, candidate, attacks_, stop_);
    if (!s.improves_on(score_)) return false;
    members_ = std::move(candidate);
    score_ = s;
    return true;
  }

  bool change_actions() {
    bool improved = false;
    for (int j = 0; j < targets(); ++j)
      for (std::size_t k = 0; k < at(j).size(); ++k)
        for (int a = 0; a < static_cast<int>(robot_actions(instance_, at(j)[k].robot).size()); ++a) {
          if (a == at(j)[k].action) continue;
          Members candidate = members_;
          candidate[static_cast<std::size_t>(j)][k].action = a;
          improved |= try_plan(std::move(candidate));
        }
    return improved;
  }

  bool move_backups() {
    bool improved = false;
    for (int j = 0; j < targets(); ++j)
      for (std::size_t k = static_cast<std::size_t>(instance_.team_size); k < at(j).size(); ++k)
        for (int to = 0; to < targets(); ++to) {
          if (to == j || at(to).empty() || k >= at(j).size()) continue;
          Members candidate = members_;
          Member moved = candidate[static_cast<std::size_t>(j)][k];
          candidate[static_cast<std::size_t>(j)].erase(candidate[static_cast<std::size_t>(j)].begin() + static_cast<std::ptrdiff_t>(k));
          moved.target = to;
          moved.action = best_action_joining(instance_, candidate[static_cast<std::size_t>(to)], to, moved.robot);
          candidate[static_cast<std::size_t>(to)].push_back(moved);
          improved |= try_plan(std::move(candidate));
        }
    return improved;
  }

  /// Two members of different targets trade places (primary for primary, backup for backup, or
  /// across), each taking the action that adds most to its new target.
  bool exchange_members() {
    bool improved = false;
    for (int j = 0; j < targets(); ++j)
      for (int l = j + 1; l < targets(); ++l)
        for (std::size_t a = 0; a < at(j).size(); ++a)
          for (std::size_t b = 0; b < at(l).size(); ++b) {
            Members candidate = members_;
            std::vector<Member>& first = candidate[static_cast<std::size_t>(j)];
            std::vector<Member>& second = candidate[static_cast<std::size_t>(l)];
            std::swap(first[a].robot, second[b].robot);
            std::vector<Member> first_others = first, second_others = second;
            first_others.erase(first_others.begin() + static_cast<std::ptrdiff_t>(a));
            second_others.erase(second_others.begin() + static_cast<std::ptrdiff_t>(b));
            first[a].action = best_action_joining(instance_, first_others, j, first[a].robot);
            second[b].action = best_action_joining(instance_, second_others, l, second[b].robot);
            improved |= try_plan(std::move(candidate));
          }
    return improved;
  }

  const Instance& instance_;
  Members members_;
  const int attacks_;
  const std::stop_token stop_;
  Score score_;
};

}  // namespace

ResilientPlan robust_local_search(const Instance& instance, const QualityTable& table, int attacks, const ResilientLimits& limits) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const int covered = covered_target_count(N, M, instance.team_size), members = covered > 0 ? N : 0;
  const double starts = detail::resilient_greedy_evaluations(instance, attacks) + detail::backup_greedy_evaluations(instance, attacks) +
                        4 * score_evaluations(members, covered, attacks);
  const double pass = pass_evaluations(members, members - instance.team_size * covered, covered, detail::most_actions(instance), attacks);
  detail::check_evaluations("robust-local-search", starts + pass, instance, attacks, limits.max_evaluations);
  constexpr double most_passes = 50;  // each pass improves; the bound only caps pathological plateaus
  const int passes = static_cast<int>(std::min(most_passes, std::floor((limits.max_evaluations - starts) / std::max(pass, 1.0))));

  const ResilientLimits unlimited{.max_evaluations = std::numeric_limits<double>::infinity(), .stop = limits.stop};  // counted above
  const Members baited = detail::members_of(instance, resilient_greedy(instance, table, attacks, unlimited));
  const Members backed = detail::members_of(instance, backup_greedy(instance, table, attacks, unlimited));
  const bool start_baited =
      !score(instance, backed, attacks, limits.stop).improves_on(score(instance, baited, attacks, limits.stop));
  return detail::plan_from_members(instance, LocalSearch(instance, start_baited ? baited : backed, attacks, limits.stop).run(passes),
                                   Algorithm::robust_local_search);
}

}  // namespace mrtt
