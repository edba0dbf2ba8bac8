#include "mrtt/quality/sparse_quality_table.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

#include "binomial.hpp"
#include "huge_pages.hpp"
#include "kept_scratch.hpp"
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

  /// The points `indices`, point i at position(i) (an Eigen::Vector2d), in cells no smaller than
  /// `cell`, in this grid's buffers of the previous assign.
  template <class Position>
  void assign(std::span<const int> indices, Position&& position, double cell) {
    const std::size_t count = indices.size();
    points_.clear(), first_.clear();
    if (count == 0) return;
    const Eigen::Vector2d p0 = position(indices[0]);
    min_x_ = max_x_ = p0.x(), min_y_ = max_y_ = p0.y();
    for (const int i : indices) {
      const Eigen::Vector2d p = position(i);
      min_x_ = std::min(min_x_, p.x()), max_x_ = std::max(max_x_, p.x());
      min_y_ = std::min(min_y_, p.y()), max_y_ = std::max(max_y_, p.y());
    }
    // Cells no smaller than the reach (a query visits at most 3×3 of them) and at most ~2 per
    // point, nor more than 2·count + 1 along a side (far-apart collinear points: a thin area).
    const double extent_x = max_x_ - min_x_, extent_y = max_y_ - min_y_, twice = 2.0 * static_cast<double>(count);
    const double area = std::max(extent_x, 1e-9) * std::max(extent_y, 1e-9);
    cell_ = std::max({cell, std::sqrt(area / twice), extent_x / twice, extent_y / twice, 1e-9});
    columns_ = static_cast<int>((max_x_ - min_x_) / cell_) + 1, rows_ = static_cast<int>((max_y_ - min_y_) / cell_) + 1;
    const int strips = (columns_ + strip_width - 1) / strip_width;
    first_.assign(static_cast<std::size_t>(strips) * strip_width * static_cast<std::size_t>(rows_) + 1, 0);
    cell_of_.resize(count);
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector2d p = position(indices[k]);
      cell_of_[k] = cell_index(column(p.x()), row(p.y()));
      ++first_[static_cast<std::size_t>(cell_of_[k]) + 1];
    }
    for (std::size_t c = 1; c < first_.size(); ++c) first_[c] += first_[c - 1];
    points_.resize(count);
    // first_[c] advances over cell c as its points are placed, ending at cell c + 1's first.
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector2d p = position(indices[k]);
      points_[static_cast<std::size_t>(first_[static_cast<std::size_t>(cell_of_[k])]++)] = {p.x(), p.y(), indices[k]};
    }
    std::copy_backward(first_.begin(), first_.end() - 2, first_.end() - 1);
    first_[0] = 0;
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

  std::size_t capacity_bytes() const {
    return first_.capacity() * sizeof(int) + cell_of_.capacity() * sizeof(int) + points_.capacity() * sizeof(Point);
  }

 private:
  static constexpr int strip_width = 8;  ///< columns per strip
  int cell_index(int c, int r) const { return (c / strip_width * rows_ + r) * strip_width + c % strip_width; }
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - min_x_) / cell_)), 0, columns_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - min_y_) / cell_)), 0, rows_ - 1); }
  double min_x_ = 0, max_x_ = 0, min_y_ = 0, max_y_ = 0, cell_ = 1;
  int columns_ = 0, rows_ = 0;
  std::vector<int> first_;     ///< points of cell c at points_[first_[c], first_[c + 1])
  std::vector<int> cell_of_;   ///< scratch: the cell of each point
  std::vector<Point> points_;
};

/// cos and sin of the last few distinct angles one robot's actions turned to: a robot's actions
/// share their headings (the paper's 9 actions move along 1 and end in 3), so most come from
/// here. Angles match by their bits (sin(-0.0) is -0.0), so values are those of std::cos, std::sin.
class CosSinMemo {
 public:
  void clear() { size_ = 0; }
  std::pair<double, double> operator()(double angle) {
    const auto bits = std::bit_cast<std::uint64_t>(angle);
    for (int k = 0; k < size_; ++k)
      if (bits_[k] == bits) return {cos_[k], sin_[k]};
    const int k = size_ < capacity ? size_++ : static_cast<int>(next_++ % capacity);
    bits_[k] = bits, cos_[k] = std::cos(angle), sin_[k] = std::sin(angle);
    return {cos_[k], sin_[k]};
  }

 private:
  static constexpr int capacity = 8;
  std::uint64_t bits_[capacity]{};
  double cos_[capacity]{}, sin_[capacity]{};
  int size_ = 0;
  unsigned next_ = 0;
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

  /// The regions of `instance`'s robots, in the buffers of the previous assign.
  void assign(const Instance& instance) {
    const std::size_t N = instance.robots.size();
    region_.resize(N), reach_radius.resize(N);
    bounded_.clear(), unbounded.clear();
    // The grid's cells only need to be about the reach: a bound from the speeds will do before
    // the poses are known (the queries use the radii from the poses).
    double cell = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      region_[i] = sensing_region(instance, static_cast<int>(i));
      if (!std::isfinite(region_[i].max_range)) {
        unbounded.push_back(static_cast<int>(i));
        continue;
      }
      bounded_.push_back(static_cast<int>(i));
      double fastest = 0.0;
      for (const Action& action : robot_actions(instance, static_cast<int>(i))) fastest = std::max(fastest, std::abs(action.v * instance.dt));
      cell = std::max(cell, region_[i].max_range + fastest);
    }
    starts.assign(bounded_, [&](int i) {
      const Pose& start = instance.robots[static_cast<std::size_t>(i)].pose;
      return Eigen::Vector2d(start.x, start.y);
    }, cell);
    // Each robot's sensors go to its place; the robots are read in index order, as the instance lies.
    first_.assign(N + 1, 0);  // by place
    place.resize(N);
    int rank = 0;
    for (const PointGrid::Point& start : starts.points()) place[static_cast<std::size_t>(start.index)] = rank++;
    for (const int i : unbounded) place[static_cast<std::size_t>(i)] = rank++;
    for (std::size_t i = 0; i < N; ++i) first_[static_cast<std::size_t>(place[i]) + 1] = robot_actions(instance, static_cast<int>(i)).size();
    for (std::size_t k = 1; k <= N; ++k) first_[k] += first_[k - 1];
    detail::resize_for_overwrite(actions, first_[N]);
    detail::resize_for_overwrite(robots, N);
    largest_reach = 0.0;
    CosSinMemo cos_sin;
    for (std::size_t i = 0; i < N; ++i) {
      const SensingRegion& region = region_[i];
      const RobotSpec& spec = instance.robots[i];
      const std::size_t at = first_[static_cast<std::size_t>(place[i])];
      const std::span<const Action> moves = robot_actions(instance, static_cast<int>(i));
      robots[static_cast<std::size_t>(place[i])] = {static_cast<int>(i), at, static_cast<int>(moves.size()), spec.sensor,
                                                    detail::needs_frame(region, instance.sensor_noise), detail::SensorFrame(0.0, region)};
      cos_sin.clear();
      double farthest = 0.0;  // squared
      for (std::size_t k = 0; k < moves.size(); ++k) {
        const auto [cos_step, sin_step] = cos_sin(step_heading(spec.pose, moves[k], instance.dt, instance.unicycle));
        const Pose pose = step_unicycle(spec.pose, moves[k], instance.dt, cos_step, sin_step);
        const auto [cos_heading, sin_heading] = cos_sin(pose.theta);  // as detail::SensorFrame(pose.theta, region)
        actions[at + k] = {pose.x, pose.y, cos_heading, sin_heading};
        farthest = std::max(farthest, (pose.x - spec.pose.x) * (pose.x - spec.pose.x) + (pose.y - spec.pose.y) * (pose.y - spec.pose.y));
      }
      reach_radius[i] = (region.max_range + std::sqrt(farthest)) * (1.0 + 1e-12);
      if (std::isfinite(reach_radius[i])) largest_reach = std::max(largest_reach, reach_radius[i]);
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

  std::size_t capacity_bytes() const {
    return robots.capacity() * sizeof(Robot) + actions.capacity() * sizeof(ActionSensor) + starts.capacity_bytes() +
           (place.capacity() + unbounded.capacity() + bounded_.capacity()) * sizeof(int) +
           (reach_radius.capacity() + first_.capacity()) * sizeof(double) + region_.capacity() * sizeof(SensingRegion);
  }

  std::vector<Robot> robots;           ///< in place order
  std::vector<int> place;              ///< of each robot: robot i is robots[place[i]]
  std::vector<ActionSensor> actions;   ///< robot after robot, in place order
  std::vector<double> reach_radius;    ///< inf without a range limit
  double largest_reach = 0.0;          ///< of the finite radii, 0 when none is
  PointGrid starts;                    ///< robots with a finite radius
  std::vector<int> unbounded;          ///< the others, increasing

 private:
  std::vector<SensingRegion> region_;  ///< scratch, by index
  std::vector<int> bounded_;
  std::vector<std::size_t> first_;
};

/// What a build needs besides the table, kept per thread (`thread_scratch`) so that a repeated
/// build allocates, and faults in, nothing new.
struct BuildScratch {
  RobotRegions regions;
  std::vector<int> targets;           ///< 0, 1, ..., M − 1
  PointGrid target_places;            ///< the targets in place order (targets_by_place)
  std::vector<int> lists, list_first;  ///< reach lists in place order
  std::vector<std::size_t> first_slot;  ///< of each target: its entries are written from there (an upper bound)
  ReachLists reach;                     ///< of a build from the instance alone

  /// Keeps its buffers below detail::kept_scratch_bytes between builds: what is above is given back.
  void trim() {
    const std::size_t bytes = regions.capacity_bytes() + target_places.capacity_bytes() +
                              (targets.capacity() + lists.capacity() + list_first.capacity()) * sizeof(int) +
                              first_slot.capacity() * sizeof(std::size_t) +
                              (reach.first.capacity() + reach.robots.capacity()) * sizeof(int);
    if (bytes > detail::kept_scratch_bytes) *this = BuildScratch{};
  }
};

[[gnu::noinline]] BuildScratch& thread_scratch() {  // inlined, its callers would look the thread's address up per use
  thread_local BuildScratch scratch;
  return scratch;
}

/// The targets' means in the cell order of a grid of reach-sized cells: targets close together
/// come one after the other, and so do the robots that reach them, which then stay in cache.
std::span<const PointGrid::Point> targets_by_place(const Instance& instance, BuildScratch& scratch) {
  scratch.targets.resize(instance.targets.size());
  std::iota(scratch.targets.begin(), scratch.targets.end(), 0);
  scratch.target_places.assign(scratch.targets, [&](int j) { return instance.targets[static_cast<std::size_t>(j)].mean; },
                               scratch.regions.largest_reach);
  return scratch.target_places.points();
}

/// R_j as in `reach_lists`, into `reach`. A robot is in reach when the test the information terms
/// use (`inside_region`) holds for one of its actions; the grid and the disc only skip the rest.
/// Targets go in place order (targets_by_place), each querying a grid of the robots' starts; the
/// lists, gathered in that order, are then put into target order.
void reach_from_regions(const Instance& instance, BuildScratch& scratch, ReachLists& reach) {
  const RobotRegions& regions = scratch.regions;
  const std::size_t M = instance.targets.size();
  const double radius = regions.largest_reach;  // holds every finite reach disc
  const std::span<const PointGrid::Point> order = targets_by_place(instance, scratch);
  std::vector<int>& robots = scratch.lists;
  robots.clear(), scratch.list_first.assign(1, 0);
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
    scratch.list_first.push_back(static_cast<int>(robots.size()));
  }
  const std::vector<int>& first = scratch.list_first;
  reach.first.assign(M + 1, 0);
  for (std::size_t t = 0; t < order.size(); ++t) reach.first[static_cast<std::size_t>(order[t].index) + 1] = first[t + 1] - first[t];
  for (std::size_t j = 1; j <= M; ++j) reach.first[j] += reach.first[j - 1];
  reach.robots.resize(robots.size());
  for (std::size_t t = 0; t < order.size(); ++t)
    std::copy(robots.begin() + first[t], robots.begin() + first[t + 1],
              reach.robots.begin() + reach.first[static_cast<std::size_t>(order[t].index)]);
}

/// One worker's scratch space for scoring a target, kept per thread.
struct TargetScratch {
  std::vector<Information<>> terms, level;  ///< terms of reach member m, action a at m·A_max + a
  std::vector<std::size_t> subset;
  std::vector<int> choice, best;

  /// As BuildScratch::trim: terms grow with |R_j| · A_max (32 B each) of the largest target seen.
  void trim() {
    const std::size_t bytes = (terms.capacity() + level.capacity()) * sizeof(Information<>) + subset.capacity() * sizeof(std::size_t) +
                              (choice.capacity() + best.capacity()) * sizeof(int);
    if (bytes > detail::kept_scratch_bytes) *this = TargetScratch{};
  }
};

/// Where a target's entries go: from slot `first` of the table's quality, members and best_actions.
struct EntryWriter {
  SparseQualityTable& table;
  std::size_t first;
};

/// Every non-empty T ⊆ R_j with |T| ≤ n, its first best joint action and w(T, j), with the dense
/// kernel's arithmetic: partial sums prior + terms in robot order, candidates compared by cross
/// multiplication, strictly, in lexicographic joint-action order. The entries with w > 0 are
/// written from `out.first` on; returns their count.
template <class Score, bool full_rank>
int score_target(const Instance& instance, const RobotRegions& regions, std::span<const int> reach, const PointGrid::Point& target,
                 int n, TargetScratch& ws, EntryWriter out) {
  const std::size_t R = reach.size(), width = static_cast<std::size_t>(n);
  std::size_t stride = 0, written = 0;
  const auto robot_of = [&](std::size_t m) -> const RobotRegions::Robot& { return regions.robot(reach[m]); };
  for (std::size_t m = 0; m < R; ++m) stride = std::max(stride, static_cast<std::size_t>(robot_of(m).action_count));
  ws.terms.resize(R * stride);
  const auto actions_of = [&](std::size_t m) { return robot_of(m).action_count; };
  for (std::size_t m = 0; m < R; ++m) {
    const RobotRegions::Robot& robot = robot_of(m);
    const std::span<const RobotRegions::ActionSensor> sensors = regions.sensors(robot);
    for (std::size_t k = 0; k < sensors.size(); ++k) {
      const double dx = target.x - sensors[k].x, dy = target.y - sensors[k].y;
      ws.terms[m * stride + k] =
          robot.framed ? detail::information_form(robot.sensor, instance.sensor_noise, RobotRegions::frame(robot, sensors[k]), dx, dy)
                       : detail::information_form(robot.sensor, instance.sensor_noise, dx, dy);
    }
  }
  const auto term = [&](std::size_t l, int action) -> const Information<>& { return ws.terms[ws.subset[l] * stride + static_cast<std::size_t>(action)]; };
  const Information<> prior = detail::prior_information(instance.targets[static_cast<std::size_t>(target.index)]);
  const double prior_metric = Score::posterior_metric(detail::score_of<Score>(prior));
  for (std::size_t k = 1; k <= std::min(width, R); ++k) {
    ws.subset.resize(k);
    for (std::size_t l = 0; l < k; ++l) ws.subset[l] = l;
    while (true) {
      ws.choice.assign(k, 0), ws.best.assign(k, 0), ws.level.assign(k, prior);
      for (std::size_t l = 0; l + 1 < k; ++l) ws.level[l + 1] = detail::add_information<full_rank>(ws.level[l], term(l, 0));
      double best_numerator = std::numeric_limits<double>::infinity(), best_denominator = 1.0;
      const Information<>* last_terms = ws.terms.data() + ws.subset[k - 1] * stride;
      const int last_count = actions_of(ws.subset[k - 1]);
      while (true) {  // the last member's actions innermost, on its partial sum: lexicographic order
        const Information<>& base = ws.level[k - 1];
        for (int action = 0; action < last_count; ++action) {
          const Information<> y = detail::add_information<full_rank>(base, last_terms[action]);
          const double numerator = Score::numerator(y.a, y.b, y.c, y.d), denominator = Score::denominator(y.a, y.b, y.c, y.d);
          if (numerator * best_denominator < best_numerator * denominator) {
            best_numerator = numerator, best_denominator = denominator;
            std::copy(ws.choice.begin(), ws.choice.end() - 1, ws.best.begin());
            ws.best[k - 1] = action;
          }
        }
        std::size_t l = k - 1;  // advance the odometer over the other members
        while (l > 0 && ++ws.choice[l - 1] == actions_of(ws.subset[l - 1])) ws.choice[--l] = 0;
        if (l == 0) break;
        for (std::size_t m = l - 1; m + 1 < k; ++m) ws.level[m + 1] = detail::add_information<full_rank>(ws.level[m], term(m, ws.choice[m]));
      }
      const double quality = std::max(0.0, prior_metric - Score::posterior_metric(best_numerator / best_denominator));
      if (quality > 0.0) {
        const std::size_t slot = out.first + written++;
        for (std::size_t l = 0; l < width; ++l) {
          out.table.members[slot * width + l] = l < k ? reach[ws.subset[l]] : -1;
          out.table.best_actions[slot * width + l] = l < k ? ws.best[l] : -1;
        }
        out.table.quality[slot] = quality;
      }
      std::size_t l = k;  // next subset in lexicographic order
      while (l > 0 && ws.subset[l - 1] == R - k + (l - 1)) --l;
      if (l == 0) break;
      ++ws.subset[l - 1];
      for (std::size_t m = l; m < k; ++m) ws.subset[m] = ws.subset[m - 1] + 1;
    }
  }
  return static_cast<int>(written);
}

/// Σ_{k ≤ n} C(size, k): the entries a target of `size` robots in reach can have.
std::size_t subsets_up_to(int size, int n) {
  std::size_t count = 0;
  for (int k = 1; k <= n; ++k) count += detail::binomial<std::size_t>(size, k);
  return count;
}

void build_from(const Instance& instance, BuildScratch& scratch, const ReachLists& reach, SparseQualityTable& table,
                const QualityTableOptions& options);

}  // namespace

void validate(const ReachLists& reach, const Instance& instance) {
  const std::size_t M = instance.targets.size(), N = instance.robots.size();
  const std::vector<int>& first = reach.first;
  if (first.size() != M + 1)
    throw InvalidInput("reach.first", std::to_string(first.size()) + " list bounds; the instance's " + std::to_string(M) +
                                          " targets need " + std::to_string(M + 1));
  if (first[0] != 0) throw InvalidInput("reach.first[0]", std::to_string(first[0]) + " instead of 0");
  for (std::size_t j = 1; j <= M; ++j)
    if (first[j] < first[j - 1])
      throw InvalidInput("reach.first[" + std::to_string(j) + "]",
                         std::to_string(first[j]) + " is below the bound before it, " + std::to_string(first[j - 1]));
  if (static_cast<std::size_t>(first[M]) != reach.robots.size())
    throw InvalidInput("reach.first[" + std::to_string(M) + "]", std::to_string(first[M]) + " but reach.robots holds " +
                                                                     std::to_string(reach.robots.size()) + " robots");
  for (std::size_t j = 0; j < M; ++j)
    for (std::size_t k = static_cast<std::size_t>(first[j]); k < static_cast<std::size_t>(first[j + 1]); ++k) {
      const int robot = reach.robots[k];
      const std::string where = "reach.robots[" + std::to_string(k) + "]";
      if (robot < 0 || static_cast<std::size_t>(robot) >= N)
        throw InvalidInput(where, "robot " + std::to_string(robot) + " of target " + std::to_string(j) + " is not one of the instance's " +
                                      std::to_string(N) + " robots");
      if (k > static_cast<std::size_t>(first[j]) && robot <= reach.robots[k - 1])
        throw InvalidInput(where, "robot " + std::to_string(robot) + " of target " + std::to_string(j) + " follows robot " +
                                      std::to_string(reach.robots[k - 1]) + ": each target's robots must be increasing");
    }
}

void reach_lists(const Instance& instance, ReachLists& reach) {
  BuildScratch& scratch = thread_scratch();
  const detail::TrimOnExit trim(scratch);
  scratch.regions.assign(instance);
  reach_from_regions(instance, scratch, reach);
}

ReachLists reach_lists(const Instance& instance) {
  ReachLists reach;
  reach_lists(instance, reach);
  return reach;
}

double sparse_entry_count(const ReachLists& reach, int team_size) {
  double count = 0.0;
  for (std::size_t j = 0; j + 1 < reach.first.size(); ++j)
    for (int k = 1; k <= team_size; ++k) count += detail::binomial<double>(reach.first[j + 1] - reach.first[j], k);
  return count;
}

SparseQualityTable build_sparse_quality_table(const Instance& instance, const QualityTableOptions& options) {
  SparseQualityTable table;
  build_sparse_quality_table(instance, table, options);
  return table;
}

void build_sparse_quality_table(const Instance& instance, SparseQualityTable& table, const QualityTableOptions& options) {
  validate(instance);
  BuildScratch& scratch = thread_scratch();
  const detail::TrimOnExit trim(scratch);
  scratch.regions.assign(instance);
  reach_from_regions(instance, scratch, scratch.reach);
  build_from(instance, scratch, scratch.reach, table, options);
}

SparseQualityTable build_sparse_quality_table(const Instance& instance, const ReachLists& reach,
                                              const QualityTableOptions& options) {
  SparseQualityTable table;
  build_sparse_quality_table(instance, reach, table, options);
  return table;
}

void build_sparse_quality_table(const Instance& instance, const ReachLists& reach, SparseQualityTable& table,
                                const QualityTableOptions& options) {
  validate(reach, instance);
  BuildScratch& scratch = thread_scratch();
  const detail::TrimOnExit trim(scratch);
  scratch.regions.assign(instance);
  build_from(instance, scratch, reach, table, options);
}

namespace {

void build_from(const Instance& instance, BuildScratch& scratch, const ReachLists& reach, SparseQualityTable& table,
                const QualityTableOptions& options) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size()), n = instance.team_size;
  const double entries = sparse_entry_count(reach, n);
  if (entries > std::numeric_limits<int>::max())  // entries are indexed by int, as teams are (count_teams)
    throw InvalidInput("team_size", "the sparse quality table for " + std::to_string(N) + " robots in teams of " +
                                        std::to_string(n) + " has too many entries to index");
  const double bytes = entries * (static_cast<double>(n) * 2 * sizeof(int) + sizeof(double) + sizeof(int));
  check_memory_limit(bytes, options.max_bytes,
                     "the sparse quality table for " + std::to_string(N) + " robots in teams of " + std::to_string(n) +
                         " and " + std::to_string(M) + " targets");
  // Each target's entries are written at its first slot, the count of the entries its
  // predecessors can have, and then moved down over the slots of entries with w = 0.
  const std::size_t width = static_cast<std::size_t>(n);
  std::vector<std::size_t>& first_slot = scratch.first_slot;
  first_slot.assign(static_cast<std::size_t>(M) + 1, 0);
  for (std::size_t j = 0; j < static_cast<std::size_t>(M); ++j)
    first_slot[j + 1] = first_slot[j] + subsets_up_to(reach.first[j + 1] - reach.first[j], n);
  const std::size_t slots = first_slot.back();
  table.team_size = n, table.num_robots = N, table.num_targets = M;
  table.reach_begin.assign(reach.first.begin(), reach.first.end()), table.reach.assign(reach.robots.begin(), reach.robots.end());
  table.entry_begin.assign(static_cast<std::size_t>(M) + 1, 0);
  detail::resize_for_overwrite(table.quality, slots), detail::resize_for_overwrite(table.members, slots * width);
  detail::resize_for_overwrite(table.best_actions, slots * width);
  // Targets go in place order, so that the robots a block of them reads stay in cache; each
  // target's count goes to entry_begin[j + 1] until the entries are moved.
  const std::span<const PointGrid::Point> order = targets_by_place(instance, scratch);
  const bool full_rank = std::any_of(instance.robots.begin(), instance.robots.end(),
                                     [](const RobotSpec& robot) { return robot.sensor == SensorKind::range_bearing; });
  constexpr std::size_t block = 512;  // targets per worker's chunk
  detail::parallel_for(order.size(), options.threads, block, [&](std::size_t begin, std::size_t end) {
    thread_local TargetScratch ws;
    const detail::TrimOnExit trim(ws);  // after each chunk: a worker's threads outlive the build
    detail::with_score(instance.metric, [&](auto score) {
      for (const PointGrid::Point& target : order.subspan(begin, end - begin)) {
        const std::size_t j = static_cast<std::size_t>(target.index);
        const std::span<const int> robots(reach.robots.data() + reach.first[j], static_cast<std::size_t>(reach.first[j + 1] - reach.first[j]));
        const EntryWriter out{table, first_slot[j]};
        table.entry_begin[j + 1] = full_rank ? score_target<decltype(score), true>(instance, scratch.regions, robots, target, n, ws, out)
                                             : score_target<decltype(score), false>(instance, scratch.regions, robots, target, n, ws, out);
      }
    });
  });
  std::size_t to = 0;
  for (std::size_t j = 0; j < static_cast<std::size_t>(M); ++j) {
    const std::size_t from = first_slot[j], count = static_cast<std::size_t>(table.entry_begin[j + 1]);
    table.entry_begin[j] = static_cast<int>(to);
    if (from != to) {
      std::copy_n(table.quality.begin() + static_cast<std::ptrdiff_t>(from), count, table.quality.begin() + static_cast<std::ptrdiff_t>(to));
      std::copy_n(table.members.begin() + static_cast<std::ptrdiff_t>(from * width), count * width,
                  table.members.begin() + static_cast<std::ptrdiff_t>(to * width));
      std::copy_n(table.best_actions.begin() + static_cast<std::ptrdiff_t>(from * width), count * width,
                  table.best_actions.begin() + static_cast<std::ptrdiff_t>(to * width));
    }
    to += count;
  }
  table.entry_begin[static_cast<std::size_t>(M)] = static_cast<int>(to);
  table.quality.resize(to), table.members.resize(to * width), table.best_actions.resize(to * width);
  detail::resize_for_overwrite(table.entry_target, to);
  for (int j = 0; j < M; ++j)
    std::fill(table.entry_target.begin() + table.entry_begin[static_cast<std::size_t>(j)],
              table.entry_target.begin() + table.entry_begin[static_cast<std::size_t>(j) + 1], j);
}

}  // namespace

bool has_finite_reach(const Instance& instance) {
  for (int i = 0; i < static_cast<int>(instance.robots.size()); ++i)
    if (!std::isfinite(sensing_region(instance, i).max_range)) return false;
  return true;
}

}  // namespace mrtt
