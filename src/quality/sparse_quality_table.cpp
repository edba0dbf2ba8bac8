#include "mrtt/quality/sparse_quality_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "binomial.hpp"
#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "parallel.hpp"
#include "quality/joint_action_sweep.hpp"

namespace mrtt {

namespace {

using detail::Information;

/// Points bucketed on a uniform grid of square cells. Their positions are copied in cell order,
/// so that a query, and a walk over the points in that order, reads memory close together. Cells
/// go in strips a few columns wide, each strip row by row: what the points near one cell reach
/// is then near the next one too, however wide the grid.
class PointGrid {
 public:
  struct Point {
    double x, y;
    int index;
  };

  PointGrid() = default;
  /// The points `indices`, point i at position(i) (an Eigen::Vector2d), in cells no smaller than `cell`.
  template <class Position>
  PointGrid(std::span<const int> indices, Position&& position, double cell) {
    const std::size_t count = indices.size();
    if (count == 0) return;
    std::vector<Point> points;
    points.reserve(count);
    for (const int i : indices) {
      const Eigen::Vector2d p = position(i);
      points.push_back({p.x(), p.y(), i});
    }
    min_x_ = max_x_ = points[0].x, min_y_ = max_y_ = points[0].y;
    for (const Point& p : points) {
      min_x_ = std::min(min_x_, p.x), max_x_ = std::max(max_x_, p.x);
      min_y_ = std::min(min_y_, p.y), max_y_ = std::max(max_y_, p.y);
    }
    // Cells no smaller than the reach (a query visits at most 3×3 of them) and at most ~2 per
    // point, nor more than 2·count + 1 along a side (far-apart collinear points: a thin area).
    const double extent_x = max_x_ - min_x_, extent_y = max_y_ - min_y_, twice = 2.0 * static_cast<double>(count);
    const double area = std::max(extent_x, 1e-9) * std::max(extent_y, 1e-9);
    cell_ = std::max({cell, std::sqrt(area / twice), extent_x / twice, extent_y / twice, 1e-9});
    columns_ = static_cast<int>((max_x_ - min_x_) / cell_) + 1, rows_ = static_cast<int>((max_y_ - min_y_) / cell_) + 1;
    const int strips = (columns_ + strip_width - 1) / strip_width;
    first_.assign(static_cast<std::size_t>(strips) * strip_width * static_cast<std::size_t>(rows_) + 1, 0);
    std::vector<int> cell_of(count);
    for (std::size_t k = 0; k < count; ++k) {
      cell_of[k] = cell_index(column(points[k].x), row(points[k].y));
      ++first_[static_cast<std::size_t>(cell_of[k]) + 1];
    }
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    points_.resize(count);
    std::vector<int> next(first_.begin(), first_.end() - 1);
    for (std::size_t k = 0; k < count; ++k) points_[static_cast<std::size_t>(next[static_cast<std::size_t>(cell_of[k])]++)] = points[k];
  }

  /// Every point, cell after cell.
  std::span<const Point> points() const { return points_; }

  /// Calls visit(k) for the position k in points() of every point that may lie in [x0, x1] × [y0, y1].
  template <class Visit>
  void for_each_in_box(double x0, double x1, double y0, double y1, Visit&& visit) const {
    if (points_.empty() || x1 < min_x_ || x0 > max_x_ || y1 < min_y_ || y0 > max_y_) return;
    for (int r = row(y0); r <= row(y1); ++r)
      for (int c = column(x0); c <= column(x1); ++c) {
        const std::size_t cell = static_cast<std::size_t>(cell_index(c, r));
        for (int k = first_[cell]; k < first_[cell + 1]; ++k) visit(static_cast<std::size_t>(k));
      }
  }

 private:
  static constexpr int strip_width = 8;  ///< columns per strip
  int cell_index(int c, int r) const { return (c / strip_width * rows_ + r) * strip_width + c % strip_width; }
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - min_x_) / cell_)), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - min_y_) / cell_)), 0, rows_ - 1); }
  double min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0, cell_ = 1;
  int columns_ = 0, rows_ = 0;
  std::vector<int> first_;     ///< points of cell c at points_[first_[c], first_[c + 1])
  std::vector<Point> points_;
};

/// Each robot's actions as sensors, and a disc about its start that holds every region (max_range
/// plus the farthest action's displacement). Robots and their sensors (32 bytes each) are stored
/// in the place order of the robots' starts (cell after cell of `starts`, then the unbounded
/// ones): the robots near one target are then close together in memory, and the array stays below glibc's largest mmap threshold
/// (32 MiB) up to 10⁵ robots of 9 actions, where a larger one is mapped and faulted in afresh.
struct RobotRegions {
  struct Robot {
    int index;                 ///< the robot's index in the instance
    std::size_t first_action;  ///< its sensors at actions[first_action, first_action + action_count)
    int action_count;
    SensorKind sensor;
    bool framed;                ///< whether its terms depend on the frame (detail::needs_frame)
    detail::SensorFrame frame{0.0, SensingRegion{}};  ///< its sensing region's; the heading is each action's
  };
  struct ActionSensor {
    double x, y;  ///< the pose after the action
    double cos_heading, sin_heading;
  };

  RobotRegions(const Instance& instance, const std::vector<std::vector<Pose>>& poses) {
    const std::size_t N = poses.size();
    reach_radius.reserve(N);
    std::vector<int> bounded;
    for (std::size_t i = 0; i < N; ++i) {
      const SensingRegion region = sensing_region(instance, static_cast<int>(i));
      const Pose& start = instance.robots[i].pose;
      double farthest = 0.0;  // squared
      for (const Pose& pose : poses[i])
        farthest = std::max(farthest, (pose.x - start.x) * (pose.x - start.x) + (pose.y - start.y) * (pose.y - start.y));
      reach_radius.push_back((region.max_range + std::sqrt(farthest)) * (1.0 + 1e-12));
      if (std::isfinite(reach_radius.back()))
        largest_reach = std::max(largest_reach, reach_radius.back()), bounded.push_back(static_cast<int>(i));
      else
        unbounded.push_back(static_cast<int>(i));
    }
    starts = PointGrid(bounded, [&](int i) {
      const Pose& start = instance.robots[static_cast<std::size_t>(i)].pose;
      return Eigen::Vector2d(start.x, start.y);
    }, largest_reach);
    // Each robot's sensors go to its place; the robots are read in index order, as `poses` lies.
    std::vector<std::size_t> first(N + 1, 0);  // by place
    place.resize(N);
    int rank = 0;
    for (const PointGrid::Point& start : starts.points()) place[static_cast<std::size_t>(start.index)] = rank++;
    for (const int i : unbounded) place[static_cast<std::size_t>(i)] = rank++;
    for (std::size_t i = 0; i < N; ++i) first[static_cast<std::size_t>(place[i]) + 1] = poses[i].size();
    for (std::size_t k = 1; k <= N; ++k) first[k] += first[k - 1];
    actions.resize(first[N]);
    robots.resize(N);
    for (std::size_t i = 0; i < N; ++i) {
      const SensingRegion region = sensing_region(instance, static_cast<int>(i));
      const std::size_t at = first[static_cast<std::size_t>(place[i])];
      robots[static_cast<std::size_t>(place[i])] = {static_cast<int>(i), at, static_cast<int>(poses[i].size()), instance.robots[i].sensor,
                                                    detail::needs_frame(region, instance.sensor_noise), detail::SensorFrame(0.0, region)};
      for (std::size_t k = 0; k < poses[i].size(); ++k) {
        const detail::SensorFrame frame(poses[i][k].theta, region);
        actions[at + k] = {poses[i][k].x, poses[i][k].y, frame.cos_heading, frame.sin_heading};
      }
    }
  }

  std::span<const ActionSensor> sensors(const Robot& robot) const {
    return {actions.data() + robot.first_action, static_cast<std::size_t>(robot.action_count)};
  }
  /// The sensing frame of `robot` after the action of `sensor`.
  static detail::SensorFrame frame(const Robot& robot, const ActionSensor& sensor) {
    detail::SensorFrame frame = robot.frame;
    frame.cos_heading = sensor.cos_heading, frame.sin_heading = sensor.sin_heading;
    return frame;
  }

  /// Robot i, by its index in the instance.
  const Robot& robot(int i) const { return robots[static_cast<std::size_t>(place[static_cast<std::size_t>(i)])]; }

  std::vector<Robot> robots;           ///< in place order
  std::vector<int> place;              ///< of each robot: robot i is robots[place[i]]
  std::vector<ActionSensor> actions;   ///< robot after robot, in place order
  std::vector<double> reach_radius;    ///< inf without a range limit
  double largest_reach = 0.0;          ///< of the finite radii, 0 when none is
  PointGrid starts;                    ///< robots with a finite radius
  std::vector<int> unbounded;          ///< the others, increasing
};

/// The targets' means in the cell order of a grid of reach-sized cells: targets close together
/// come one after the other, and so do the robots that reach them, which then stay in cache.
std::vector<PointGrid::Point> targets_by_place(const Instance& instance, const RobotRegions& regions) {
  std::vector<int> all(instance.targets.size());
  std::iota(all.begin(), all.end(), 0);
  const PointGrid grid(all, [&](int j) { return instance.targets[static_cast<std::size_t>(j)].mean; }, regions.largest_reach);
  return {grid.points().begin(), grid.points().end()};
}

/// Reach lists gathered in place order (list t, of target order[t], at robots[first[t],
/// first[t + 1])), put into target order.
ReachLists in_target_order(std::size_t targets, std::span<const PointGrid::Point> order, std::span<const int> first,
                           std::span<const int> robots) {
  ReachLists reach;
  reach.first.assign(targets + 1, 0);
  for (std::size_t t = 0; t < order.size(); ++t) reach.first[static_cast<std::size_t>(order[t].index) + 1] = first[t + 1] - first[t];
  for (std::size_t j = 1; j <= targets; ++j) reach.first[j] += reach.first[j - 1];
  reach.robots.resize(robots.size());
  for (std::size_t t = 0; t < order.size(); ++t)
    std::copy(robots.begin() + first[t], robots.begin() + first[t + 1],
              reach.robots.begin() + reach.first[static_cast<std::size_t>(order[t].index)]);
  return reach;
}

/// R_j as in `reach_lists`. A robot is in reach when the test the information terms use
/// (`inside_region`) holds for one of its actions; the grid and the disc only skip the rest.
/// Targets go in place order (targets_by_place), each querying a grid of the robots' starts.
ReachLists reach_from_regions(const Instance& instance, const RobotRegions& regions) {
  const std::size_t N = instance.robots.size(), M = instance.targets.size();
  const double radius = regions.largest_reach;  // holds every finite reach disc
  const std::vector<PointGrid::Point> order = targets_by_place(instance, regions);
  std::vector<int> robots, first{0};  // the lists in place order
  robots.reserve(8 * std::max(N, M));
  for (const PointGrid::Point& target : order) {
    const auto test = [&](const RobotRegions::Robot& robot) {
      for (const RobotRegions::ActionSensor& sensor : regions.sensors(robot))
        if (detail::inside_region(RobotRegions::frame(robot, sensor), target.x - sensor.x, target.y - sensor.y)) {
          robots.push_back(robot.index);
          return;
        }
    };
    const std::size_t from = robots.size();
    regions.starts.for_each_in_box(target.x - radius, target.x + radius, target.y - radius, target.y + radius, [&](std::size_t k) {
      const PointGrid::Point& start = regions.starts.points()[k];  // robots[k] in place order
      if ((target.x - start.x) * (target.x - start.x) + (target.y - start.y) * (target.y - start.y) <= radius * radius) test(regions.robots[k]);
    });
    for (const int i : regions.unbounded) test(regions.robot(i));
    std::sort(robots.begin() + static_cast<std::ptrdiff_t>(from), robots.end());
    first.push_back(static_cast<int>(robots.size()));
  }
  return in_target_order(M, order, first, robots);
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
void score_target(const detail::SweepInput& input, const RobotRegions& regions, std::span<const int> reach,
                  const PointGrid::Point& target, int n, BlockEntries& out) {
  const Instance& instance = input.instance;
  const std::size_t R = reach.size(), before = out.quality.size();
  std::size_t stride = 0;
  const auto robot_of = [&](std::size_t m) -> const RobotRegions::Robot& { return regions.robot(reach[m]); };
  for (std::size_t m = 0; m < R; ++m) stride = std::max(stride, static_cast<std::size_t>(robot_of(m).action_count));
  out.terms.resize(R * stride);
  const auto actions_of = [&](std::size_t m) { return robot_of(m).action_count; };
  for (std::size_t m = 0; m < R; ++m) {
    const RobotRegions::Robot& robot = robot_of(m);
    const std::span<const RobotRegions::ActionSensor> sensors = regions.sensors(robot);
    for (std::size_t k = 0; k < sensors.size(); ++k) {
      const double dx = target.x - sensors[k].x, dy = target.y - sensors[k].y;
      out.terms[m * stride + k] =
          robot.framed ? detail::information_form(robot.sensor, instance.sensor_noise, RobotRegions::frame(robot, sensors[k]), dx, dy)
                       : detail::information_form(robot.sensor, instance.sensor_noise, dx, dy);
    }
  }
  const auto term = [&](std::size_t l, int action) -> const Information<>& { return out.terms[out.subset[l] * stride + static_cast<std::size_t>(action)]; };
  const Information<>& prior = input.priors[static_cast<std::size_t>(target.index)];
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
  return reach_from_regions(instance, RobotRegions(instance, input.poses));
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
  return build_from(instance, input, regions, reach_from_regions(instance, regions), options);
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
  // Targets go in place order, so that the robots a block reads stay in cache; each worker's
  // block of them gets its entries, which are then copied to their targets' places.
  const std::vector<PointGrid::Point> order = targets_by_place(instance, regions);
  constexpr std::size_t block = 512;  // targets per worker's block
  std::vector<BlockEntries> blocks((order.size() + block - 1) / block);
  const auto block_targets = [&](std::size_t b) {
    return std::span<const PointGrid::Point>(order).subspan(b * block, std::min(block, order.size() - b * block));
  };
  detail::parallel_for(blocks.size(), options.threads, 1, [&](std::size_t begin, std::size_t end) {
    detail::with_score(instance.metric, [&](auto score) {
      for (std::size_t b = begin; b < end; ++b)
        for (const PointGrid::Point& target : block_targets(b)) {
          const std::size_t j = static_cast<std::size_t>(target.index);
          const std::span<const int> robots(reach.robots.data() + reach.first[j], static_cast<std::size_t>(reach.first[j + 1] - reach.first[j]));
          if (input.full_rank)
            score_target<decltype(score), true>(input, regions, robots, target, n, blocks[b]);
          else
            score_target<decltype(score), false>(input, regions, robots, target, n, blocks[b]);
        }
    });
  });

  SparseQualityTable table;
  table.team_size = n, table.num_robots = N, table.num_targets = M;
  table.reach_begin = reach.first, table.reach = reach.robots;
  table.entry_begin.assign(static_cast<std::size_t>(M) + 1, 0);
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (std::size_t t = 0; t < block_targets(b).size(); ++t)
      table.entry_begin[static_cast<std::size_t>(block_targets(b)[t].index) + 1] = blocks[b].count[t];
  for (std::size_t j = 1; j < table.entry_begin.size(); ++j) table.entry_begin[j] += table.entry_begin[j - 1];
  const std::size_t entry_count = static_cast<std::size_t>(table.entry_begin.back()), width = static_cast<std::size_t>(n);
  table.entry_target.resize(entry_count), table.quality.resize(entry_count);
  table.members.resize(entry_count * width), table.best_actions.resize(entry_count * width);
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    BlockEntries& e = blocks[b];
    std::size_t from = 0;  // the block's first entry of target t
    for (std::size_t t = 0; t < block_targets(b).size(); ++t) {
      const int j = block_targets(b)[t].index;
      const std::size_t to = static_cast<std::size_t>(table.entry_begin[static_cast<std::size_t>(j)]), count = static_cast<std::size_t>(e.count[t]);
      std::fill_n(table.entry_target.begin() + static_cast<std::ptrdiff_t>(to), count, j);
      std::copy_n(e.quality.begin() + static_cast<std::ptrdiff_t>(from), count, table.quality.begin() + static_cast<std::ptrdiff_t>(to));
      std::copy_n(e.members.begin() + static_cast<std::ptrdiff_t>(from * width), count * width,
                  table.members.begin() + static_cast<std::ptrdiff_t>(to * width));
      std::copy_n(e.actions.begin() + static_cast<std::ptrdiff_t>(from * width), count * width,
                  table.best_actions.begin() + static_cast<std::ptrdiff_t>(to * width));
      from += count;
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
