#include "mrtt/assign/bounds.hpp"

#include <gtest/gtest.h>

#include "mrtt/assign/lsap.hpp"
#include "mrtt/assign/optimal.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// The relaxed-Hungarian bound as the paper states it: every (team, joint action) is a row.
double relaxed_hungarian_by_full_matrix(const Instance& instance) {
  const int N = static_cast<int>(instance.robots.size()), M = static_cast<int>(instance.targets.size());
  const int n = instance.team_size;
  const std::vector<int> members = enumerate_teams(N, n);
  std::vector<double> weight;
  int rows = 0;
  for (std::size_t t = 0; t < members.size() / static_cast<std::size_t>(n); ++t) {
    const std::span<const int> team(members.data() + t * static_cast<std::size_t>(n), static_cast<std::size_t>(n));
    std::vector<int> actions(static_cast<std::size_t>(n), 0);
    while (true) {
      for (int j = 0; j < M; ++j) weight.push_back(team_quality(instance, j, team, actions));
      ++rows;
      std::size_t k = actions.size();
      while (k > 0 && ++actions[k - 1] == static_cast<int>(robot_actions(instance, team[k - 1]).size())) actions[--k] = 0;
      if (k == 0) break;
    }
  }
  return solve_linear_assignment(weight, rows, M, Sense::maximize).total;
}

TEST(Bounds, RelaxedHungarianEqualsTheFullRowMatrix) {
  std::mt19937_64 rng(61);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % 3);
    const Instance instance = test::random_test_instance(rng, n * M + static_cast<int>(rng() % 2), M, n,
                                                         static_cast<Metric>(trial % 3));
    const double expected = relaxed_hungarian_by_full_matrix(instance);
    for (int threads : {1, 2}) {
      const Assignment bound = relaxed_hungarian(instance, threads);
      EXPECT_EQ(bound.status, AssignmentStatus::upper_bound);
      EXPECT_NEAR(bound.value, expected, 1e-9 * std::max(1.0, expected)) << "trial " << trial;
      EXPECT_EQ(static_cast<int>(bound.teams.size()), M);
    }
  }
}

TEST(Bounds, BothBoundsAreAtLeastTheOptimum) {
  std::mt19937_64 rng(62);
  for (int trial = 0; trial < 150; ++trial) {
    const int n = 1 + trial % 3;
    const int M = 1 + static_cast<int>(rng() % 3);
    const int N = std::max(n, n * M + static_cast<int>(rng() % 3) - 1);
    const Instance instance = test::random_test_instance(rng, N, M, n, static_cast<Metric>(trial / 3 % 3));
    const QualityTable table = build_quality_table(instance);
    const double best = optimal(table).value;
    const double tolerance = 1e-9 * std::max(1.0, best);
    EXPECT_GE(relaxed_hungarian(instance).value, best - tolerance) << "trial " << trial;
    const Assignment lp = lp_bound(table);
    EXPECT_EQ(lp.status, AssignmentStatus::upper_bound);
    EXPECT_GE(lp.value, best - tolerance) << "trial " << trial;
    if (n == 1) {  // the assignment polytope is integral
      EXPECT_NEAR(lp.value, best, 1e-7 * std::max(1.0, best));
    }
  }
}

}  // namespace
}  // namespace mrtt
