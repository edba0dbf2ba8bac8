#include "mrtt/assign/exhaustive.hpp"

#include <gtest/gtest.h>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Exhaustive, CountMatchesTheEnumeration) {
  std::mt19937_64 rng(51);
  for (const auto& [N, M, n] : std::vector<std::tuple<int, int, int>>{
           {4, 4, 1}, {6, 3, 1}, {3, 5, 1}, {6, 3, 2}, {7, 3, 2}, {5, 4, 2}, {7, 2, 3}, {6, 1, 3}}) {
    const QualityTable table = build_quality_table(test::random_test_instance(rng, N, M, n));
    long long visited = 0;
    test::for_each_feasible_assignment(table, [&](const std::vector<int>&) { ++visited; });
    EXPECT_EQ(count_assignments(N, M, n), static_cast<double>(visited)) << N << " " << M << " " << n;
  }
  EXPECT_EQ(count_assignments(4, 4, 1), 24.0);
  EXPECT_EQ(count_assignments(6, 3, 2), 15.0 * 6.0 * 1.0);
}

TEST(Exhaustive, RefusesOversizedInstancesWithTheCount) {
  std::mt19937_64 rng(52);
  const QualityTable table = build_quality_table(test::random_test_instance(rng, 9, 9, 1));
  try {
    exhaustive(table, 1000);
    FAIL() << "expected a refusal";
  } catch (const LimitExceeded& e) {
    EXPECT_EQ(std::string(e.what()), "exhaustive: 3.63e+05 feasible assignments, above the limit of 1e+03");
    EXPECT_EQ(e.kind(), Limit::assignments);
    EXPECT_EQ(e.needed(), count_assignments(9, 9, 1));
    EXPECT_EQ(e.limit(), 1000.0);
  }
  EXPECT_NO_THROW(exhaustive(table, 4e5));
}

TEST(Exhaustive, NoTargetsGiveAnEmptyAssignment) {
  std::mt19937_64 rng(53);
  const Assignment a = exhaustive(build_quality_table(test::random_test_instance(rng, 3, 0, 2)));
  EXPECT_TRUE(a.teams.empty());
  EXPECT_EQ(a.value, 0.0);
  EXPECT_EQ(a.idle_robots.size(), 3u);
}

}  // namespace
}  // namespace mrtt
