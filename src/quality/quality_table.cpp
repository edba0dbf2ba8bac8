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

/// Each target's best candidate of a group, kept in registers through the enumeration: strict
/// comparison keeps the lexicographically first optimum, and cross multiplication avoids the
/// division. Candidates come in index order, so a counter tracks the index.
template <class Score, class Group>
struct BestCandidates {
  using L = typename Group::Vector;
  static constexpr std::size_t vectors = Group::vectors;
  BestCandidates() {
    for (std::size_t v = 0; v < vectors; ++v) {
      numerator[v] = detail::broadcast<L>(std::numeric_limits<double>::infinity());
      denominator[v] = detail::broadcast<L>(1.0), index[v] = L{};
    }
  }
  void offer(const Group& y) {
    for (std::size_t v = 0; v < vectors; ++v) {
      const L candidate_numerator = Score::numerator(y.a[v], y.b[v], y.c[v], y.d[v]);
      const L candidate_denominator = Score::denominator(y.a[v], y.b[v], y.c[v], y.d[v]);
      const auto better = candidate_numerator * denominator[v] < numerator[v] * candidate_denominator;
      numerator[v] = better ? candidate_numerator : numerator[v];
      denominator[v] = better ? candidate_denominator : denominator[v];
      index[v] = better ? candidate : index[v];
    }
    candidate += 1.0;
  }
  /// Writes the cells of team `t` and the group's targets first_target + [0, count).
  void store(QualityTable& table, std::size_t t, std::size_t first_target, std::size_t count,
             const std::vector<double>& prior_metric, const detail::JointActionDecoder& decoder) const {
    const std::size_t M = static_cast<std::size_t>(table.num_targets), n = static_cast<std::size_t>(table.team_size);
    constexpr std::size_t lanes = detail::lane_count<L>;
    for (std::size_t v = 0; v < vectors && v * lanes < count; ++v) {
      const std::size_t first = first_target + v * lanes, used = std::min(lanes, count - v * lanes);
      const L score = numerator[v] / denominator[v];
      for (std::size_t lane = 0; lane < used; ++lane)  // a negative quality can only be rounding
        table.quality[t * M + first + lane] =
            std::max(0.0, prior_metric[first + lane] - Score::posterior_metric(score[lane]));
      int* actions = table.best_actions.data() + (t * M + first) * n;
      decoder.decode(index[v], [&](std::size_t k, const L& action) {
        for (std::size_t lane = 0; lane < used; ++lane) actions[lane * n + k] = static_cast<int>(action[lane]);
      });
    }
  }
  L numerator[vectors], denominator[vectors], index[vectors];
  L candidate{};
};

/// A split group's best candidates: its head's and its tail's.
template <class Score, class Head, class Tail>
struct BestCandidates<Score, detail::SplitGroup<Head, Tail>> {
  void offer(const detail::SplitGroup<Head, Tail>& y) { head.offer(y.head), tail.offer(y.tail); }
  void store(QualityTable& table, std::size_t t, std::size_t first_target, std::size_t count,
             const std::vector<double>& prior_metric, const detail::JointActionDecoder& decoder) const {
    head.store(table, t, first_target, count, prior_metric, decoder);
    if (count > Head::size)
      tail.store(table, t, first_target + Head::size, count - Head::size, prior_metric, decoder);
  }
  BestCandidates<Score, Head> head;
  BestCandidates<Score, Tail> tail;
};

template <class Score>
void fill_table(const detail::SweepInput& input, QualityTable& table, const std::vector<double>& prior_metric,
                int threads) {
  const std::size_t n = static_cast<std::size_t>(table.team_size);
  detail::sweep_teams_and_targets(
      input, table.members, table.team_size, threads,
      [&](std::size_t begin, std::size_t end, int first, int last, const detail::InformationTerms& terms,
          const detail::BlockInformation& priors, detail::SearchWorkspace& ws) {
        const std::size_t B = static_cast<std::size_t>(last - first);
        std::vector<int> counts(n);
        detail::JointActionDecoder decoder;
        detail::with_vector_lanes([&](auto lanes) {
          for (std::size_t t = begin; t < end; ++t) {
            const std::span<const int> team = table.team(static_cast<int>(t));
            for (std::size_t k = 0; k < n; ++k) counts[k] = terms.action_count[static_cast<std::size_t>(team[k])];
            decoder.set_counts(counts);
            detail::for_each_target_group<decltype(lanes)::value>(B, [&](auto group, std::size_t offset) {
              BestCandidates<Score, decltype(group)> best;
              detail::for_each_joint_action<decltype(group)>(terms, priors, team, offset, ws,
                                                             [&](long long, const auto& y) { best.offer(y); });
              best.store(table, t, static_cast<std::size_t>(first) + offset, B - offset, prior_metric, decoder);
            });
          }
        });
      });
}

/// Teams of one robot: each (robot, action) term is added to the prior and scored as soon as it
/// is computed, so no block of terms is stored and read back (a team of n ≥ 2 reuses a term
/// across its partners' actions; here each is used once). The same arithmetic as the sweep, so
/// the same bits.
template <class Score, bool full_rank>
void fill_single_robot_table(const detail::SweepInput& input, QualityTable& table,
                             const std::vector<double>& prior_metric, int threads) {
  const Instance& instance = input.instance;
  const std::size_t M = static_cast<std::size_t>(table.num_targets);
  detail::PriorRows prior_rows;
  prior_rows.assign(input, 0, static_cast<int>(M), detail::padded_to_lanes(M));
  const detail::BlockInformation priors = prior_rows.block();
  detail::parallel_for(static_cast<std::size_t>(table.num_teams()), threads, 16, [&](std::size_t begin, std::size_t end) {
    std::vector<detail::SensorFrame> frames;
    detail::JointActionDecoder decoder;
    detail::with_vector_lanes([&](auto lanes) {
      for (std::size_t t = begin; t < end; ++t) {
        const int robot = table.members[t];
        const std::vector<Pose>& poses = input.poses[static_cast<std::size_t>(robot)];
        const int actions = static_cast<int>(poses.size());
        decoder.set_counts(std::span<const int>(&actions, 1));
        detail::with_term_form(instance, robot, [&](auto information, const SensingRegion& region) {
          frames.clear();
          for (const Pose& pose : poses) frames.emplace_back(pose.theta, region);
          detail::for_each_target_group<decltype(lanes)::value>(M, [&](auto group, std::size_t offset) {
            using Group = decltype(group);
            const Group prior = Group::load(priors.a + offset, priors.b + offset, priors.c + offset, priors.d + offset);
            BestCandidates<Score, Group> best;
            for (std::size_t k = 0; k < poses.size(); ++k) {
              const Group term = Group::generate([&](auto lanes, std::size_t at) {
                using V = decltype(lanes);
                return information(frames[k], detail::load_lanes<V>(input.target_x.data() + offset + at) - poses[k].x,
                                   detail::load_lanes<V>(input.target_y.data() + offset + at) - poses[k].y);
              });
              best.offer(prior.template plus<full_rank>(term));
            }
            best.store(table, t, offset, M - offset, prior_metric, decoder);
          });
        });
      }
    });
  });
}

template <class Score>
void fill_cells(const detail::SweepInput& input, QualityTable& table, int threads) {
  std::vector<double> prior_metric;
  for (const detail::Information<>& p : input.priors) prior_metric.push_back(Score::posterior_metric(detail::score_of<Score>(p)));
  if (table.team_size > 1)
    fill_table<Score>(input, table, prior_metric, threads);
  else if (input.full_rank)
    fill_single_robot_table<Score, true>(input, table, prior_metric, threads);
  else
    fill_single_robot_table<Score, false>(input, table, prior_metric, threads);
}

/// Sizes the table's cells for its members and the instance's targets, then computes them.
void fill_rows(const Instance& instance, QualityTable& table, int threads) {
  table.num_targets = static_cast<int>(instance.targets.size());
  const std::size_t cells = static_cast<std::size_t>(table.num_teams()) * static_cast<std::size_t>(table.num_targets);
  table.quality.resize(cells);
  table.best_actions.resize(cells * static_cast<std::size_t>(table.team_size));
  const detail::SweepInput input(instance);
  detail::with_score(instance.metric, [&](auto score) { fill_cells<decltype(score)>(input, table, threads); });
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
  check_memory_limit(static_cast<double>(quality_table_bytes(N, M, n)), options.max_bytes,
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
  check_memory_limit(static_cast<double>(rows_bytes(static_cast<long double>(teams), instance.targets.size(), n)),
                     options.max_bytes, "the quality table of a planner's " + std::to_string(teams) + " teams");
  fill_rows(instance, table, options.threads);
  return table;
}

}  // namespace mrtt
