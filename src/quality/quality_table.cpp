#include "mrtt/quality/quality_table.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"
#include "quality/joint_action_sweep.hpp"

namespace mrtt {

namespace {

template <class Score>
void fill_table(const detail::SweepInput& input, QualityTable& table, int threads) {
  const std::size_t M = static_cast<std::size_t>(table.num_targets), n = static_cast<std::size_t>(table.team_size);
  std::vector<double> prior_metric;
  for (const detail::Information& p : input.priors) prior_metric.push_back(Score::posterior_metric(detail::score_of<Score>(p)));
  detail::sweep_teams_and_targets(
      input, table.members, table.team_size, threads,
      [&](std::size_t begin, std::size_t end, int first, int last, const detail::InformationTerms& terms,
          detail::SearchWorkspace& ws) {
        for (std::size_t t = begin; t < end; ++t) {
          const std::span<const int> team = table.team(static_cast<int>(t));
          for (int j = first; j < last; ++j) {
            const std::size_t cell = t * M + static_cast<std::size_t>(j);
            int* best_actions = table.best_actions.data() + cell * n;
            double best = std::numeric_limits<double>::infinity();
            // Strict comparison keeps the lexicographically first optimum.
            detail::for_each_joint_action<Score>(terms, team, j, input.priors[static_cast<std::size_t>(j)], ws,
                                                 [&](int last_action, double numerator, double denominator) {
                                                   if (!(numerator < best * denominator)) return;
                                                   best = numerator / denominator;
                                                   std::copy(ws.choice.begin(), ws.choice.end() - 1, best_actions);
                                                   best_actions[n - 1] = last_action;
                                                 });
            // Information only shrinks the covariance: a negative value can only be rounding.
            table.quality[cell] =
                std::max(0.0, prior_metric[static_cast<std::size_t>(j)] - Score::posterior_metric(best));
          }
        }
      });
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

  const detail::SweepInput input(instance);
  detail::with_score(instance.metric, [&](auto score) { fill_table<decltype(score)>(input, table, options.threads); });
  return table;
}

}  // namespace mrtt
