#include "mrtt/quality/quality_table.hpp"


#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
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
          const detail::BlockInformation& priors, detail::SearchWorkspace& ws) {
        const std::size_t B = static_cast<std::size_t>(last - first);
        double *best_numerator = ws.best_numerator.data(), *best_denominator = ws.best_denominator.data(),
               *best_index = ws.best_index.data();
        std::vector<int> counts(n);
        for (std::size_t t = begin; t < end; ++t) {
          const std::span<const int> team = table.team(static_cast<int>(t));
          std::fill_n(best_numerator, B, std::numeric_limits<double>::infinity());
          std::fill_n(best_denominator, B, 1.0);
          std::fill_n(best_index, B, 0.0);
          detail::for_each_joint_action(terms, priors, team, ws, [&](long long index, const detail::BlockInformation& base,
                                                                     const detail::BlockInformation& add) {
            // Branch-free per target so the loop vectorises; strict comparison keeps the
            // lexicographically first optimum, and cross multiplication avoids the division.
            const double candidate = static_cast<double>(index);
            for (std::size_t j = 0; j < B; ++j) {
              const double a = base.a[j] + add.a[j], b = base.b[j] + add.b[j], c = base.c[j] + add.c[j];
              const double numerator = Score::numerator(a, b, c), denominator = Score::denominator(a, b, c);
              const double kept_numerator = best_numerator[j], kept_denominator = best_denominator[j];
              const bool better = numerator * kept_denominator < kept_numerator * denominator;
              best_numerator[j] = better ? numerator : kept_numerator;
              best_denominator[j] = better ? denominator : kept_denominator;
              best_index[j] = better ? candidate : best_index[j];
            }
          });
          for (std::size_t k = 0; k < n; ++k) counts[k] = terms.action_count[static_cast<std::size_t>(team[k])];
          for (std::size_t j = 0; j < B; ++j) {
            const std::size_t target = static_cast<std::size_t>(first) + j, cell = t * M + target;
            // Information only shrinks the covariance: a negative value can only be rounding.
            table.quality[cell] = std::max(
                0.0, prior_metric[target] - Score::posterior_metric(best_numerator[j] / best_denominator[j]));
            detail::decode_joint_action(static_cast<long long>(best_index[j]), counts,
                                        std::span<int>(table.best_actions.data() + cell * n, n));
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
  QualityTable table;
  build_quality_table(instance, table, options);
  return table;
}

void build_quality_table(const Instance& instance, QualityTable& table, const QualityTableOptions& options) {
  validate(instance);
  const int N = static_cast<int>(instance.robots.size());
  const int M = static_cast<int>(instance.targets.size());
  const int n = instance.team_size;
  const std::size_t bytes = quality_table_bytes(N, M, n);
  const std::size_t limit = memory_limit_or_default(options.max_bytes);
  if (bytes > limit)
    throw InvalidInput("", "the quality table for " + std::to_string(N) + " robots in teams of " + std::to_string(n) +
                               " and " + std::to_string(M) + " targets needs " + format_bytes(bytes) +
                               ", above the limit of " + format_bytes(limit) + " (--max-memory)");

  if (table.num_robots != N || table.team_size != n ||
      table.members.size() != static_cast<std::size_t>(count_teams(N, n)) * static_cast<std::size_t>(n))
    table.members = enumerate_teams(N, n);
  table.team_size = n;
  table.num_robots = N;
  table.num_targets = M;
  const std::size_t cells = static_cast<std::size_t>(table.num_teams()) * static_cast<std::size_t>(M);
  table.quality.resize(cells);
  table.best_actions.resize(cells * static_cast<std::size_t>(n));

  const detail::SweepInput input(instance);
  detail::with_score(instance.metric, [&](auto score) { fill_table<decltype(score)>(input, table, options.threads); });
}

}  // namespace mrtt
