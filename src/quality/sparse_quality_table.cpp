#include "mrtt/quality/sparse_quality_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "binomial.hpp"
#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "parallel.hpp"
#include "quality/joint_action_sweep.hpp"

namespace mrtt {

namespace {

using detail::Information;

/// The targets bucketed on a uniform grid of square cells.
class TargetGrid {
 public:
  TargetGrid(const Instance& instance, double cell) {
    const std::size_t M = instance.targets.size();
    if (M == 0) return;
    min_x_ = max_x_ = instance.targets[0].mean.x(), min_y_ = max_y_ = instance.targets[0].mean.y();
    for (const Estimate& t : instance.targets) {
      min_x_ = std::min(min_x_, t.mean.x()), max_x_ = std::max(max_x_, t.mean.x());
      min_y_ = std::min(min_y_, t.mean.y()), max_y_ = std::max(max_y_, t.mean.y());
    }
    // Cells no smaller than the reach (a query visits at most 3×3 of them) and at most ~2 per
    // target, nor more than 2M + 1 along a side (far-apart collinear targets: a thin area).
    const double extent_x = max_x_ - min_x_, extent_y = max_y_ - min_y_, twice_m = 2.0 * static_cast<double>(M);
    const double area = std::max(extent_x, 1e-9) * std::max(extent_y, 1e-9);
    cell_ = std::max({cell, std::sqrt(area / twice_m), extent_x / twice_m, extent_y / twice_m, 1e-9});
    columns_ = static_cast<int>((max_x_ - min_x_) / cell_) + 1, rows_ = static_cast<int>((max_y_ - min_y_) / cell_) + 1;
    first_.assign(static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_) + 1, 0);
    std::vector<int> cell_of(M);
    for (std::size_t j = 0; j < M; ++j) {
      cell_of[j] = column(instance.targets[j].mean.x()) + columns_ * row(instance.targets[j].mean.y());
      ++first_[static_cast<std::size_t>(cell_of[j]) + 1];
    }
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    targets_.resize(M);
    std::vector<int> next(first_.begin(), first_.end() - 1);
    for (std::size_t j = 0; j < M; ++j) targets_[static_cast<std::size_t>(next[static_cast<std::size_t>(cell_of[j])]++)] = static_cast<int>(j);
  }

  /// Calls visit(target) for every target whose mean may lie in [x0, x1] × [y0, y1].
  template <class Visit>
  void for_each_in_box(double x0, double x1, double y0, double y1, Visit&& visit) const {
    if (targets_.empty() || x1 < min_x_ || x0 > max_x_ || y1 < min_y_ || y0 > max_y_) return;
    for (int r = row(y0); r <= row(y1); ++r)
      for (int c = column(x0); c <= column(x1); ++c) {
        const std::size_t cell = static_cast<std::size_t>(c + columns_ * r);
        for (int k = first_[cell]; k < first_[cell + 1]; ++k) visit(targets_[static_cast<std::size_t>(k)]);
      }
  }

 private:
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - min_x_) / cell_)), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - min_y_) / cell_)), 0, rows_ - 1); }
  double min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0, cell_ = 1;
  int columns_ = 0, rows_ = 0;
  std::vector<int> first_, targets_;  // targets of cell c at targets_[first_[c], first_[c + 1])
};

/// Each robot's sensing region in the form the information terms test it, per action, and a disc
/// about its start that holds every region (max_range plus the farthest action's displacement).
struct RobotRegions {
  RobotRegions(const Instance& instance, const std::vector<std::vector<Pose>>& poses) {
    std::size_t actions = 0;
    for (const auto& p : poses) actions += p.size();
    frames.reserve(actions), first_frame.reserve(poses.size()), framed.reserve(poses.size()), reach_radius.reserve(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const SensingRegion region = sensing_region(instance, static_cast<int>(i));
      const Pose& start = instance.robots[i].pose;
      framed.push_back(detail::needs_frame(region, instance.sensor_noise));
      first_frame.push_back(frames.size());
      double farthest = 0.0;  // squared
      for (const Pose& pose : poses[i]) {
        frames.emplace_back(pose.theta, region);
        farthest = std::max(farthest, (pose.x - start.x) * (pose.x - start.x) + (pose.y - start.y) * (pose.y - start.y));
      }
      reach_radius.push_back((region.max_range + std::sqrt(farthest)) * (1.0 + 1e-12));
    }
  }
  const detail::SensorFrame& frame(int robot, int action) const {
    return frames[first_frame[static_cast<std::size_t>(robot)] + static_cast<std::size_t>(action)];
  }
  std::vector<detail::SensorFrame> frames;
  std::vector<std::size_t> first_frame;
  std::vector<bool> framed;
  std::vector<double> reach_radius;  ///< inf without a range limit
};

/// R_j as in `reach_lists`. A robot is in reach when the test the information terms use
/// (`inside_region`) holds for one of its actions; the grid and the disc only skip the rest.
ReachLists reach_from_regions(const Instance& instance, const std::vector<std::vector<Pose>>& poses,
                              const RobotRegions& regions) {
  const std::size_t N = instance.robots.size(), M = instance.targets.size();
  double cell = 0.0;
  for (const double radius : regions.reach_radius)
    if (std::isfinite(radius)) cell = std::max(cell, radius);
  const TargetGrid grid(instance, cell);
  std::vector<std::pair<int, int>> pairs;  // (target, robot), robots increasing
  pairs.reserve(8 * std::max(N, M));
  for (std::size_t i = 0; i < N; ++i) {
    const Pose& start = instance.robots[i].pose;
    const double radius = regions.reach_radius[i];
    const auto test = [&](int j) {
      const Eigen::Vector2d& mean = instance.targets[static_cast<std::size_t>(j)].mean;
      if (!((mean.x() - start.x) * (mean.x() - start.x) + (mean.y() - start.y) * (mean.y() - start.y) <= radius * radius)) return;
      for (std::size_t k = 0; k < poses[i].size(); ++k)
        if (detail::inside_region(regions.frame(static_cast<int>(i), static_cast<int>(k)), mean.x() - poses[i][k].x,
                                  mean.y() - poses[i][k].y)) {
          pairs.emplace_back(j, static_cast<int>(i));
          return;
        }
    };
    if (std::isfinite(radius))
      grid.for_each_in_box(start.x - radius, start.x + radius, start.y - radius, start.y + radius, test);
    else
      for (std::size_t j = 0; j < M; ++j) test(static_cast<int>(j));
  }
  ReachLists reach;
  reach.first.assign(M + 1, 0);
  for (const auto& [j, i] : pairs) ++reach.first[static_cast<std::size_t>(j) + 1];
  for (std::size_t j = 1; j <= M; ++j) reach.first[j] += reach.first[j - 1];
  reach.robots.resize(pairs.size());
  std::vector<int> next(reach.first.begin(), reach.first.end() - 1);
  for (const auto& [j, i] : pairs) reach.robots[static_cast<std::size_t>(next[static_cast<std::size_t>(j)]++)] = i;
  return reach;
}

/// The entries of a block of consecutive targets, built by one worker, and its scratch space.
struct BlockEntries {
  std::vector<int> members, actions, count;  ///< count: entries per target of the block
  std::vector<double> quality;
  std::vector<Information<>> terms, level;  ///< terms of reach member m, action a at m·A_max + a
  std::vector<std::size_t> subset;
  std::vector<int> choice, best;
};

/// Every non-empty T ⊆ R_j with |T| ≤ n, its first best joint action and w(T, j), with the dense
/// kernel's arithmetic: partial sums prior + terms in robot order, candidates compared by cross
/// multiplication, strictly, in lexicographic joint-action order.
template <class Score, bool full_rank>
void score_target(const detail::SweepInput& input, const RobotRegions& regions, std::span<const int> reach, int j, int n,
                  BlockEntries& out) {
  const Instance& instance = input.instance;
  const Estimate& target = instance.targets[static_cast<std::size_t>(j)];
  const std::size_t R = reach.size(), before = out.quality.size();
  std::size_t stride = 0;
  for (const int robot : reach) stride = std::max(stride, input.poses[static_cast<std::size_t>(robot)].size());
  out.terms.resize(R * stride);
  const auto actions_of = [&](std::size_t m) { return static_cast<int>(input.poses[static_cast<std::size_t>(reach[m])].size()); };
  for (std::size_t m = 0; m < R; ++m) {
    const int robot = reach[m];
    const SensorKind sensor = instance.robots[static_cast<std::size_t>(robot)].sensor;
    const auto& poses = input.poses[static_cast<std::size_t>(robot)];
    for (std::size_t k = 0; k < poses.size(); ++k) {
      const double dx = target.mean.x() - poses[k].x, dy = target.mean.y() - poses[k].y;
      out.terms[m * stride + k] =
          regions.framed[static_cast<std::size_t>(robot)]
              ? detail::information_form(sensor, instance.sensor_noise, regions.frame(robot, static_cast<int>(k)), dx, dy)
              : detail::information_form(sensor, instance.sensor_noise, dx, dy);
    }
  }
  const auto term = [&](std::size_t l, int action) -> const Information<>& { return out.terms[out.subset[l] * stride + static_cast<std::size_t>(action)]; };
  const Information<>& prior = input.priors[static_cast<std::size_t>(j)];
  const double prior_metric = Score::posterior_metric(detail::score_of<Score>(prior));
  for (std::size_t k = 1; k <= std::min<std::size_t>(static_cast<std::size_t>(n), R); ++k) {
    out.subset.resize(k);
    for (std::size_t l = 0; l < k; ++l) out.subset[l] = l;
    while (true) {
      out.choice.assign(k, 0), out.best.assign(k, 0), out.level.assign(k, prior);
      for (std::size_t l = 0; l + 1 < k; ++l) out.level[l + 1] = detail::add_information<full_rank>(out.level[l], term(l, 0));
      double best_numerator = std::numeric_limits<double>::infinity(), best_denominator = 1.0;
      const Information<>* last_terms = out.terms.data() + out.subset[k - 1] * stride;
      const int last_count = actions_of(out.subset[k - 1]);
      while (true) {  // the last member's actions innermost, on its partial sum: lexicographic order
        const Information<>& base = out.level[k - 1];
        for (int action = 0; action < last_count; ++action) {
          const Information<> y = detail::add_information<full_rank>(base, last_terms[action]);
          const double numerator = Score::numerator(y.a, y.b, y.c, y.d), denominator = Score::denominator(y.a, y.b, y.c, y.d);
          if (numerator * best_denominator < best_numerator * denominator) {
            best_numerator = numerator, best_denominator = denominator;
            std::copy(out.choice.begin(), out.choice.end() - 1, out.best.begin());
            out.best[k - 1] = action;
          }
        }
        std::size_t l = k - 1;  // advance the odometer over the other members
        while (l > 0 && ++out.choice[l - 1] == actions_of(out.subset[l - 1])) out.choice[--l] = 0;
        if (l == 0) break;
        for (std::size_t m = l - 1; m + 1 < k; ++m) out.level[m + 1] = detail::add_information<full_rank>(out.level[m], term(m, out.choice[m]));
      }
      const double quality = std::max(0.0, prior_metric - Score::posterior_metric(best_numerator / best_denominator));
      if (quality > 0.0) {
        for (std::size_t l = 0; l < static_cast<std::size_t>(n); ++l) {
          out.members.push_back(l < k ? reach[out.subset[l]] : -1);
          out.actions.push_back(l < k ? out.best[l] : -1);
        }
        out.quality.push_back(quality);
      }
      std::size_t l = k;  // next subset in lexicographic order
      while (l > 0 && out.subset[l - 1] == R - k + (l - 1)) --l;
      if (l == 0) break;
      ++out.subset[l - 1];
      for (std::size_t m = l; m < k; ++m) out.subset[m] = out.subset[m - 1] + 1;
    }
  }
  out.count.push_back(static_cast<int>(out.quality.size() - before));
}

}  // namespace

ReachLists reach_lists(const Instance& instance) {
  const detail::SweepInput input(instance);
  return reach_from_regions(instance, input.poses, RobotRegions(instance, input.poses));
}

double sparse_entry_count(const ReachLists& reach, int team_size) {
  double count = 0.0;
  for (std::size_t j = 0; j + 1 < reach.first.size(); ++j)
    for (int k = 1; k <= team_size; ++k) count += detail::binomial<double>(reach.first[j + 1] - reach.first[j], k);
  return count;
}

namespace {

SparseQualityTable build_from(const Instance& instance, const detail::SweepInput& input, const RobotRegions& regions,
                              const ReachLists& reach, const QualityTableOptions& options);

}  // namespace

SparseQualityTable build_sparse_quality_table(const Instance& instance, const QualityTableOptions& options) {
  validate(instance);
  const detail::SweepInput input(instance);
  const RobotRegions regions(instance, input.poses);
  return build_from(instance, input, regions, reach_from_regions(instance, input.poses, regions), options);
}

SparseQualityTable build_sparse_quality_table(const Instance& instance, const ReachLists& reach,
                                              const QualityTableOptions& options) {
  const detail::SweepInput input(instance);
  return build_from(instance, input, RobotRegions(instance, input.poses), reach, options);
}

namespace {

SparseQualityTable build_from(const Instance& instance, const detail::SweepInput& input, const RobotRegions& regions,
                              const ReachLists& reach, const QualityTableOptions& options) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size()), n = instance.team_size;
  const double entries = sparse_entry_count(reach, n);
  if (entries > std::numeric_limits<int>::max())  // entries are indexed by int, as teams are (count_teams)
    throw InvalidInput("team_size", "the sparse quality table for " + std::to_string(N) + " robots in teams of " +
                                        std::to_string(n) + " has too many entries to index");
  const double bytes = entries * (static_cast<double>(n) * 2 * sizeof(int) + sizeof(double) + sizeof(int));
  const std::size_t limit = memory_limit_or_default(options.max_bytes);
  if (bytes > static_cast<double>(limit))
    throw LimitExceeded(Limit::memory_bytes, bytes, static_cast<double>(limit),
                        "the sparse quality table for " + std::to_string(N) + " robots in teams of " + std::to_string(n) +
                            " and " + std::to_string(M) + " targets needs " +
                            format_bytes(static_cast<std::size_t>(bytes)) + ", above the limit of " + format_bytes(limit));
  constexpr int block = 512;  // targets per worker's block: its entries are appended in block order
  std::vector<BlockEntries> blocks(static_cast<std::size_t>((M + block - 1) / block));
  detail::parallel_for(blocks.size(), options.threads, 1, [&](std::size_t begin, std::size_t end) {
    detail::with_score(instance.metric, [&](auto score) {
      for (std::size_t b = begin; b < end; ++b)
        for (int j = static_cast<int>(b) * block; j < std::min(M, static_cast<int>(b + 1) * block); ++j) {
          const std::span<const int> robots(reach.robots.data() + reach.first[static_cast<std::size_t>(j)],
                                            static_cast<std::size_t>(reach.first[static_cast<std::size_t>(j) + 1] - reach.first[static_cast<std::size_t>(j)]));
          if (input.full_rank)
            score_target<decltype(score), true>(input, regions, robots, j, n, blocks[b]);
          else
            score_target<decltype(score), false>(input, regions, robots, j, n, blocks[b]);
        }
    });
  });

  SparseQualityTable table;
  table.team_size = n, table.num_robots = N, table.num_targets = M;
  table.reach_begin = reach.first, table.reach = reach.robots;
  table.entry_begin.push_back(0);
  int j = 0;
  for (BlockEntries& e : blocks) {
    table.members.insert(table.members.end(), e.members.begin(), e.members.end());
    table.best_actions.insert(table.best_actions.end(), e.actions.begin(), e.actions.end());
    table.quality.insert(table.quality.end(), e.quality.begin(), e.quality.end());
    for (const int count : e.count) {
      table.entry_target.insert(table.entry_target.end(), static_cast<std::size_t>(count), j++);
      table.entry_begin.push_back(static_cast<int>(table.entry_target.size()));
    }
    e = {};
  }
  return table;
}

}  // namespace

bool has_finite_reach(const Instance& instance) {
  for (int i = 0; i < static_cast<int>(instance.robots.size()); ++i)
    if (!std::isfinite(sensing_region(instance, i).max_range)) return false;
  return true;
}

bool prefers_sparse_table(const Instance& instance, const ReachLists& reach) {
  if (!has_finite_reach(instance)) return false;
  const double dense_cells = detail::binomial<double>(static_cast<int>(instance.robots.size()), instance.team_size) *
                             static_cast<double>(instance.targets.size());
  return 4.0 * sparse_entry_count(reach, instance.team_size) < dense_cells;
}

}  // namespace mrtt
