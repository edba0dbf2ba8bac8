#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>

#include "mrtt/assign/bounds.hpp"
#include "mrtt/assign/sparse_lsap.hpp"
#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "assign/top_rows.hpp"
#include "binomial.hpp"
#include "parallel.hpp"
#include "quality/joint_action_sweep.hpp"

namespace mrtt {

namespace {

using detail::Information;

/// A member of a row: a position in a robot list, and the robot's action.
struct Choice {
  int position;
  int action;
};

/// Calls visit(state) for every choice of `size` members among the positions [0, count) of a
/// list, increasing, with an action each (position m has actions(m)); the members are in
/// `chosen`, and `state` folds along them as next(state, position, action), so partial sums are
/// shared by the rows that extend them. Rows go in lexicographic order of their (position, action) pairs.
template <class State, class Actions, class Next, class Visit>
void for_each_choice(std::size_t count, std::size_t size, const Actions& actions, const Next& next, const State& state,
                     std::vector<Choice>& chosen, const Visit& visit, std::size_t from = 0) {
  if (chosen.size() == size) {
    visit(state);
    return;
  }
  for (std::size_t m = from; m + (size - chosen.size()) <= count; ++m)
    for (int a = 0; a < actions(m); ++a) {
      chosen.push_back({static_cast<int>(m), a});
      for_each_choice(count, size, actions, next, next(state, m, a), chosen, visit, m + 1);
      chosen.pop_back();
    }
}

/// Σ_i |A_i|.
std::int64_t total_actions(const Instance& instance) {
  std::int64_t actions = 0;
  for (int i = 0; i < static_cast<int>(instance.robots.size()); ++i) actions += static_cast<std::int64_t>(robot_actions(instance, i).size());
  return actions;
}

/// What every target's part reads.
struct BoundInput {
  const Instance& instance;
  const ReachLists& reach;
  detail::SweepInput sweep;
  int N, M, n;
  std::int64_t actions;  ///< Σ_i |A_i| over every robot
  std::span<const int> in_reach(int j) const {
    return {reach.robots.data() + reach.first[static_cast<std::size_t>(j)],
            static_cast<std::size_t>(reach.first[static_cast<std::size_t>(j) + 1] - reach.first[static_cast<std::size_t>(j)])};
  }
  int action_count(int robot) const { return static_cast<int>(sweep.poses[static_cast<std::size_t>(robot)].size()); }
};

/// The robots out of `reach` (increasing), all of them or the first `most`.
void robots_outside(int N, std::span<const int> reach, std::size_t most, std::vector<int>& out) {
  out.clear();
  for (int r = 0; r < N && out.size() < most; ++r)
    if (!std::binary_search(reach.begin(), reach.end(), r)) out.push_back(r);
}

/// Rows of each class (T, a_T) of target j with |T| = k at [k], k = 1..n: e_{n−k}, the sum over
/// the (n − k)-subsets X of the robots out of reach of Π_{i∈X} |A_i|. Exact when below M, else
/// some value ≥ M. e_1 is every robot's action count less those in reach, O(|R_j|); a higher e_d
/// is first bounded below by C(N − |R_j|, d) (every |A_i| ≥ 1) and counted on the robots out of
/// reach (into `outside`) only when that is below M: an O(N) scan only when few robots are out of reach.
std::vector<double> class_sizes(const BoundInput& in, std::span<const int> reach, std::vector<int>& outside) {
  const int out_of_reach = in.N - static_cast<int>(reach.size());
  std::vector<double> sizes(static_cast<std::size_t>(in.n) + 1, 0.0), sums;  // sums[d]: e_d of the outside counts
  for (int k = 1; k <= in.n; ++k) {
    const int d = in.n - k;
    if (d == 1) {
      std::int64_t outside_actions = in.actions;
      for (const int r : reach) outside_actions -= in.action_count(r);
      sizes[static_cast<std::size_t>(k)] = static_cast<double>(outside_actions);
      continue;
    }
    const double at_least = detail::binomial<double>(out_of_reach, d);  // exact for d = 0
    if (at_least >= in.M || d == 0) {
      sizes[static_cast<std::size_t>(k)] = at_least;
      continue;
    }
    if (sums.empty()) {
      robots_outside(in.N, reach, static_cast<std::size_t>(in.N), outside);
      sums.assign(static_cast<std::size_t>(in.n), 0.0), sums[0] = 1.0;
      for (const int r : outside)
        for (std::size_t e = sums.size(); e-- > 1;) sums[e] += sums[e - 1] * in.action_count(r);
    }
    sizes[static_cast<std::size_t>(k)] = sums[static_cast<std::size_t>(d)];
  }
  return sizes;
}

/// Whether a class of size `size` holds rows but fewer than M: its rows are explicit.
bool small_class(double size, int M) { return size >= 1.0 && size < M; }

/// A target's part of the bound: its free option, and its explicit rows worth more than it.
struct TargetRows {
  std::vector<int> free;  ///< the free option's row (n robots, increasing, then their actions); empty: none
  double free_weight = 0.0;
  std::vector<int> rows;  ///< explicit rows, 2n ints each as `free`
  std::vector<double> weight;
};

/// One worker's scratch space, reused from target to target.
struct Scratch {
  std::vector<Information<>> terms;  ///< reach member m, action a at m · stride + a
  std::size_t stride = 0;
  std::vector<int> outside;
  std::vector<Choice> chosen, completion, best;
  std::vector<int> pool;  ///< rows offered to `top`, 2n ints each; `top` holds their numbers
  detail::TopRows<int> top{1};
};

/// Appends the row T ∪ X (both increasing, merged) with the actions of each to `out`.
void append_row(std::span<const int> reach, const std::vector<Choice>& t, std::span<const int> outside,
                const std::vector<Choice>& x, std::vector<int>& out) {
  const std::size_t n = t.size() + x.size(), at = out.size();
  out.resize(at + 2 * n);
  std::size_t i = 0, k = 0;
  for (std::size_t l = 0; l < n; ++l) {
    const bool from_t = k == x.size() || (i < t.size() && reach[static_cast<std::size_t>(t[i].position)] < outside[static_cast<std::size_t>(x[k].position)]);
    const Choice& c = from_t ? t[i++] : x[k++];
    out[at + l] = from_t ? reach[static_cast<std::size_t>(c.position)] : outside[static_cast<std::size_t>(c.position)];
    out[at + n + l] = c.action;
  }
}

/// q_j of a row (n robots, then their actions) by team_quality's arithmetic: the members'
/// measurement information summed in robot order (zero for those out of reach), then the metric.
double row_weight(const BoundInput& in, int j, std::span<const int> reach, const Scratch& s, const int* row) {
  Eigen::Matrix2d information = Eigen::Matrix2d::Zero();
  for (int l = 0; l < in.n; ++l) {
    const auto at = std::lower_bound(reach.begin(), reach.end(), row[l]);
    if (at == reach.end() || *at != row[l]) {
      information += Eigen::Matrix2d::Zero();
      continue;
    }
    const Information<>& y = s.terms[static_cast<std::size_t>(at - reach.begin()) * s.stride + static_cast<std::size_t>(row[in.n + l])];
    information += Eigen::Matrix2d{{y.a, y.b}, {y.b, y.c}};
  }
  return information_quality(in.instance, j, information);
}

/// Target j's free option and its `keep` best explicit rows (see relaxed_hungarian). Rows are
/// screened with the kernel's arithmetic (prior plus terms in robot order, scores compared by
/// cross multiplication) and weighed as team_quality weighs them.
template <class Score>
void target_rows(const BoundInput& in, int j, std::size_t keep, Scratch& s, TargetRows& out) {
  const std::span<const int> reach = in.in_reach(j);
  const std::size_t R = reach.size(), n = static_cast<std::size_t>(in.n);
  if (R == 0) return;
  s.stride = 0;
  for (const int r : reach) s.stride = std::max(s.stride, static_cast<std::size_t>(in.action_count(r)));
  s.terms.resize(R * s.stride);
  const Eigen::Vector2d& mean = in.instance.targets[static_cast<std::size_t>(j)].mean;
  for (std::size_t m = 0; m < R; ++m) {
    const int robot = reach[m];
    const SensingRegion region = sensing_region(in.instance, robot);
    const SensorKind sensor = in.instance.robots[static_cast<std::size_t>(robot)].sensor;
    const std::vector<Pose>& poses = in.sweep.poses[static_cast<std::size_t>(robot)];
    for (std::size_t a = 0; a < poses.size(); ++a)
      s.terms[m * s.stride + a] = detail::pose_information(sensor, in.instance.sensor_noise, poses[a], mean.x(), mean.y(), region);
  }
  const std::vector<double> sizes = class_sizes(in, reach, s.outside);
  for (std::size_t k = 1; k < std::min(n, R + 1); ++k)
    if (small_class(sizes[k], in.M)) {  // its rows are listed, each at least one robot out of reach
      robots_outside(in.N, reach, static_cast<std::size_t>(in.N), s.outside);
      break;
    }
  const auto actions = [&](std::size_t m) { return in.action_count(reach[m]); };
  const auto add = [&](const Information<>& y, std::size_t m, int a) { return detail::add_information(y, s.terms[m * s.stride + static_cast<std::size_t>(a)]); };
  const Information<>& prior = in.sweep.priors[static_cast<std::size_t>(j)];

  // The free option: the best row of a class of at least M rows; worth more than nothing.
  double best_numerator = Score::numerator(prior.a, prior.b, prior.c, prior.d), best_denominator = Score::denominator(prior.a, prior.b, prior.c, prior.d);
  s.best.clear();
  for (std::size_t k = 1; k <= std::min(n, R); ++k)
    if (sizes[k] >= in.M)
      for_each_choice(R, k, actions, add, prior, s.chosen, [&](const Information<>& y) {
        const double numerator = Score::numerator(y.a, y.b, y.c, y.d), denominator = Score::denominator(y.a, y.b, y.c, y.d);
        if (numerator * best_denominator < best_numerator * denominator)
          best_numerator = numerator, best_denominator = denominator, s.best = s.chosen;
      });

  // Explicit rows worth more than the free option, the `keep` best of them.
  s.top.clear(keep), s.pool.clear();
  for (std::size_t k = 1; k <= std::min(n, R); ++k) {
    if (!small_class(sizes[k], in.M)) continue;
    for_each_choice(R, k, actions, add, prior, s.chosen, [&](const Information<>& y) {
      const double numerator = Score::numerator(y.a, y.b, y.c, y.d), denominator = Score::denominator(y.a, y.b, y.c, y.d);
      if (!(numerator * best_denominator < best_numerator * denominator)) return;
      const double score = numerator / denominator;
      const auto offer = [&](std::span<const int> outside) {  // the row s.chosen ∪ s.completion
        if (!s.top.would_keep(numerator, denominator)) return;
        append_row(reach, s.chosen, outside, s.completion, s.pool);
        if (!s.top.offer({score, static_cast<int>(s.pool.size() / (2 * n)) - 1})) s.pool.resize(s.pool.size() - 2 * n);
      };
      if (k == n) {
        offer({});
        return;
      }
      for_each_choice(s.outside.size(), n - k, [&](std::size_t m) { return in.action_count(s.outside[m]); },
                      [](int, std::size_t, int) { return 0; }, 0, s.completion, [&](int) { offer(s.outside); });
    });
  }

  if (!s.best.empty()) {  // completed with the lowest robots out of reach, action 0
    s.completion.clear();
    robots_outside(in.N, reach, n - s.best.size(), s.outside);
    for (std::size_t x = 0; x < s.outside.size(); ++x) s.completion.push_back({static_cast<int>(x), 0});
    append_row(reach, s.best, s.outside, s.completion, out.free);
    s.completion.clear();
    out.free_weight = row_weight(in, j, reach, s, out.free.data());
  }
  std::vector<int> kept;
  for (const auto& row : s.top.rows()) kept.push_back(row.row);
  std::sort(kept.begin(), kept.end());
  for (const int r : kept) {
    const int* row = s.pool.data() + static_cast<std::size_t>(r) * 2 * n;
    const double weight = row_weight(in, j, reach, s, row);
    if (weight <= out.free_weight) continue;
    out.rows.insert(out.rows.end(), row, row + 2 * n);
    out.weight.push_back(weight);
  }
}

/// How many of its best explicit rows each target keeps: 1 + the other targets that may share
/// one. That suffices: a target using an explicit row outside its best K can swap to one of
/// them, since the others use at most K − 1 of them. When every explicit row lies in its target's reach (no small class
/// has members out of reach), a shared row lies in both lists, so those are the targets k with
/// |R_j ∩ R_k| ≥ n; otherwise any target may share one: M.
std::vector<std::size_t> rows_to_keep(const BoundInput& in) {
  const std::size_t M = static_cast<std::size_t>(in.M);
  std::vector<int> outside;
  for (int j = 0; j < in.M; ++j) {
    const std::vector<double> sizes = class_sizes(in, in.in_reach(j), outside);
    for (int k = 1; k < std::min(in.n, static_cast<int>(in.in_reach(j).size()) + 1); ++k)
      if (small_class(sizes[static_cast<std::size_t>(k)], in.M)) return std::vector<std::size_t>(M, M);
  }
  std::vector<int> first(static_cast<std::size_t>(in.N) + 1, 0), targets(in.reach.robots.size());  // targets of each robot
  for (const int r : in.reach.robots) ++first[static_cast<std::size_t>(r) + 1];
  for (std::size_t r = 1; r < first.size(); ++r) first[r] += first[r - 1];
  std::vector<int> next(first.begin(), first.end() - 1);
  for (int j = 0; j < in.M; ++j)
    for (const int r : in.in_reach(j)) targets[static_cast<std::size_t>(next[static_cast<std::size_t>(r)]++)] = j;
  std::vector<std::size_t> keep(M);
  std::vector<int> shared(M, 0), touched;
  for (int j = 0; j < in.M; ++j) {
    std::size_t others = 0;
    for (const int r : in.in_reach(j))
      for (int t = first[static_cast<std::size_t>(r)]; t < first[static_cast<std::size_t>(r) + 1]; ++t) {
        const int k = targets[static_cast<std::size_t>(t)];
        if (k == j) continue;
        if (shared[static_cast<std::size_t>(k)]++ == 0) touched.push_back(k);
        if (shared[static_cast<std::size_t>(k)] == in.n) ++others;
      }
    for (const int k : touched) shared[static_cast<std::size_t>(k)] = 0;
    touched.clear();
    keep[static_cast<std::size_t>(j)] = std::min(M, 1 + others);
  }
  return keep;
}

/// At most how many explicit rows target j has: over its small classes, the class's rows times
/// the subsets T of R_j of its size with their joint actions.
double explicit_rows(const BoundInput& in, int j, std::vector<int>& outside) {
  const std::span<const int> reach = in.in_reach(j);
  const std::vector<double> sizes = class_sizes(in, reach, outside);
  std::vector<double> subsets(static_cast<std::size_t>(in.n) + 1, 0.0);  // [k]: e_k of the action counts in reach
  subsets[0] = 1.0;
  for (const int r : reach)
    for (std::size_t k = subsets.size(); k-- > 1;) subsets[k] += subsets[k - 1] * in.action_count(r);
  double rows = 0.0;
  for (std::size_t k = 1; k < sizes.size(); ++k)
    if (small_class(sizes[k], in.M)) rows += subsets[k] * sizes[k];
  return rows;
}

/// Refuses (LimitExceeded, Limit::memory_bytes) a bound whose kept rows, each 2n ints and its
/// weight in its target's part and a column, weight, pointer and two indices in the matching's
/// graph, need more than `max_bytes` (0: the default limit); InvalidInput when they are too many
/// for the matching's int indices.
void check_kept_rows(const BoundInput& in, const std::vector<std::size_t>& keep, std::size_t max_bytes) {
  double rows = 0.0;
  std::vector<int> outside;
  for (int j = 0; j < in.M; ++j) rows += std::min(static_cast<double>(keep[static_cast<std::size_t>(j)]), explicit_rows(in, j, outside));
  const std::string request = "the relaxed-Hungarian bound for " + std::to_string(in.N) + " robots in teams of " + std::to_string(in.n) +
                              " and " + std::to_string(in.M) + " targets";
  const double bytes = rows * (2.0 * in.n * sizeof(int) + 2 * sizeof(double) + sizeof(const int*) + 3 * sizeof(int));
  check_memory_limit(bytes, max_bytes, request + " keeps up to " + std::to_string(static_cast<std::uint64_t>(rows)) + " rows, which",
                     "need");
  if (rows > std::numeric_limits<int>::max())
    throw InvalidInput("team_size", request + " keeps too many rows to index");
}

/// Column of each explicit row of every target (targets in order, their rows in order): equal
/// rows share a column. Rows are grouped by their first robot, then sorted within a group.
std::vector<int> row_columns(const std::vector<TargetRows>& parts, int N, int n, int& columns) {
  std::vector<const int*> rows;
  for (const TargetRows& part : parts)
    for (std::size_t r = 0; r < part.weight.size(); ++r) rows.push_back(part.rows.data() + r * 2 * static_cast<std::size_t>(n));
  std::vector<int> first(static_cast<std::size_t>(N) + 1, 0), order(rows.size());
  for (const int* row : rows) ++first[static_cast<std::size_t>(row[0]) + 1];
  for (std::size_t r = 1; r < first.size(); ++r) first[r] += first[r - 1];
  std::vector<int> next(first.begin(), first.end() - 1);
  for (std::size_t e = 0; e < rows.size(); ++e) order[static_cast<std::size_t>(next[static_cast<std::size_t>(rows[e][0])]++)] = static_cast<int>(e);
  const auto less = [&](int a, int b) {
    return std::lexicographical_compare(rows[static_cast<std::size_t>(a)], rows[static_cast<std::size_t>(a)] + 2 * n,
                                        rows[static_cast<std::size_t>(b)], rows[static_cast<std::size_t>(b)] + 2 * n);
  };
  std::vector<int> column(rows.size());
  columns = 0;
  for (int r = 0; r < N; ++r) {
    const auto begin = order.begin() + first[static_cast<std::size_t>(r)], end = order.begin() + first[static_cast<std::size_t>(r) + 1];
    std::sort(begin, end, less);
    for (auto e = begin; e != end; ++e) {
      if (e == begin || less(*(e - 1), *e)) ++columns;
      column[static_cast<std::size_t>(*e)] = columns - 1;
    }
  }
  return column;
}

}  // namespace

Assignment relaxed_hungarian(const Instance& instance, const ReachLists& reach, int threads, std::size_t max_bytes) {
  validate(instance);
  validate(reach, instance);
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size()), n = instance.team_size;
  const BoundInput in{instance, reach, detail::SweepInput(instance), N, M, n, total_actions(instance)};
  const std::vector<std::size_t> keep = rows_to_keep(in);
  check_kept_rows(in, keep, max_bytes);
  std::vector<TargetRows> parts(static_cast<std::size_t>(M));
  detail::parallel_for(parts.size(), threads, 64, [&](std::size_t begin, std::size_t end) {
    Scratch scratch;
    detail::with_score(instance.metric, [&](auto score) {
      for (std::size_t j = begin; j < end; ++j) target_rows<decltype(score)>(in, static_cast<int>(j), keep[j], scratch, parts[j]);
    });
  });

  // Targets against explicit rows, each with a private zero column (its free option): an
  // explicit row is worth what it adds to the free option.
  SparseBipartite graph;
  graph.rows = M;
  graph.column = row_columns(parts, N, n, graph.columns);
  graph.row_begin.push_back(0);
  for (const TargetRows& part : parts) {
    for (const double w : part.weight) graph.weight.push_back(w - part.free_weight);
    graph.row_begin.push_back(static_cast<int>(graph.weight.size()));
  }
  const std::vector<int> column_of_target = max_weight_matching(graph);

  Assignment result;
  result.algorithm = Algorithm::relaxed_hungarian;
  result.team_size = n;
  result.status = AssignmentStatus::upper_bound;
  result.table_kind = TableKind::sparse;
  std::vector<bool> busy(static_cast<std::size_t>(N), false);
  for (int j = 0; j < M; ++j) {
    const TargetRows& part = parts[static_cast<std::size_t>(j)];
    const int* row = part.free.empty() ? nullptr : part.free.data();
    double quality = part.free_weight;
    for (int e = graph.row_begin[static_cast<std::size_t>(j)]; e < graph.row_begin[static_cast<std::size_t>(j) + 1]; ++e)
      if (graph.column[static_cast<std::size_t>(e)] == column_of_target[static_cast<std::size_t>(j)]) {
        const std::size_t r = static_cast<std::size_t>(e - graph.row_begin[static_cast<std::size_t>(j)]);
        row = part.rows.data() + r * 2 * static_cast<std::size_t>(n), quality = part.weight[r];
      }
    if (!row || !(quality > 0.0)) {
      result.uncovered_targets.push_back(j);
      continue;
    }
    for (int l = 0; l < n; ++l) busy[static_cast<std::size_t>(row[l])] = true;
    result.teams.push_back({j, {row, row + n}, {row + n, row + 2 * n}, quality});
    result.value += quality;
  }
  for (int i = 0; i < N; ++i)
    if (!busy[static_cast<std::size_t>(i)]) result.idle_robots.push_back(i);
  return result;
}

}  // namespace mrtt
