#include "mrtt/assign/sparse_lsap.hpp"

#include <gtest/gtest.h>

#include "mrtt/assign/lsap.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(SparseLsap, MaxWeightMatchingEqualsTheDenseLinearAssignment) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + trial % 9, columns = 1 + (trial / 9) % 9;
    std::vector<double> dense(static_cast<std::size_t>(rows * columns), 0.0);
    SparseBipartite graph{rows, columns, {0}, {}, {}};
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < columns; ++c)
        if (rng() % 3 == 0) {  // a third of the pairs, some weights equal
          const double w = static_cast<double>(1 + rng() % 5) + (rng() % 2 ? 0.0 : test::uniform(rng, 0, 1));
          dense[static_cast<std::size_t>(r * columns + c)] = w;
          graph.column.push_back(c), graph.weight.push_back(w);
        }
      graph.row_begin.push_back(static_cast<int>(graph.column.size()));
    }
    const std::vector<int> matching = max_weight_matching(graph);
    std::vector<int> used(static_cast<std::size_t>(columns), 0);
    double total = 0.0;
    for (int r = 0; r < rows; ++r) {
      const int c = matching[static_cast<std::size_t>(r)];
      if (c < 0) continue;
      ASSERT_GT(dense[static_cast<std::size_t>(r * columns + c)], 0.0) << "trial " << trial << ": not an edge";
      EXPECT_EQ(++used[static_cast<std::size_t>(c)], 1);
      total += dense[static_cast<std::size_t>(r * columns + c)];
    }
    EXPECT_NEAR(total, solve_linear_assignment(dense, rows, columns, Sense::maximize).total, 1e-9) << "trial " << trial;
  }
}

}  // namespace
}  // namespace mrtt
