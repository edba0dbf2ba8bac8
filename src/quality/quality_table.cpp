#include "mrtt/quality/quality_table.hpp"

#include <unistd.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "parallel.hpp"

namespace mrtt {

namespace {

/// Symmetric 2×2 information matrix [[a, b], [b, c]].
struct Information {
  double a, b, c;
};

// Each metric of P⁺ = Y⁻¹ written as a score of the information Y that is smaller for a
// better team and avoids logarithms in the inner loop; `posterior_metric` maps it back to f(P⁺).
struct TraceScore {
  static double score(double a, double b, double c) { return (a + c) / (a * c - b * b); }
  static double posterior_metric(double score) { return score; }
};
struct LogdetScore {
  static double score(double a, double b, double c) { return -(a * c - b * b); }
  static double posterior_metric(double score) { return -std::log(-score); }
};
struct MaxEigenvalueScore {  // λmax(Y⁻¹) = 1 / λmin(Y) = λmax(Y) / det(Y)
  static double score(double a, double b, double c) {
    return (0.5 * (a + c) + std::sqrt(0.25 * (a - c) * (a - c) + b * b)) / (a * c - b * b);
  }
  static double posterior_metric(double score) { return score; }
};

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
           static_cast<std::size_t>(target - first_target) * static_cast<std::size_t>(action_count[static_cast<std::size_t>(robot)]);
  }
};

/// Terms for targets [first_target, first_target + target_count), reusing the buffers of `terms`
/// across blocks (a fresh allocation per block would cost a page fault and a memset per page).
void compute_information_terms(const Instance& instance, const std::vector<std::vector<Pose>>& poses,
                               int first_target, int target_count, int threads, InformationTerms& terms) {
  terms.first_target = first_target;
  terms.robot_base.clear();
  terms.action_count.clear();
  std::size_t total = 0;
  for (const auto& robot_poses : poses) {
    terms.robot_base.push_back(total);
    terms.action_count.push_back(static_cast<int>(robot_poses.size()));
    total += robot_poses.size() * static_cast<std::size_t>(target_count);
  }
  terms.a.resize(total);
  terms.b.resize(total);
  terms.c.resize(total);
  detail::parallel_for(poses.size(), threads, 8, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const SensorKind sensor = instance.robots[i].sensor;
      for (int j = first_target; j < first_target + target_count; ++j) {
        const Eigen::Vector2d& mean = instance.targets[static_cast<std::size_t>(j)].mean;
        const std::size_t base = terms.offset(static_cast<int>(i), j);
        for (std::size_t k = 0; k < poses[i].size(); ++k) {
          const Eigen::Matrix2d I = measurement_information(sensor, instance.sensor_noise, poses[i][k], mean);
          terms.a[base + k] = I(0, 0);
          terms.b[base + k] = I(0, 1);
          terms.c[base + k] = I(1, 1);
        }
      }
    }
  });
}

/// Per-thread scratch space for the joint-action search, allocated once per chunk of teams.
struct SearchWorkspace {
  explicit SearchWorkspace(int team_size)
      : choice(static_cast<std::size_t>(team_size)),
        best(static_cast<std::size_t>(team_size)),
        partial(static_cast<std::size_t>(team_size)),
        offset(static_cast<std::size_t>(team_size)),
        count(static_cast<std::size_t>(team_size)) {}
  std::vector<int> choice, best;
  std::vector<Information> partial;  ///< partial[k]: prior plus the terms of members 0..k-1
  std::vector<std::size_t> offset;
  std::vector<int> count;
};

/// Best joint action of `team` for `target` by enumerating the actions of members 0..n-2 as an
/// odometer and scanning the last member's actions in a flat loop. Strict comparison keeps the
/// lexicographically first optimum. Returns the best score; writes the actions to ws.best.
template <class Score>
double search_joint_action(const InformationTerms& terms, std::span<const int> team, int target,
                           const Information& prior, SearchWorkspace& ws) {
  const std::size_t n = team.size();
  const std::size_t last = n - 1;
  for (std::size_t k = 0; k < n; ++k) {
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

  double best = std::numeric_limits<double>::infinity();
  const double* ta = terms.a.data();
  const double* tb = terms.b.data();
  const double* tc = terms.c.data();
  while (true) {
    const Information base = ws.partial[last];
    const std::size_t off = ws.offset[last];
    int best_last = -1;
    for (int k = 0; k < ws.count[last]; ++k) {
      const double s = Score::score(base.a + ta[off + k], base.b + tb[off + k], base.c + tc[off + k]);
      if (s < best) {
        best = s;
        best_last = k;
      }
    }
    if (best_last >= 0) {
      std::copy(ws.choice.begin(), ws.choice.begin() + static_cast<std::ptrdiff_t>(last), ws.best.begin());
      ws.best[last] = best_last;
    }
    std::ptrdiff_t level = static_cast<std::ptrdiff_t>(last) - 1;  // advance the odometer
    while (level >= 0 && ++ws.choice[static_cast<std::size_t>(level)] == ws.count[static_cast<std::size_t>(level)])
      ws.choice[static_cast<std::size_t>(level--)] = 0;
    if (level < 0) return best;
    for (std::size_t k = static_cast<std::size_t>(level); k < last; ++k) add_member(k);
  }
}

/// Teams as increasing robot indices in lexicographic order.
std::vector<int> enumerate_teams(int robots, int team_size) {
  std::vector<int> members;
  members.reserve(static_cast<std::size_t>(count_teams(robots, team_size)) * static_cast<std::size_t>(team_size));
  std::vector<int> team(static_cast<std::size_t>(team_size));
  for (int k = 0; k < team_size; ++k) team[static_cast<std::size_t>(k)] = k;
  while (true) {
    members.insert(members.end(), team.begin(), team.end());
    int k = team_size - 1;
    while (k >= 0 && team[static_cast<std::size_t>(k)] == robots - team_size + k) --k;
    if (k < 0) return members;
    ++team[static_cast<std::size_t>(k)];
    for (int l = k + 1; l < team_size; ++l) team[static_cast<std::size_t>(l)] = team[static_cast<std::size_t>(l - 1)] + 1;
  }
}

/// Targets per block of information terms: about 4 MiB of terms at a time, so they stay in cache.
int targets_per_block(const std::vector<std::vector<Pose>>& poses, int num_targets) {
  std::size_t actions = 0;
  for (const auto& robot_poses : poses) actions += robot_poses.size();
  const std::size_t per_target = std::max<std::size_t>(1, actions * 3 * sizeof(double));
  return static_cast<int>(std::clamp<std::size_t>((std::size_t{4} << 20) / per_target, 1,
                                                   static_cast<std::size_t>(std::max(num_targets, 1))));
}

template <class Score>
void fill_table(const Instance& instance, const std::vector<Information>& priors, QualityTable& table, int threads) {
  const int M = table.num_targets;
  std::vector<double> prior_metric(static_cast<std::size_t>(M));
  for (int j = 0; j < M; ++j) {
    const Information& p = priors[static_cast<std::size_t>(j)];
    prior_metric[static_cast<std::size_t>(j)] = Score::posterior_metric(Score::score(p.a, p.b, p.c));
  }
  std::vector<std::vector<Pose>> poses(instance.robots.size());  // after each action
  for (std::size_t i = 0; i < poses.size(); ++i)
    for (std::size_t k = 0; k < robot_actions(instance, static_cast<int>(i)).size(); ++k)
      poses[i].push_back(pose_after_action(instance, static_cast<int>(i), static_cast<int>(k)));

  const int block = targets_per_block(poses, M);
  InformationTerms terms;
  for (int first = 0; first < M; first += block) {
    const int last = std::min(M, first + block);
    compute_information_terms(instance, poses, first, last - first, threads, terms);
    detail::parallel_for(static_cast<std::size_t>(table.num_teams()), threads, 64, [&](std::size_t begin, std::size_t end) {
      SearchWorkspace ws(table.team_size);
      for (std::size_t t = begin; t < end; ++t) {
        const std::span<const int> team = table.team(static_cast<int>(t));
        for (int j = first; j < last; ++j) {
          const double best = search_joint_action<Score>(terms, team, j, priors[static_cast<std::size_t>(j)], ws);
          const std::size_t cell = t * static_cast<std::size_t>(M) + static_cast<std::size_t>(j);
          // Information only shrinks the covariance: a negative value can only be rounding.
          table.quality[cell] = std::max(0.0, prior_metric[static_cast<std::size_t>(j)] - Score::posterior_metric(best));
          std::copy(ws.best.begin(), ws.best.end(),
                    table.best_actions.begin() + static_cast<std::ptrdiff_t>(cell * ws.best.size()));
        }
      }
    });
  }
}

/// C(n, k) in floating point, so that huge counts can be reported instead of overflowing.
long double binomial(int n, int k) {
  if (k < 0 || n < 0 || k > n) return 0;
  long double count = 1;
  for (int i = 1; i <= k; ++i) count = count * (n - k + i) / i;  // each partial product is C(n-k+i, i)
  return count;
}

std::size_t default_max_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return std::size_t{8} << 30;
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page_size) / 2;
}

std::string gibibytes(std::size_t bytes) {
  return std::to_string(static_cast<double>(bytes) / static_cast<double>(std::size_t{1} << 30)) + " GiB";
}

}  // namespace

int count_teams(int robots, int team_size) {
  const long double count = binomial(robots, team_size);
  if (count > std::numeric_limits<int>::max())
    throw InvalidInput("team_size", "C(" + std::to_string(robots) + ", " + std::to_string(team_size) +
                                        ") teams are too many to enumerate");
  return static_cast<int>(std::llround(count));
}

std::size_t quality_table_bytes(int robots, int targets, int team_size) {
  const long double teams = binomial(robots, team_size);
  const long double bytes =
      teams * team_size * sizeof(int) + teams * targets * (sizeof(double) + team_size * sizeof(int));
  constexpr auto most = std::numeric_limits<std::size_t>::max();
  return bytes >= static_cast<long double>(most) ? most : static_cast<std::size_t>(bytes);
}

QualityTable build_quality_table(const Instance& instance, const QualityTableOptions& options) {
  validate(instance);
  const int N = static_cast<int>(instance.robots.size());
  const int M = static_cast<int>(instance.targets.size());
  const int n = instance.team_size;
  const std::size_t bytes = quality_table_bytes(N, M, n);
  const std::size_t limit = options.max_bytes ? options.max_bytes : default_max_bytes();
  if (bytes > limit)
    throw InvalidInput("", "the quality table for " + std::to_string(N) + " robots in teams of " + std::to_string(n) +
                               " and " + std::to_string(M) + " targets needs " + gibibytes(bytes) +
                               ", above the limit of " + gibibytes(limit));

  QualityTable table;
  table.team_size = n;
  table.num_robots = N;
  table.num_targets = M;
  table.members = enumerate_teams(N, n);
  const std::size_t cells = static_cast<std::size_t>(table.num_teams()) * static_cast<std::size_t>(M);
  table.quality.resize(cells);
  table.best_actions.resize(cells * static_cast<std::size_t>(n));

  std::vector<Information> priors;
  for (const Estimate& target : instance.targets) {
    const Eigen::Matrix2d L = target.covariance.inverse();
    priors.push_back({L(0, 0), 0.5 * (L(0, 1) + L(1, 0)), L(1, 1)});
  }
  switch (instance.metric) {
    case Metric::trace: fill_table<TraceScore>(instance, priors, table, options.threads); break;
    case Metric::logdet: fill_table<LogdetScore>(instance, priors, table, options.threads); break;
    case Metric::max_eigenvalue: fill_table<MaxEigenvalueScore>(instance, priors, table, options.threads); break;
  }
  return table;
}

}  // namespace mrtt
