#include "mrtt/quality/quality_table.hpp"


#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "binomial.hpp"
#include "quality/joint_action_sweep.hpp"

namespace mrtt {

namespace {

template <class Score>
void fill_table(const detail::SweepInput& input, QualityTable& table, int threads) {
  const std::size_t M = static_cast<std::size_t>(table.num_targets), n = static_cast<std::size_t>(table.team_size);
  std::vector<double> prior_metric;
  for (const detail::Information<>& p : input.priors) prior_metric.push_back(Score::posterior_metric(detail::score_of<Score>(p)));
  detail::sweep_teams_and_targets(
      input, table.members, table.team_size, threads,
      [&](std::size_t begin, std::size_t end, int first, int last, const detail::InformationTerms& terms,
          const detail::BlockInformation& priors, detail::SearchWorkspace& ws) {
        const std::size_t B = static_cast<std::size_t>(last - first);
        std::vector<int> counts(n);
        detail::with_vector_lanes([&](auto lanes) {
          using L = detail::Lanes<decltype(lanes)::value>;
          for (std::size_t t = begin; t < end; ++t) {
            const std::span<const int> team = table.team(static_cast<int>(t));
            for (std::size_t k = 0; k < n; ++k) counts[k] = terms.action_count[static_cast<std::size_t>(team[k])];
            detail::for_each_target_group<decltype(lanes)::value>(B, [&](auto group, std::size_t offset) {
              using Group = decltype(group);
              constexpr std::size_t vectors = Group::vectors;
              // Each target's best candidate stays in registers through the enumeration; strict
              // comparison keeps the lexicographically first optimum, and cross multiplication
              // avoids the division. Visits come in index order, so a counter tracks the index.
              L best_numerator[vectors], best_denominator[vectors], best_index[vectors];
              for (std::size_t v = 0; v < vectors; ++v) {
                best_numerator[v] = detail::broadcast<L>(std::numeric_limits<double>::infinity());
                best_denominator[v] = detail::broadcast<L>(1.0), best_index[v] = L{};
              }
              L candidate{};
              detail::for_each_joint_action<Group>(terms, priors, team, offset, ws, [&](long long, const Group& y) {
                for (std::size_t v = 0; v < vectors; ++v) {
                  const L numerator = Score::numerator(y.a[v], y.b[v], y.c[v], y.d[v]);
                  const L denominator = Score::denominator(y.a[v], y.b[v], y.c[v], y.d[v]);
                  const auto better = numerator * best_denominator[v] < best_numerator[v] * denominator;
                  best_numerator[v] = better ? numerator : best_numerator[v];
                  best_denominator[v] = better ? denominator : best_denominator[v];
                  best_index[v] = better ? candidate : best_index[v];
                }
                candidate += 1.0;
              });
              for (std::size_t i = 0; i < Group::size && offset + i < B; ++i) {
                const std::size_t v = i / detail::lane_count<L>, lane = i % detail::lane_count<L>;
                const std::size_t target = static_cast<std::size_t>(first) + offset + i, cell = t * M + target;
                // Information only shrinks the covariance: a negative value can only be rounding.
                table.quality[cell] = std::max(0.0, prior_metric[target] - Score::posterior_metric(
                                                                              best_numerator[v][lane] / best_denominator[v][lane]));
                detail::decode_joint_action(static_cast<long long>(best_index[v][lane]), counts,
                                            std::span<int>(table.best_actions.data() + cell * n, n));
              }
            });
          }
        });
      });
}

/// Sizes the table's cells for its members and the instance's targets, then computes them.
void fill_rows(const Instance& instance, QualityTable& table, int threads) {
  table.num_targets = static_cast<int>(instance.targets.size());
  const std::size_t cells = static_cast<std::size_t>(table.num_teams()) * static_cast<std::size_t>(table.num_targets);
  table.quality.resize(cells);
  table.best_actions.resize(cells * static_cast<std::size_t>(table.team_size));
  const detail::SweepInput input(instance);
  detail::with_score(instance.metric, [&](auto score) { fill_table<decltype(score)>(input, table, threads); });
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
  const auto count = detail::binomial<long double>(robots, team_size);
  if (count > std::numeric_limits<int>::max())
    throw InvalidInput("team_size", "C(" + std::to_string(robots) + ", " + std::to_string(team_size) +
                                        ") teams are too many to enumerate");
  return static_cast<int>(std::llround(count));
}

namespace {

/// Bytes of `teams` rows over `targets` (members, weights, joint actions), saturating.
std::size_t rows_bytes(long double teams, std::size_t targets, int team_size) {
  const long double bytes =
      teams * team_size * sizeof(int) + teams * targets * (sizeof(double) + team_size * sizeof(int));
  constexpr auto most = std::numeric_limits<std::size_t>::max();
  return bytes >= static_cast<long double>(most) ? most : static_cast<std::size_t>(bytes);
}

/// Throws LimitExceeded(memory_bytes) when `bytes` is above the options' limit.
void check_memory(std::size_t bytes, const QualityTableOptions& options, const std::string& what) {
  const std::size_t limit = memory_limit_or_default(options.max_bytes);
  if (bytes > limit)
    throw LimitExceeded(Limit::memory_bytes, static_cast<double>(bytes), static_cast<double>(limit),
                        what + " needs " + format_bytes(bytes) + ", above the limit of " + format_bytes(limit));
}

}  // namespace

std::size_t quality_table_bytes(int robots, int targets, int team_size) {
  return rows_bytes(detail::binomial<long double>(robots, team_size), static_cast<std::size_t>(targets), team_size);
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
  check_memory(quality_table_bytes(N, M, n), options,
               "the quality table for " + std::to_string(N) + " robots in teams of " + std::to_string(n) + " and " +
                   std::to_string(M) + " targets");

  if (table.num_robots != N || table.team_size != n ||
      table.members.size() != static_cast<std::size_t>(count_teams(N, n)) * static_cast<std::size_t>(n))
    table.members = enumerate_teams(N, n);
  table.team_size = n;
  table.num_robots = N;
  fill_rows(instance, table, options.threads);
}

QualityTable build_quality_rows(const Instance& instance, std::vector<int> members, const QualityTableOptions& options) {
  validate(instance);
  const int N = static_cast<int>(instance.robots.size()), n = instance.team_size;
  QualityTable table;
  table.team_size = n;
  table.num_robots = N;
  table.members = std::move(members);
  const std::size_t teams = table.members.size() / static_cast<std::size_t>(n);
  check_memory(rows_bytes(static_cast<long double>(teams), instance.targets.size(), n), options,
               "the quality table of a planner's " + std::to_string(teams) + " teams");
  fill_rows(instance, table, options.threads);
  return table;
}

}  // namespace mrtt
