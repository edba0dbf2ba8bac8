#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <limits>

#include "binomial.hpp"
#include "count_limit.hpp"
#include "mrtt/error.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "resilient/plan_members.hpp"
#include "stop_request.hpp"

namespace mrtt {

namespace {

using detail::Member;
using Losses = std::vector<double>;  ///< a target's worst quality after k = 0..α of its members fail

/// One way to cover a target: a member set, the joint action, and its worst qualities.
struct Option {
  std::uint32_t robots = 0;  ///< bit r: robot r is a member
  std::vector<int> actions;  ///< of the members, in increasing robot order
  Losses worst;
};

bool dominates(const Losses& a, const Losses& b) {
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k] < b[k]) return false;
  return true;
}

/// The targets a plan covers: min(M, ⌊N/n⌋), but a target no robot reaches has no team of
/// quality > 0 (DESIGN.md §7), so only those some robot reaches count.
int covered_targets(const Instance& instance) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  int reached = 0;
  for (int j = 0; j < M; ++j) {
    bool seen = false;
    for (int r = 0; r < N && !seen; ++r) seen = in_reach(instance, r, j);
    reached += seen ? 1 : 0;
  }
  return std::min(reached, covered_target_count(N, M, instance.team_size));
}

/// The fewest and most members a covered target can have.
std::pair<int, int> member_counts(const Instance& instance) {
  const int N = static_cast<int>(instance.robots.size()), n = instance.team_size, K = covered_targets(instance);
  return {n, K == 0 ? 0 : N - n * (K - 1)};
}

/// min over splits k_1 + … ≤ α of Σ_j losses_j(k_j) as a function of the total: min-plus
/// convolution of two such functions.
Losses combined(const Losses& a, const Losses& b) {
  Losses c(a.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < a.size(); ++k)
    for (std::size_t l = 0; k + l < a.size(); ++l) c[k + l] = std::min(c[k + l], a[k] + b[l]);
  for (std::size_t k = 1; k < c.size(); ++k) c[k] = std::min(c[k], c[k - 1]);  // at most k failures
  return c;
}

class RobustSearch {
 public:
  RobustSearch(const Instance& instance, int attacks, std::stop_token stop)
      : instance_(instance),
        check_stop_(std::move(stop)),
        N_(static_cast<int>(instance.robots.size())),
        M_(static_cast<int>(instance.targets.size())),
        alpha_(attacks),
        covered_(covered_targets(instance)),
        options_(static_cast<std::size_t>(M_)) {}

  std::vector<std::vector<Member>> run() {
    for (int j = 0; j < M_; ++j) collect_options(j);
    // Best worst-case per failure count for the targets from j on, each taken alone: an upper
    // bound on what they can add to a partial plan.
    suffix_bound_.assign(static_cast<std::size_t>(M_ + 1), Losses(static_cast<std::size_t>(alpha_ + 1), 0.0));
    for (int j = M_ - 1; j >= 0; --j) {
      Losses best(static_cast<std::size_t>(alpha_ + 1), 0.0);
      for (const Option& o : options_[static_cast<std::size_t>(j)])
        for (std::size_t k = 0; k < best.size(); ++k) best[k] = std::max(best[k], o.worst[k]);
      suffix_bound_[static_cast<std::size_t>(j)] = combined(suffix_bound_[static_cast<std::size_t>(j + 1)], best);
    }
    chosen_.assign(static_cast<std::size_t>(M_), -1);
    // covered_ targets when the robots in reach allow it, else as many as they do: a team of
    // quality 0 is no option. Covering none is always possible, so the loop ends (also when M = 0,
    // where the plan found is empty).
    for (goal_ = covered_; !found_; --goal_) visit(0, 0, 0, Losses(static_cast<std::size_t>(alpha_ + 1), 0.0));
    std::vector<std::vector<Member>> members(static_cast<std::size_t>(M_));
    for (int j = 0; j < M_; ++j)
      if (best_[static_cast<std::size_t>(j)] >= 0) members[static_cast<std::size_t>(j)] = primary_first(j, options_[static_cast<std::size_t>(j)][static_cast<std::size_t>(best_[static_cast<std::size_t>(j)])]);
    return members;
  }

 private:
  /// Every member set of target j with every joint action; only the undominated are kept.
  void collect_options(int j) {
    const auto [fewest, most] = member_counts(instance_);
    std::vector<Option>& kept = options_[static_cast<std::size_t>(j)];
    // Each robot-action's term, once: member sets share them.
    std::vector<std::vector<Eigen::Matrix2d>> term(static_cast<std::size_t>(N_));
    for (int r = 0; r < N_; ++r)
      for (int a = 0; a < static_cast<int>(robot_actions(instance_, r).size()); ++a)
        term[static_cast<std::size_t>(r)].push_back(action_information(instance_, r, a, j));
    for (std::uint32_t set = 1; set < (std::uint32_t{1} << N_); ++set) {
      const int s = std::popcount(set);
      if (s < fewest || s > most) continue;
      check_stop_();
      std::vector<int> robots;
      for (int r = 0; r < N_; ++r)
        if (set >> r & 1) robots.push_back(r);
      std::vector<int> actions(robots.size(), 0);
      std::vector<Eigen::Matrix2d> information(robots.size());
      const std::size_t first_of_set = kept.size();  // this set's options go from here on
      while (true) {
        for (std::size_t k = 0; k < robots.size(); ++k)
          information[k] = term[static_cast<std::size_t>(robots[k])][static_cast<std::size_t>(actions[k])];
        Losses worst(static_cast<std::size_t>(alpha_ + 1), std::numeric_limits<double>::infinity());
        for (std::uint32_t alive = 0; alive < (std::uint32_t{1} << s); ++alive) {
          const int failed = s - std::popcount(alive);
          if (failed > alpha_) continue;
          Eigen::Matrix2d sum = Eigen::Matrix2d::Zero();
          for (int k = 0; k < s; ++k)
            if (alive >> k & 1) sum += information[static_cast<std::size_t>(k)];
          const double q = detail::members_quality(instance_, j, sum);
          worst[static_cast<std::size_t>(failed)] = std::min(worst[static_cast<std::size_t>(failed)], q);
        }
        for (std::size_t k = 1; k < worst.size(); ++k) worst[k] = std::min(worst[k], worst[k - 1]);  // more members than failures left
        if (worst.front() > 0.0) keep(kept, first_of_set, {set, actions, std::move(worst)});  // quality 0: no team (DESIGN.md §7)
        std::size_t k = 0;  // next joint action, the last member's action fastest
        for (k = robots.size(); k-- > 0;) {
          if (++actions[k] < static_cast<int>(robot_actions(instance_, robots[k]).size())) break;
          actions[k] = 0;
        }
        if (k == static_cast<std::size_t>(-1)) break;
      }
    }
    // Strongest first, so that good incumbents come early and prune the rest.
    std::stable_sort(kept.begin(), kept.end(), [](const Option& a, const Option& b) { return a.worst.back() > b.worst.back(); });
  }

  /// Adds `option` unless one of its set's options (kept[first..]) dominates it, and drops those it dominates.
  static void keep(std::vector<Option>& kept, std::size_t first, Option option) {
    const auto same_set = kept.begin() + static_cast<std::ptrdiff_t>(first);
    if (std::any_of(same_set, kept.end(), [&](const Option& o) { return dominates(o.worst, option.worst); })) return;
    kept.erase(std::remove_if(same_set, kept.end(), [&](const Option& o) { return dominates(option.worst, o.worst); }),
               kept.end());
    kept.push_back(std::move(option));
  }

  /// The best plan covering exactly goal_ targets from j on; best_ stays empty when there is none.
  void visit(int j, std::uint32_t used, int covered, const Losses& partial) {
    check_stop_();
    if (covered == goal_ || j == M_) {
      if (covered == goal_ && partial.back() > best_value_) {
        best_value_ = partial.back();
        best_ = chosen_;
        found_ = true;
      }
      return;
    }
    if (combined(partial, suffix_bound_[static_cast<std::size_t>(j)]).back() <= best_value_) return;
    const int robots_left = N_ - std::popcount(used);
    const int n = instance_.team_size;
    for (int o = 0; o < static_cast<int>(options_[static_cast<std::size_t>(j)].size()); ++o) {
      const Option& option = options_[static_cast<std::size_t>(j)][static_cast<std::size_t>(o)];
      if (option.robots & used) continue;
      if (robots_left - std::popcount(option.robots) < n * (goal_ - covered - 1)) continue;
      chosen_[static_cast<std::size_t>(j)] = o;
      visit(j + 1, used | option.robots, covered + 1, combined(partial, option.worst));
    }
    chosen_[static_cast<std::size_t>(j)] = -1;
    if (M_ - j - 1 >= goal_ - covered) visit(j + 1, used, covered, partial);  // j uncovered
  }

  /// The option's members, the n with the best quality together first (the primary team).
  std::vector<Member> primary_first(int j, const Option& option) const {
    std::vector<Member> members;
    for (int r = 0, k = 0; r < N_; ++r)
      if (option.robots >> r & 1) members.push_back({j, r, option.actions[static_cast<std::size_t>(k++)]});
    const int n = instance_.team_size, s = static_cast<int>(members.size());
    std::uint32_t best_team = 0;
    double best_quality = -1.0;
    for (std::uint32_t team = 0; team < (std::uint32_t{1} << s); ++team) {
      if (std::popcount(team) != n) continue;
      std::vector<int> robots, actions;
      for (int k = 0; k < s; ++k)
        if (team >> k & 1) {
          robots.push_back(members[static_cast<std::size_t>(k)].robot);
          actions.push_back(members[static_cast<std::size_t>(k)].action);
        }
      const double q = team_quality(instance_, j, robots, actions);
      if (q > best_quality) {
        best_quality = q;
        best_team = team;
      }
    }
    std::stable_partition(members.begin(), members.end(), [&, k = 0](const Member&) mutable { return (best_team >> k++ & 1) != 0; });
    return members;
  }

  const Instance& instance_;
  detail::StopCheck check_stop_;
  const int N_, M_, alpha_, covered_;
  std::vector<std::vector<Option>> options_;
  std::vector<Losses> suffix_bound_;
  std::vector<int> chosen_, best_;
  int goal_ = 0;  ///< targets the search covers
  double best_value_ = -std::numeric_limits<double>::infinity();
  bool found_ = false;  ///< a plan covering goal_ targets was recorded
};

}  // namespace

double count_robust_evaluations(const Instance& instance) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const auto [fewest, most] = member_counts(instance);
  // e[s]: Σ over member sets of size s of Π_i 2·|A_i| (joint actions × alive subsets).
  std::vector<double> e(static_cast<std::size_t>(N + 1), 0.0);
  e[0] = 1.0;
  for (int r = 0; r < N; ++r)
    for (int s = r + 1; s >= 1; --s)
      e[static_cast<std::size_t>(s)] += e[static_cast<std::size_t>(s - 1)] * 2.0 * static_cast<double>(robot_actions(instance, r).size());
  double count = 0.0;
  for (int s = fewest; s <= most; ++s) count += e[static_cast<std::size_t>(s)];
  return count * M;
}

ResilientPlan robust_optimal(const Instance& instance, int attacks, const ResilientLimits& limits) {
  if (attacks < 0) throw InvalidInput("attacks", "must be at least 0, got " + std::to_string(attacks));
  const double max_evaluations = limits.max_evaluations;
  detail::check_count_limit(max_evaluations, "max_evaluations");
  const double count = count_robust_evaluations(instance);
  if (count > max_evaluations || instance.robots.size() > 31) {  // member sets are 32-bit masks
    char message[200];
    std::snprintf(message, sizeof message, "robust-optimal: %.3g evaluations, above the limit of %.3g", count, max_evaluations);
    throw LimitExceeded(Limit::evaluations, count, max_evaluations, message);
  }
  return detail::plan_from_members(instance, RobustSearch(instance, attacks, limits.stop).run(), Algorithm::robust_optimal);
}

}  // namespace mrtt
