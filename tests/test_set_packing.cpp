#include "mrtt/assign/set_packing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <random>
#include <span>
#include <vector>

#include "mrtt/error.hpp"

namespace {

using mrtt::SetPackingProblem;
using mrtt::SetPackingSolution;

struct Instance {
  int num_robots = 0;
  int num_targets = 0;
  int team_size = 1;
  std::vector<int> members;
  std::vector<double> weight;

  SetPackingProblem problem() const {
    return {num_robots, num_targets, team_size, members, weight};
  }
  int teams() const { return static_cast<int>(members.size()) / team_size; }
  int k() const { return std::min(num_targets, num_robots / team_size); }
};

// Every team_size-subset of the robots, lexicographic.
std::vector<int> all_teams(int num_robots, int team_size) {
  std::vector<int> members;
  std::vector<int> team(team_size);
  const auto recurse = [&](auto&& self, int slot, int first) -> void {
    if (slot == team_size) {
      members.insert(members.end(), team.begin(), team.end());
      return;
    }
    for (int r = first; r < num_robots; ++r) {
      team[slot] = r;
      self(self, slot + 1, r + 1);
    }
  };
  recurse(recurse, 0, 0);
  return members;
}

// Random weights, either continuous or on a coarse grid (ties and zeros).
std::vector<double> random_weights(std::size_t count, std::mt19937_64& rng) {
  std::vector<double> weight(count);
  const bool coarse = std::bernoulli_distribution(0.5)(rng);
  std::uniform_int_distribution<int> level(0, 4);
  std::uniform_real_distribution<double> uniform(0.0, 3.0);
  for (double& w : weight) w = coarse ? 0.5 * level(rng) : uniform(rng);
  return weight;
}

// Best total weight over all packings of exactly k pairs; nullopt when none exists.
std::optional<double> brute_force(const Instance& in) {
  std::optional<double> best;
  std::vector<char> robot_used(in.num_robots, 0);
  const auto recurse = [&](auto&& self, int target, int taken, double value) -> void {
    if (taken == in.k()) {
      if (!best || value > *best) best = value;
      return;
    }
    if (in.num_targets - target < in.k() - taken) return;
    self(self, target + 1, taken, value);  // leave this target uncovered
    for (int t = 0; t < in.teams(); ++t) {
      const auto team = std::span(in.members).subspan(t * in.team_size, in.team_size);
      if (std::any_of(team.begin(), team.end(), [&](int r) { return robot_used[r]; })) continue;
      for (const int r : team) robot_used[r] = 1;
      self(self, target + 1, taken + 1, value + in.weight[t * in.num_targets + target]);
      for (const int r : team) robot_used[r] = 0;
    }
  };
  recurse(recurse, 0, 0, 0.0);
  return best;
}

// Feasible with exactly k pairs, and `value` is the sum of the chosen weights.
void expect_valid(const Instance& in, const SetPackingSolution& s) {
  ASSERT_EQ(static_cast<int>(s.team_of_target.size()), in.num_targets);
  std::vector<char> robot_used(in.num_robots, 0);
  int pairs = 0;
  double value = 0.0;
  for (int j = 0; j < in.num_targets; ++j) {
    const int t = s.team_of_target[j];
    if (t == -1) continue;
    ASSERT_GE(t, 0);
    ASSERT_LT(t, in.teams());
    for (int a = 0; a < in.team_size; ++a) {
      const int r = in.members[t * in.team_size + a];
      EXPECT_FALSE(robot_used[r]) << "robot " << r << " in two teams";
      robot_used[r] = 1;
    }
    value += in.weight[t * in.num_targets + j];
    ++pairs;
  }
  EXPECT_EQ(pairs, in.k());
  EXPECT_NEAR(s.value, value, 1e-9);
  EXPECT_GE(s.bound, s.value - 1e-9);
}

Instance random_instance(std::mt19937_64& rng) {
  Instance in;
  in.team_size = std::uniform_int_distribution<int>(1, 3)(rng);
  const int n = in.team_size;
  in.num_targets = std::uniform_int_distribution<int>(1, n == 1 ? 5 : n == 2 ? 4 : 3)(rng);
  const int balanced = n * in.num_targets;
  switch (std::uniform_int_distribution<int>(0, 2)(rng)) {
    case 0: in.num_robots = balanced; break;
    case 1: in.num_robots = balanced + std::uniform_int_distribution<int>(1, 3)(rng); break;
    default:  // too few robots to cover every target (K = 0 when M = 1)
      in.num_robots = std::uniform_int_distribution<int>(std::min(n, balanced - 1), balanced - 1)(rng);
  }
  in.num_robots = std::min(in.num_robots, 9);  // keeps the enumeration fast
  in.members = all_teams(in.num_robots, n);
  // Sometimes keep only a random subset of the teams, which can leave no packing of size k.
  if (std::bernoulli_distribution(0.3)(rng) && in.teams() > 1) {
    std::vector<int> kept;
    for (int t = 0; t < in.teams(); ++t) {
      if (std::bernoulli_distribution(0.5)(rng)) {
        kept.insert(kept.end(), in.members.begin() + t * n, in.members.begin() + (t + 1) * n);
      }
    }
    in.members = kept;
  }
  in.weight = random_weights(static_cast<std::size_t>(in.teams()) * in.num_targets, rng);
  return in;
}

TEST(SetPacking, MatchesBruteForceOnRandomProblems) {
  std::mt19937_64 rng(20240611);
  int solved = 0;
  for (int trial = 0; trial < 800; ++trial) {
    const Instance in = random_instance(rng);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ": N=" << in.num_robots
                                      << " M=" << in.num_targets << " n=" << in.team_size
                                      << " teams=" << in.teams());
    const std::optional<double> best = brute_force(in);
    if (!best) {
      EXPECT_THROW(mrtt::solve_set_packing(in.problem()), mrtt::InvalidInput);
      continue;
    }
    const SetPackingSolution s = mrtt::solve_set_packing(in.problem());
    expect_valid(in, s);
    EXPECT_NEAR(s.value, *best, 1e-9);
    EXPECT_TRUE(s.proven_optimal);
    EXPECT_EQ(s.gap(), 0.0);
    const double lp = mrtt::set_packing_lp_bound(in.problem());
    EXPECT_GE(lp, *best - 1e-9);
    if (in.team_size == 1) {
      EXPECT_NEAR(lp, *best, 1e-7);  // bipartite matching with a cardinality row is integral
    }
    ++solved;
  }
  EXPECT_GT(solved, 650);
}

// All teams of `team_size` tracking targets: robot-target affinities a in [0, 3] summed as
// 1 − e^{−a}, plus a per-pair interaction, which makes the LP fractional as in real use. With
// `grid`, weights are rounded to multiples of it, giving many ties.
Instance tracking_instance(int num_robots, int num_targets, int team_size, std::mt19937_64& rng,
                           double grid = 0.0) {
  Instance in;
  in.num_robots = num_robots;
  in.num_targets = num_targets;
  in.team_size = team_size;
  in.members = all_teams(num_robots, team_size);
  std::uniform_real_distribution<double> affinity(0.0, 3.0);
  std::uniform_real_distribution<double> interaction(-0.3, 0.3);
  std::vector<double> quality(static_cast<std::size_t>(num_robots) * num_targets);
  for (double& q : quality) q = 1.0 - std::exp(-affinity(rng));
  for (int t = 0; t < in.teams(); ++t) {
    for (int j = 0; j < num_targets; ++j) {
      double w = interaction(rng);
      for (int a = 0; a < team_size; ++a) w += quality[in.members[t * team_size + a] * num_targets + j];
      w = std::max(0.0, w);
      in.weight.push_back(grid > 0.0 ? grid * std::round(w / grid) : w);
    }
  }
  return in;
}

// Exact optimum by dynamic programming over targets and the set of robots used so far (the
// number of pairs is implied by its size); for up to ~16 robots.
double subset_dp(const Instance& in) {
  const std::size_t sets = std::size_t{1} << in.num_robots;
  std::vector<unsigned> team_set(in.teams(), 0);
  for (int t = 0; t < in.teams(); ++t) {
    for (int a = 0; a < in.team_size; ++a) team_set[t] |= 1u << in.members[t * in.team_size + a];
  }
  constexpr double none = -1e300;
  std::vector<double> best(sets, none);
  best[0] = 0.0;
  for (int j = 0; j < in.num_targets; ++j) {
    std::vector<double> next = best;  // target j uncovered
    for (std::size_t used = 0; used < sets; ++used) {
      if (best[used] == none) continue;
      for (int t = 0; t < in.teams(); ++t) {
        if (used & team_set[t]) continue;
        double& to = next[used | team_set[t]];
        to = std::max(to, best[used] + in.weight[t * in.num_targets + j]);
      }
    }
    best = std::move(next);
  }
  double optimum = none;
  for (std::size_t used = 0; used < sets; ++used) {
    if (std::popcount(used) == in.k() * in.team_size) optimum = std::max(optimum, best[used]);
  }
  return optimum;
}

// Large enough for the solver's core search.
TEST(SetPacking, MatchesDynamicProgrammingOnMediumProblems) {
  struct Shape {
    int robots, targets, team_size;
  };
  // Balanced, short of robots, and robots to spare (where per-target dominance prunes).
  const Shape shapes[] = {{16, 16, 1}, {16, 4, 1}, {16, 8, 2}, {15, 9, 2}, {16, 6, 2},
                          {16, 3, 2},  {15, 5, 3}, {16, 4, 3}, {16, 2, 3}};
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 54; ++trial) {
    const Shape& shape = shapes[trial % std::size(shapes)];
    const Instance in = tracking_instance(shape.robots, shape.targets, shape.team_size, rng,
                                          trial % 3 == 2 ? 0.25 : 0.0);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ": N=" << in.num_robots
                                      << " M=" << in.num_targets << " n=" << in.team_size);
    const SetPackingSolution s = mrtt::solve_set_packing(in.problem());
    expect_valid(in, s);
    EXPECT_TRUE(s.proven_optimal);
    EXPECT_NEAR(s.value, subset_dp(in), 1e-9);
    EXPECT_GE(mrtt::set_packing_lp_bound(in.problem()), s.value - 1e-9);
  }
}

TEST(SetPacking, TimeLimitedRunsReturnFeasiblePackingsAndValidBounds) {
  std::mt19937_64 rng(7);
  const Instance in = tracking_instance(60, 30, 2, rng);
  const SetPackingSolution exact = mrtt::solve_set_packing(in.problem());
  ASSERT_TRUE(exact.proven_optimal);
  EXPECT_LE(exact.value, mrtt::set_packing_lp_bound(in.problem()) + 1e-9);
  for (const double seconds : {1e-3, 0.3}) {
    SCOPED_TRACE(::testing::Message() << "time limit " << seconds);
    mrtt::SetPackingOptions options;
    options.time_limit_seconds = seconds;
    const SetPackingSolution s = mrtt::solve_set_packing(in.problem(), options);
    expect_valid(in, s);
    EXPECT_LE(s.value, exact.value + 1e-9);
    EXPECT_GE(s.bound, exact.value - 1e-9);
    EXPECT_GE(s.gap(), 0.0);
  }
}

// Debian's CBC has no thread support, so there threads is ignored; a threaded build may return
// another packing of equal weight.
TEST(SetPacking, RepeatsAndThreadsGiveTheSameOptimum) {
  std::mt19937_64 rng(11);
  const Instance in = tracking_instance(20, 10, 2, rng);
  const SetPackingSolution one = mrtt::solve_set_packing(in.problem());
  mrtt::SetPackingOptions options;
  options.threads = 2;
  const SetPackingSolution two = mrtt::solve_set_packing(in.problem(), options);
  expect_valid(in, two);
  EXPECT_TRUE(one.proven_optimal);
  EXPECT_TRUE(two.proven_optimal);
  EXPECT_NEAR(one.value, two.value, 1e-9);
  EXPECT_EQ(one.team_of_target, mrtt::solve_set_packing(in.problem()).team_of_target);
  EXPECT_LE(one.value, mrtt::set_packing_lp_bound(in.problem()) + 1e-9);
}

TEST(SetPacking, NothingToAssign) {
  const std::vector<int> members = {0, 1};
  const std::vector<double> weight = {1.0, 2.0};
  // One robot cannot form a team of two: K = 0.
  const SetPackingSolution s = mrtt::solve_set_packing({1, 2, 2, {}, {}});
  EXPECT_EQ(s.team_of_target, (std::vector<int>{-1, -1}));
  EXPECT_EQ(s.value, 0.0);
  EXPECT_TRUE(s.proven_optimal);
  EXPECT_EQ(mrtt::set_packing_lp_bound({3, 0, 2, members, {}}), 0.0);
  // Robots exist but no team was offered: the input has no packing, not the solver's failure.
  EXPECT_THROW(mrtt::solve_set_packing({2, 2, 2, {}, {}}), mrtt::InvalidInput);
  // Two targets need two disjoint teams, only one team exists.
  EXPECT_THROW(mrtt::solve_set_packing({4, 2, 2, members, weight}), mrtt::InvalidInput);
}

TEST(SetPacking, InvalidInputThrows) {
  const std::vector<int> members = {0, 1, 1, 2};
  const std::vector<double> weight = {1.0, 2.0, 3.0, 4.0};
  const auto solve = [](const SetPackingProblem& p) { return mrtt::solve_set_packing(p); };
  EXPECT_NO_THROW(solve({3, 2, 2, members, weight}));
  EXPECT_THROW(solve({3, 2, 0, members, weight}), mrtt::InvalidInput);
  EXPECT_THROW(solve({-1, 2, 2, members, weight}), mrtt::InvalidInput);
  EXPECT_THROW(solve({3, 2, 3, members, weight}), mrtt::InvalidInput);  // 4 % 3 != 0
  EXPECT_THROW(solve({3, 3, 2, members, weight}), mrtt::InvalidInput);  // weight size
  EXPECT_THROW(solve({2, 2, 2, members, weight}), mrtt::InvalidInput);  // robot 2 ≥ N
  const std::vector<int> negative = {0, -1, 1, 2};
  EXPECT_THROW(solve({3, 2, 2, negative, weight}), mrtt::InvalidInput);
  const std::vector<int> repeated = {0, 0, 1, 2};
  EXPECT_THROW(solve({3, 2, 2, repeated, weight}), mrtt::InvalidInput);
  const std::vector<double> nan = {1.0, NAN, 3.0, 4.0};
  EXPECT_THROW(solve({3, 2, 2, members, nan}), mrtt::InvalidInput);
  EXPECT_THROW(mrtt::set_packing_lp_bound({3, 3, 2, members, weight}), mrtt::InvalidInput);
  mrtt::SetPackingOptions options;
  options.threads = 0;
  EXPECT_THROW(mrtt::solve_set_packing({3, 2, 2, members, weight}, options),
               mrtt::InvalidInput);
  for (const double seconds : {-1.0, 0.0, std::numeric_limits<double>::quiet_NaN()}) {  // none means no limit; a given one must be > 0
    options = {};
    options.time_limit_seconds = seconds;
    try {
      mrtt::solve_set_packing({3, 2, 2, members, weight}, options);
      ADD_FAILURE() << "accepted a time limit of " << seconds;
    } catch (const mrtt::InvalidInput& error) {
      EXPECT_EQ(error.where(), "time_limit_seconds");
    }
  }
}

}  // namespace
