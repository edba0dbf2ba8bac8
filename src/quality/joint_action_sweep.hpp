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
/// structure of arrays with the targets innermost: for one (robot, action) the block's targets
/// are contiguous, so the kernels' loops over targets vectorise. Blocks keep memory bounded.
struct InformationTerms {
  std::vector<double> a, b, c;
  std::vector<std::size_t> first_row;  ///< row of (robot, action 0); rows of one robot are consecutive
  std::vector<int> action_count;
  int first_target = 0;
  int block_size = 0;  ///< targets in this block: the length of every row

  std::size_t row(int robot, int action) const {
    return (first_row[static_cast<std::size_t>(robot)] + static_cast<std::size_t>(action)) *
           static_cast<std::size_t>(block_size);
  }
};

/// What every sweep needs of an instance, computed once.
struct SweepInput {
  explicit SweepInput(const Instance& instance);
  const Instance& instance;
  std::vector<std::vector<Pose>> poses;  ///< each robot's pose after each of its actions
  std::vector<Information> priors;       ///< (P⁻)⁻¹ of each target
  int targets_per_block;                 ///< about 4 MiB of information terms per block
};

/// Fills `terms` for targets [first_target, first_target + target_count), reusing its buffers
/// across blocks (a fresh allocation per block would cost a page fault and a memset per page).
void compute_information_terms(const SweepInput& input, int first_target, int target_count, int threads,
                               InformationTerms& terms);

/// Summed information of a block of targets: target j's matrix is [[a[j], b[j]], [b[j], c[j]]].
struct BlockInformation {
  const double* a;
  const double* b;
  const double* c;
};

/// Per-thread scratch space: the running sums of the enumeration and the kernels' per-target
/// best candidates, one slot per target of the block.
struct SearchWorkspace {
  SearchWorkspace(std::size_t team_size, std::size_t block_size)
      : choice(team_size), count(team_size), stride(team_size),
        partial(3 * team_size * block_size), best_numerator(block_size), best_denominator(block_size),
        best_index(block_size) {}
  std::vector<int> choice, count;
  std::vector<long long> stride;  ///< mixed-radix weight of each member's action in the joint index
  std::vector<double> partial;    ///< level k: priors plus the terms of members 0..k-1, as a, b, c rows
  std::vector<double> best_numerator, best_denominator, best_index;
};

/// Calls visit(joint_index, base, last) for every joint action of `team`, in lexicographic order
/// (joint_index is its mixed-radix rank): target j's information under it is base[j] + last[j]
/// for j in the block. Members 0..n-2 advance as an odometer with running partial sums, so each
/// joint action costs the visit's own loop over targets only.
template <class Visit>
void for_each_joint_action(const InformationTerms& terms, const BlockInformation& priors, std::span<const int> team,
                           SearchWorkspace& ws, Visit&& visit) {
  const std::size_t n = team.size(), last = n - 1, B = static_cast<std::size_t>(terms.block_size);
  for (std::size_t k = n; k-- > 0;) {
    ws.count[k] = terms.action_count[static_cast<std::size_t>(team[k])];
    ws.stride[k] = k == last ? 1 : ws.stride[k + 1] * ws.count[k + 1];
    ws.choice[k] = 0;
  }
  const auto level = [&](std::size_t k) {  // the sums before member k
    double* p = ws.partial.data() + 3 * k * B;
    return k == 0 ? priors : BlockInformation{p, p + B, p + 2 * B};
  };
  const auto add_member = [&](std::size_t k) {  // level k + 1 = level k + term(k, choice[k])
    const BlockInformation from = level(k);
    double* to = ws.partial.data() + 3 * (k + 1) * B;
    const std::size_t row = terms.row(team[k], ws.choice[k]);
    const double *ta = terms.a.data() + row, *tb = terms.b.data() + row, *tc = terms.c.data() + row;
    for (std::size_t j = 0; j < B; ++j) {
      to[j] = from.a[j] + ta[j];
      to[B + j] = from.b[j] + tb[j];
      to[2 * B + j] = from.c[j] + tc[j];
    }
  };
  for (std::size_t k = 0; k < last; ++k) add_member(k);
  while (true) {
    long long index = 0;
    for (std::size_t k = 0; k < last; ++k) index += ws.choice[k] * ws.stride[k];
    const BlockInformation base = level(last);
    for (int action = 0; action < ws.count[last]; ++action) {
      const std::size_t row = terms.row(team[last], action);
      visit(index + action, base, BlockInformation{terms.a.data() + row, terms.b.data() + row, terms.c.data() + row});
    }
    std::ptrdiff_t k = static_cast<std::ptrdiff_t>(last) - 1;  // advance the odometer
    while (k >= 0 && ++ws.choice[static_cast<std::size_t>(k)] == ws.count[static_cast<std::size_t>(k)])
      ws.choice[static_cast<std::size_t>(k--)] = 0;
    if (k < 0) return;
    for (std::size_t l = static_cast<std::size_t>(k); l < last; ++l) add_member(l);
  }
}

/// Actions of each member for the joint action of mixed-radix rank `index`.
void decode_joint_action(long long index, std::span<const int> counts, std::span<int> actions);

/// Sweeps every (team, target): block by block of targets, the information terms are computed
/// in parallel, then body(team_begin, team_end, first_target, last_target, terms, priors, ws)
/// runs on chunks of teams in parallel. Each chunk must write only its own results.
template <class Body>
void sweep_teams_and_targets(const SweepInput& input, std::span<const int> members, int team_size, int threads,
                             Body&& body) {
  const int M = static_cast<int>(input.priors.size());
  const std::size_t teams = members.size() / static_cast<std::size_t>(team_size);
  InformationTerms terms;
  std::vector<double> prior_a, prior_b, prior_c;
  for (int first = 0; first < M; first += input.targets_per_block) {
    const int last = std::min(M, first + input.targets_per_block);
    compute_information_terms(input, first, last - first, threads, terms);
    prior_a.clear(), prior_b.clear(), prior_c.clear();
    for (int j = first; j < last; ++j) {
      const Information& p = input.priors[static_cast<std::size_t>(j)];
      prior_a.push_back(p.a), prior_b.push_back(p.b), prior_c.push_back(p.c);
    }
    const BlockInformation priors{prior_a.data(), prior_b.data(), prior_c.data()};
    parallel_for(teams, threads, 64, [&](std::size_t begin, std::size_t end) {
      SearchWorkspace ws(static_cast<std::size_t>(team_size), static_cast<std::size_t>(last - first));
      body(begin, end, first, last, terms, priors, ws);
    });
  }
}

}  // namespace mrtt::detail
