#include "mrtt/assign/random_assignment.hpp"

#include <gtest/gtest.h>

#include "mrtt/assign/optimal.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/result_json.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(RandomAssignment, FeasibleSeededAndBelowTheOptimum) {
  std::mt19937_64 rng(71);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 1 + trial % 3;
    const Instance instance = test::random_test_instance(rng, 3 * n + trial % 4 - 1, 3, n);
    const Assignment a = random_assignment(instance, 100 + static_cast<std::uint64_t>(trial));
    EXPECT_EQ(result_to_json({a}), result_to_json({random_assignment(instance, 100 + static_cast<std::uint64_t>(trial))}));
    std::vector<int> seen(instance.robots.size(), 0);
    double sum = 0.0;
    for (const TeamAssignment& t : a.teams) {
      EXPECT_EQ(static_cast<int>(t.robots.size()), n);
      EXPECT_TRUE(std::is_sorted(t.robots.begin(), t.robots.end()));
      for (int r : t.robots) ++seen[static_cast<std::size_t>(r)];
      EXPECT_NEAR(t.quality, team_quality(instance, t.target, t.robots, t.actions), 1e-12);
      sum += t.quality;
    }
    for (int count : seen) EXPECT_LE(count, 1);
    EXPECT_EQ(static_cast<int>(a.teams.size()),
              covered_target_count(static_cast<int>(instance.robots.size()), 3, n));
    EXPECT_EQ(a.teams.size() + a.uncovered_targets.size(), 3u);
    EXPECT_NEAR(a.value, sum, 1e-12);
    EXPECT_LE(a.value, optimal(build_quality_table(instance)).value + 1e-9);
  }
}

TEST(RandomAssignment, DifferentSeedsDiffer) {
  std::mt19937_64 rng(72);
  const Instance instance = test::random_test_instance(rng, 10, 4, 2);
  EXPECT_NE(result_to_json({random_assignment(instance, 1)}), result_to_json({random_assignment(instance, 2)}));
}

}  // namespace
}  // namespace mrtt
