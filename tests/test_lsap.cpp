#include "mrtt/assign/lsap.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

struct Matrix {
  int rows = 0;
  int cols = 0;
  std::vector<double> entries;  // row-major

  double operator()(int r, int c) const { return entries[static_cast<std::size_t>(r * cols + c)]; }
};

Matrix transposed(const Matrix& m) {
  Matrix t{m.cols, m.rows, std::vector<double>(m.entries.size())};
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) t.entries[static_cast<std::size_t>(c * m.rows + r)] = m(r, c);
  return t;
}

LinearAssignment solve(const Matrix& m, Sense sense) {
  return solve_linear_assignment(m.entries, m.rows, m.cols, sense);
}

/// Optimal total over every injection from the smaller side of `m` into the larger one.
double brute_force(const Matrix& m, Sense sense) {
  const bool by_row = m.rows <= m.cols;
  const int small = std::min(m.rows, m.cols);
  const int large = std::max(m.rows, m.cols);
  std::vector<bool> used(static_cast<std::size_t>(large), false);
  double best = sense == Sense::minimize ? std::numeric_limits<double>::infinity()
                                         : -std::numeric_limits<double>::infinity();
  const auto extend = [&](const auto& self, int k, double sum) -> void {
    if (k == small) {
      best = sense == Sense::minimize ? std::min(best, sum) : std::max(best, sum);
      return;
    }
    for (int t = 0; t < large; ++t) {
      if (used[static_cast<std::size_t>(t)]) continue;
      used[static_cast<std::size_t>(t)] = true;
      self(self, k + 1, sum + (by_row ? m(k, t) : m(t, k)));
      used[static_cast<std::size_t>(t)] = false;
    }
  };
  extend(extend, 0, 0.0);
  return best;
}

/// A valid injection with exactly min(rows, cols) pairs whose entries sum to `total`.
void expect_valid(const Matrix& m, const LinearAssignment& a) {
  ASSERT_EQ(a.column_of_row.size(), static_cast<std::size_t>(m.rows));
  std::vector<bool> taken(static_cast<std::size_t>(m.cols), false);
  int pairs = 0;
  double sum = 0.0;
  for (int r = 0; r < m.rows; ++r) {
    const int c = a.column_of_row[static_cast<std::size_t>(r)];
    if (c == -1) continue;
    ASSERT_GE(c, 0);
    ASSERT_LT(c, m.cols);
    EXPECT_FALSE(taken[static_cast<std::size_t>(c)]) << "column " << c << " assigned twice";
    taken[static_cast<std::size_t>(c)] = true;
    ++pairs;
    sum += m(r, c);
  }
  EXPECT_EQ(pairs, std::min(m.rows, m.cols));
  EXPECT_DOUBLE_EQ(a.total, sum);
}

/// Random shape up to 6×8 or 8×6, entries from `draw`.
template <class Draw>
Matrix random_small(std::mt19937_64& rng, Draw&& draw) {
  const int small = std::uniform_int_distribution<int>(1, 6)(rng);
  const int large = std::uniform_int_distribution<int>(small, 8)(rng);
  Matrix m;
  if (std::bernoulli_distribution(0.5)(rng)) {
    m.rows = small;
    m.cols = large;
  } else {
    m.rows = large;
    m.cols = small;
  }
  m.entries.resize(static_cast<std::size_t>(m.rows * m.cols));
  for (double& x : m.entries) x = draw(rng);
  return m;
}

template <class Draw>
void expect_matches_brute_force(std::uint64_t seed, int cases, Draw&& draw, double tolerance) {
  std::mt19937_64 rng(seed);
  for (int n = 0; n < cases; ++n) {
    const Matrix m = random_small(rng, draw);
    for (const Sense sense : {Sense::minimize, Sense::maximize}) {
      SCOPED_TRACE("case " + std::to_string(n) + ", " + std::to_string(m.rows) + "×" + std::to_string(m.cols) +
                   (sense == Sense::minimize ? ", minimize" : ", maximize"));
      const LinearAssignment a = solve(m, sense);
      expect_valid(m, a);
      EXPECT_NEAR(a.total, brute_force(m, sense), tolerance);
    }
  }
}

std::string error_message(const Matrix& m) {
  return test::refusal_message([&] { solve(m, Sense::minimize); });
}

TEST(Lsap, MatchesBruteForceWithManyTies) {
  // Integer entries in a tiny range: ties everywhere, and every sum is exact.
  expect_matches_brute_force(1, 300, [](std::mt19937_64& rng) {
    return static_cast<double>(std::uniform_int_distribution<int>(-2, 2)(rng));
  }, 0.0);
}

TEST(Lsap, MatchesBruteForceOnSignedIntegers) {
  expect_matches_brute_force(2, 300, [](std::mt19937_64& rng) {
    return static_cast<double>(std::uniform_int_distribution<int>(-20, 20)(rng));
  }, 0.0);
}

TEST(Lsap, MatchesBruteForceOnRealValues) {
  expect_matches_brute_force(3, 300, [](std::mt19937_64& rng) {
    return std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
  }, 1e-12);
}

TEST(Lsap, KnownSquareExample) {
  const Matrix m{3, 3, {4, 1, 3, 2, 0, 5, 3, 2, 2}};
  const LinearAssignment a = solve(m, Sense::minimize);
  EXPECT_EQ(a.column_of_row, (std::vector<int>{1, 0, 2}));
  EXPECT_EQ(a.total, 5.0);
  const LinearAssignment b = solve(m, Sense::maximize);
  expect_valid(m, b);
  EXPECT_EQ(b.total, 11.0);
}

TEST(Lsap, AllEntriesEqual) {
  const Matrix m{5, 7, std::vector<double>(35, -1.5)};
  const LinearAssignment a = solve(m, Sense::minimize);
  expect_valid(m, a);
  EXPECT_EQ(a.total, -7.5);
  expect_valid(transposed(m), solve(transposed(m), Sense::maximize));
}

TEST(Lsap, SingleEntry) {
  const Matrix m{1, 1, {-3.5}};
  for (const Sense sense : {Sense::minimize, Sense::maximize}) {
    const LinearAssignment a = solve(m, sense);
    EXPECT_EQ(a.column_of_row, (std::vector<int>{0}));
    EXPECT_EQ(a.total, -3.5);
  }
}

TEST(Lsap, SingleRowPicksTheBestColumn) {
  const Matrix m{1, 5, {3, -1, 4, -1, 5}};
  const LinearAssignment low = solve(m, Sense::minimize);
  EXPECT_EQ(low.column_of_row, (std::vector<int>{1}));  // the tie goes to the lower index
  EXPECT_EQ(low.total, -1.0);
  const LinearAssignment high = solve(m, Sense::maximize);
  EXPECT_EQ(high.column_of_row, (std::vector<int>{4}));
  EXPECT_EQ(high.total, 5.0);
}

TEST(Lsap, SingleColumnLeavesAllButOneRowOut) {
  const Matrix m{4, 1, {2, 7, -3, 0}};
  const LinearAssignment low = solve(m, Sense::minimize);
  EXPECT_EQ(low.column_of_row, (std::vector<int>{-1, -1, 0, -1}));
  EXPECT_EQ(low.total, -3.0);
  const LinearAssignment high = solve(m, Sense::maximize);
  EXPECT_EQ(high.column_of_row, (std::vector<int>{-1, 0, -1, -1}));
  EXPECT_EQ(high.total, 7.0);
}

TEST(Lsap, EmptyMatrixHasNoPairs) {
  for (const auto& [rows, cols] : {std::pair{0, 0}, std::pair{0, 4}, std::pair{3, 0}}) {
    const LinearAssignment a = solve_linear_assignment({}, rows, cols);
    EXPECT_EQ(a.column_of_row, std::vector<int>(static_cast<std::size_t>(rows), -1));
    EXPECT_EQ(a.total, 0.0);
  }
}

TEST(Lsap, RejectsNonFiniteEntries) {
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
    Matrix m{2, 3, {0, 1, 2, 3, 4, 5}};
    m.entries[5] = bad;
    EXPECT_NE(error_message(m).find("row 1, column 2 is not finite"), std::string::npos) << error_message(m);
    EXPECT_NE(error_message(transposed(m)).find("row 2, column 1"), std::string::npos);
  }
}

TEST(Lsap, RejectsEntriesThatCouldOverflowThePotentials) {
  const double limit = DBL_MAX / 16;
  const Matrix fine{2, 2, {limit, -limit, -limit, limit}};
  EXPECT_EQ(solve(fine, Sense::minimize).total, -2 * limit);
  EXPECT_EQ(solve(fine, Sense::maximize).total, 2 * limit);
  const Matrix huge{2, 2, {0, 0, -DBL_MAX, 0}};
  EXPECT_NE(error_message(huge).find("row 1, column 0 exceeds"), std::string::npos) << error_message(huge);
}

TEST(Lsap, RejectsSizeMismatch) {
  const std::vector<double> five(5, 1.0);
  EXPECT_THROW(solve_linear_assignment(five, 2, 3), InvalidInput);
  EXPECT_THROW(solve_linear_assignment(five, 0, 5), InvalidInput);
  EXPECT_THROW(solve_linear_assignment(five, -1, -5), InvalidInput);
  EXPECT_NO_THROW(solve_linear_assignment(five, 5, 1));
}

TEST(Lsap, LargeRandomAgreesWithTransposedAndShuffledRuns) {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Matrix m{300, 500, std::vector<double>(300 * 500)};
  for (double& x : m.entries) x = uniform(rng);

  // Shuffling rows and columns changes the order rows are added in and columns are scanned in,
  // so the solver takes a different path to the same optimum.
  std::vector<int> row_order(300), col_order(500);
  std::iota(row_order.begin(), row_order.end(), 0);
  std::iota(col_order.begin(), col_order.end(), 0);
  std::shuffle(row_order.begin(), row_order.end(), rng);
  std::shuffle(col_order.begin(), col_order.end(), rng);
  Matrix shuffled{300, 500, std::vector<double>(m.entries.size())};
  for (int r = 0; r < 300; ++r)
    for (int c = 0; c < 500; ++c) shuffled.entries[static_cast<std::size_t>(r * 500 + c)] = m(row_order[r], col_order[c]);

  for (const Sense sense : {Sense::minimize, Sense::maximize}) {
    const LinearAssignment a = solve(m, sense);
    expect_valid(m, a);
    const Matrix t = transposed(m);
    const LinearAssignment b = solve(t, sense);
    expect_valid(t, b);
    EXPECT_NEAR(b.total, a.total, 1e-9 * std::abs(a.total));
    const LinearAssignment s = solve(shuffled, sense);
    expect_valid(shuffled, s);
    EXPECT_NEAR(s.total, a.total, 1e-9 * std::abs(a.total));
  }
}

}  // namespace
}  // namespace mrtt
