#pragma once
/// The inner machinery shared by the quality table and the relaxed bound: per-(robot, action,
/// target) information terms, and the enumeration of a team's joint actions on them.

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include "mrtt/assign/instance.hpp"
#include "parallel.hpp"

namespace mrtt::detail {

/// Symmetric 2×2 information matrix [[a, b], [b, c]].
struct Information {
  double a, b, c;
};

// Each metric of P⁺ = Y⁻¹ written as a score numerator / denominator of the information Y
// (denominator > 0) that is smaller for a better team. Candidates are compared by cross
// multiplication, so the inner loop needs no division, logarithm or square root (but for the
// largest eigenvalue); `posterior_metric` maps a score back to f(P⁺).
struct TraceScore {
  static double numerator(double a, double, double c) { return a + c; }
  static double denominator(double a, double b, double c) { return a * c - b * b; }
  static double posterior_metric(double score) { return score; }
};
struct LogdetScore {
  static double numerator(double a, double b, double c) { return -(a * c - b * b); }
  static double denominator(double, double, double) { return 1.0; }
  static double posterior_metric(double score) { return -std::log(-score); }
};
struct MaxEigenvalueScore {  // λmax(Y⁻¹) = 1 / λmin(Y) = λmax(Y) / det(Y)
  static double numerator(double a, double b, double c) {
    return 0.5 * (a + c) + std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  }
  static double denominator(double a, double b, double c) { return a * c - b * b; }
  static double posterior_metric(double score) { return score; }
};

/// numerator / denominator, for the few places that need the score itself.
template <class Score>
double score_of(const Information& y) {
  return Score::numerator(y.a, y.b, y.c) / Score::denominator(y.a, y.b, y.c);
}

/// Calls f(Score{}) with the score type of `metric`, so inner loops are compiled per metric.
template <class F>
void with_score(Metric metric, F&& f) {
  switch (metric) {
    case Metric::trace: f(TraceScore{}); return;
    case Metric::logdet: f(LogdetScore{}); return;
    case Metric::max_eigenvalue: f(MaxEigenvalueScore{}); return;
  }
}

/// Information terms of every (robot, action, target) for a block of consecutive targets,
/// structure of arrays, robot-major so that one robot's actions for one target are contiguous
/// and the innermost loop vectorises. Blocks keep the memory bounded for large instances.
struct InformationTerms {
  std::vector<double> a, b, c;
  std::vector<std::size_t> robot_base;
  std::vector<int> action_count;
  int first_target = 0;

  std::size_t offset(int robot, int target) const {
    return robot_base[static_cast<std::size_t>(robot)] +
           static_cast<std::size_t>(target - first_target) *
               static_cast<std::size_t>(action_count[static_cast<std::size_t>(robot)]);
  }
};

/// What every sweep needs of an instance, computed once.
struct SweepInput {
  explicit SweepInput(const Instance& instance);
  const Instance& instance;
  std::vector<std::vector<Pose>> poses;  ///< each robot's pose after each of its actions
  std::vector<Information> priors;       ///< (P⁻)⁻¹ of each target
  int targets_per_block;                 ///< about 4 MiB of information terms per block
  std::size_t max_actions = 0;           ///< the largest action set
};

/// Fills `terms` for targets [first_target, first_target + target_count), reusing its buffers
/// across blocks (a fresh allocation per block would cost a page fault and a memset per page).
void compute_information_terms(const SweepInput& input, int first_target, int target_count, int threads,
                               InformationTerms& terms);

/// Per-thread scratch space for the joint-action enumeration.
struct SearchWorkspace {
  SearchWorkspace(std::size_t team_size, std::size_t max_actions)
      : choice(team_size), partial(team_size), offset(team_size), count(team_size),
        numerator(max_actions), denominator(max_actions) {}
  std::vector<int> choice;           ///< current action of each member (the last one: see visit)
  std::vector<Information> partial;  ///< partial[k]: prior plus the terms of members 0..k-1
  std::vector<std::size_t> offset;
  std::vector<int> count;
  std::vector<double> numerator, denominator;  ///< scores of the last member's actions
};

/// Calls visit(last_action, numerator, denominator) of the score of every joint action of `team`
/// for `target`, in lexicographic order; ws.choice[0..n-2] holds the other members' actions
/// during the call.
/// Members 0..n-2 advance as an odometer with running partial sums; the last member's actions
/// are a flat loop over contiguous arrays.
template <class Score, class Visit>
void for_each_joint_action(const InformationTerms& terms, std::span<const int> team, int target,
                           const Information& prior, SearchWorkspace& ws, Visit&& visit) {
  const std::size_t last = team.size() - 1;
  for (std::size_t k = 0; k < team.size(); ++k) {
    ws.offset[k] = terms.offset(team[k], target);
    ws.count[k] = terms.action_count[static_cast<std::size_t>(team[k])];
    ws.choice[k] = 0;
  }
  auto add_member = [&](std::size_t k) {  // partial[k + 1] = partial[k] + term(k, choice[k])
    const std::size_t at = ws.offset[k] + static_cast<std::size_t>(ws.choice[k]);
    ws.partial[k + 1] = {ws.partial[k].a + terms.a[at], ws.partial[k].b + terms.b[at], ws.partial[k].c + terms.c[at]};
  };
  ws.partial[0] = prior;
  for (std::size_t k = 0; k < last; ++k) add_member(k);
  const double* ta = terms.a.data();
  const double* tb = terms.b.data();
  const double* tc = terms.c.data();
  while (true) {
    const Information base = ws.partial[last];
    const std::size_t off = ws.offset[last];
    // Two passes: straight arithmetic the compiler vectorises, then the comparisons.
    const int count = ws.count[last];
    double* numerator = ws.numerator.data();
    double* denominator = ws.denominator.data();
    for (int k = 0; k < count; ++k) {
      const double a = base.a + ta[off + k], b = base.b + tb[off + k], c = base.c + tc[off + k];
      numerator[k] = Score::numerator(a, b, c);
      denominator[k] = Score::denominator(a, b, c);
    }
    for (int k = 0; k < count; ++k) visit(k, numerator[k], denominator[k]);
    std::ptrdiff_t level = static_cast<std::ptrdiff_t>(last) - 1;  // advance the odometer
    while (level >= 0 && ++ws.choice[static_cast<std::size_t>(level)] == ws.count[static_cast<std::size_t>(level)])
      ws.choice[static_cast<std::size_t>(level--)] = 0;
    if (level < 0) return;
    for (std::size_t k = static_cast<std::size_t>(level); k < last; ++k) add_member(k);
  }
}

/// Sweeps every (team, target): block by block of targets, the information terms are computed
/// in parallel, then body(team_begin, team_end, first_target, last_target, terms, ws) runs on
/// chunks of teams in parallel. Each chunk must write only its own results.
template <class Body>
void sweep_teams_and_targets(const SweepInput& input, std::span<const int> members, int team_size, int threads,
                             Body&& body) {
  const int M = static_cast<int>(input.priors.size());
  const std::size_t teams = members.size() / static_cast<std::size_t>(team_size);
  InformationTerms terms;
  for (int first = 0; first < M; first += input.targets_per_block) {
    const int last = std::min(M, first + input.targets_per_block);
    compute_information_terms(input, first, last - first, threads, terms);
    parallel_for(teams, threads, 64, [&](std::size_t begin, std::size_t end) {
      SearchWorkspace ws(static_cast<std::size_t>(team_size), input.max_actions);
      body(begin, end, first, last, terms, ws);
    });
  }
}

}  // namespace mrtt::detail
