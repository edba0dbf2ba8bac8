#include "mrtt/resilient/robust_value.hpp"

#include <algorithm>
#include <cstdio>
#include <numeric>
#include <string>

#include "binomial.hpp"
#include "count_limit.hpp"
#include "mrtt/error.hpp"
#include "resilient/plan_members.hpp"
#include "stop_request.hpp"

namespace mrtt {

namespace {

void check_attacks(int attacks) {
  if (attacks < 0) throw InvalidInput("attacks", "must be at least 0, got " + std::to_string(attacks));
}

Attack attack_of(const detail::PlanMembers& plan, std::span<const int> removed, double value) {
  Attack attack{.value = value};
  for (int m : removed) attack.robots.push_back(plan.member(m).robot);  // members are ordered by robot
  return attack;
}

}  // namespace

namespace detail {

Attack worst_removal(const PlanMembers& members, int attacks, double max_combinations, std::stop_token stop) {
  const int K = members.size(), k = std::min(attacks, K);
  StopCheck check_stop(std::move(stop));
  const double count = detail::binomial<double>(K, k);
  if (count > max_combinations) {
    char message[200];
    std::snprintf(message, sizeof message, "robust value: %.3g sets of %d among the plan's %d robots, above the limit of %.3g",
                  count, k, K, max_combinations);
    throw LimitExceeded(Limit::assignments, count, max_combinations, message);
  }
  // Every k-subset of the members in lexicographic order; the first minimum wins.
  std::vector<int> removed(static_cast<std::size_t>(k));
  std::iota(removed.begin(), removed.end(), 0);
  std::vector<int> worst = removed;
  double worst_value = members.value_without(std::span<const int>(removed));
  while (true) {
    int i = k - 1;
    while (i >= 0 && removed[static_cast<std::size_t>(i)] == K - k + i) --i;
    if (i < 0) break;
    ++removed[static_cast<std::size_t>(i)];
    for (int l = i + 1; l < k; ++l) removed[static_cast<std::size_t>(l)] = removed[static_cast<std::size_t>(l - 1)] + 1;
    check_stop();
    const double value = members.value_without(std::span<const int>(removed));
    if (value < worst_value) {
      worst_value = value;
      worst = removed;
    }
  }
  return attack_of(members, worst, worst_value);
}

Attack greedy_removal(const PlanMembers& members, int attacks, std::stop_token stop) {
  std::vector<char> removed(static_cast<std::size_t>(members.size()), 0);
  std::vector<int> chosen;
  double value = members.value();
  for (int round = 0; round < std::min(attacks, members.size()); ++round) {
    throw_if_stopped(stop);
    int best = -1;
    double best_value = 0.0;
    chosen.push_back(-1);  // the member tried in this round
    for (int m = 0; m < members.size(); ++m) {
      if (removed[static_cast<std::size_t>(m)]) continue;
      chosen.back() = m;
      const double without = members.value_without(std::span<const int>(chosen));
      if (best < 0 || without < best_value) {
        best = m;
        best_value = without;
      }
    }
    removed[static_cast<std::size_t>(best)] = 1;
    chosen.back() = best;
    value = best_value;
  }
  std::sort(chosen.begin(), chosen.end());
  return attack_of(members, chosen, value);
}

}  // namespace detail

Attack robust_value(const Instance& instance, const ResilientPlan& plan, int attacks, double max_combinations) {
  check_attacks(attacks);
  detail::check_count_limit(max_combinations, "max_combinations");
  return detail::worst_removal(detail::PlanMembers(instance, plan), attacks, max_combinations);
}

Attack greedy_attack(const Instance& instance, const ResilientPlan& plan, int attacks) {
  check_attacks(attacks);
  return detail::greedy_removal(detail::PlanMembers(instance, plan), attacks);
}

Robustness evaluate_robustness(const Instance& instance, const ResilientPlan& plan, int attacks, double max_removal_sets,
                               std::stop_token stop) {
  check_attacks(attacks);
  detail::check_count_limit(max_removal_sets, "max_removal_sets");
  const detail::PlanMembers members(instance, plan);  // the members' terms, computed once for both
  const int robots = members.size();
  const bool exact = detail::binomial<double>(robots, std::min(attacks, robots)) <= max_removal_sets;
  const Attack worst = exact ? detail::worst_removal(members, attacks, max_removal_sets, stop)
                             : detail::greedy_removal(members, attacks, stop);
  return {.attacks = attacks,
          .robust_value = worst.value,
          .attack = worst.robots,
          .attack_exact = exact,
          .value_no_failure = members.value()};
}

}  // namespace mrtt
