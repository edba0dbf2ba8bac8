#include "mrtt/solve/solve.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <limits>
#include <thread>
#include <tuple>

#include <stop_token>

#include "mrtt/assign/exhaustive.hpp"
#include "mrtt/assign/greedy.hpp"
#include "mrtt/assign/set_packing.hpp"
#include "mrtt/error.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/resilient/resilient_assignment.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "mrtt/assign/bounds.hpp"
#include "mrtt/quality/sparse_quality_table.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Solve, AlgorithmNamesRoundTrip) {
  for (Algorithm a : all_algorithms()) EXPECT_EQ(parse_algorithm(to_string(a)), a);
  EXPECT_FALSE(parse_algorithm("all"));
  EXPECT_FALSE(parse_algorithm("hungarian"));
}

TEST(Solve, SolveAllRunsEveryAlgorithmAndOrdersThem) {
  std::mt19937_64 rng(81);
  const Instance instance = test::random_test_instance(rng, 7, 3, 2);
  const std::vector<AlgorithmRun> runs = solve_all(instance, {.threads = 2});
  ASSERT_EQ(runs.size(), centralized_algorithms().size());
  std::map<Algorithm, double> value;
  for (const AlgorithmRun& run : runs) {
    ASSERT_TRUE(run.result) << to_string(run.algorithm) << ": " << run.skipped;
    EXPECT_EQ(run.result->assignment.algorithm, run.algorithm);
    EXPECT_GE(run.result->assignment.seconds, 0.0);
    value[run.algorithm] = run.result->assignment.value;
    // solve() on its own gives the same value.
    EXPECT_DOUBLE_EQ(solve(instance, {.algorithm = run.algorithm}).assignment.value, run.result->assignment.value);
  }
  const double tolerance = 1e-9;
  EXPECT_NEAR(value[Algorithm::optimal], value[Algorithm::exhaustive], tolerance);
  EXPECT_GE(value[Algorithm::lp_bound], value[Algorithm::optimal] - tolerance);
  EXPECT_GE(value[Algorithm::relaxed_hungarian], value[Algorithm::optimal] - tolerance);
  EXPECT_GE(value[Algorithm::optimal], value[Algorithm::greedy] - tolerance);
  EXPECT_GE(value[Algorithm::optimal], value[Algorithm::random] - tolerance);
}

TEST(Solve, SolveAllSkipsWhatDoesNotFit) {
  std::mt19937_64 rng(82);
  const Instance instance = test::random_test_instance(rng, 10, 5, 2);
  const std::vector<AlgorithmRun> runs = solve_all(instance, {.max_combinations = 10});
  const auto exhaustive = std::find_if(runs.begin(), runs.end(), [](const auto& r) { return r.algorithm == Algorithm::exhaustive; });
  ASSERT_NE(exhaustive, runs.end());
  EXPECT_FALSE(exhaustive->result);
  EXPECT_NE(exhaustive->skipped.find("above the limit of 10"), std::string::npos) << exhaustive->skipped;
  EXPECT_EQ(exhaustive->skipped.find("--"), std::string::npos) << "names a CLI flag: " << exhaustive->skipped;
  for (const AlgorithmRun& run : runs)
    if (run.algorithm != Algorithm::exhaustive) {
      EXPECT_TRUE(run.result);
    }
}

TEST(Solve, SolveAllRunsGreedyOptimalAndBothBoundsOnTheSparseTableWhenItIsChosen) {
  const Instance instance = random_instance(
      {.robots = 40, .targets = 20, .team_size = 2, .seed = 2, .robot_density = 0.00625, .max_range = 15.0});
  const auto sparse_runs = [](Algorithm a) {
    return a == Algorithm::greedy || a == Algorithm::optimal || a == Algorithm::lp_bound || a == Algorithm::relaxed_hungarian;
  };
  const std::vector<AlgorithmRun> dense = solve_all(instance, {.quality_table = TableKind::dense});
  for (const std::optional<TableKind> kind : {std::optional<TableKind>{}, std::optional{TableKind::sparse}}) {
    const std::vector<AlgorithmRun> runs = solve_all(instance, {.quality_table = kind});
    ASSERT_EQ(runs.size(), dense.size());
    for (std::size_t i = 0; i < runs.size(); ++i) {
      ASSERT_EQ(runs[i].result.has_value(), dense[i].result.has_value()) << to_string(runs[i].algorithm);
      if (!runs[i].result) continue;
      EXPECT_EQ(runs[i].result->assignment.table_kind, sparse_runs(runs[i].algorithm) ? TableKind::sparse : TableKind::dense)
          << to_string(runs[i].algorithm);
      EXPECT_NEAR(runs[i].result->assignment.value, dense[i].result->assignment.value, 1e-9 * (1 + dense[i].result->assignment.value))
          << to_string(runs[i].algorithm);
      if (sparse_runs(runs[i].algorithm)) {  // what solve() gives for the same choice
        EXPECT_EQ(runs[i].result->assignment.value, solve(instance, {.algorithm = runs[i].algorithm, .quality_table = kind}).assignment.value);
      }
    }
  }
}

TEST(Solve, ExhaustiveRefusesWithTheNumbersOfTheLimit) {
  std::mt19937_64 rng(83);
  const Instance instance = test::random_test_instance(rng, 6, 3, 2);
  try {
    solve(instance, {.algorithm = Algorithm::exhaustive, .max_combinations = 10});
    FAIL() << "exhaustive ran above its limit";
  } catch (const LimitExceeded& refusal) {
    EXPECT_EQ(refusal.kind(), Limit::assignments);
    EXPECT_EQ(refusal.needed(), count_assignments(6, 3, 2));
    EXPECT_EQ(refusal.limit(), 10.0);
  }
}

// Issue 30: a NaN limit switched the guard `count > limit` off (exhaustive ran 8·10¹⁰
// assignments), and 0 or a negative were taken too. Every limit, whichever algorithm runs.
TEST(Solve, EveryCountLimitMustBeANumberAboveZero) {
  std::mt19937_64 rng(87);
  const Instance instance = test::random_test_instance(rng, 6, 3, 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {nan, -5.0, 0.0})
    for (const Algorithm algorithm : {Algorithm::greedy, Algorithm::exhaustive, Algorithm::backup_greedy}) {
      SCOPED_TRACE(std::string(to_string(algorithm)) + " with a limit of " + std::to_string(bad));
      const auto where = [&](SolveOptions options) {
        options.algorithm = algorithm;
        options.attacks = 1;
        try {
          solve(instance, options);
        } catch (const InvalidInput& error) {
          return error.where();
        }
        return std::string("accepted");
      };
      EXPECT_EQ(where({.max_combinations = bad}), "max_combinations");
      EXPECT_EQ(where({.max_evaluations = bad}), "max_evaluations");
      EXPECT_EQ(where({.max_removal_sets = bad}), "max_removal_sets");
    }
  const QualityTable table = build_quality_table(instance);
  EXPECT_THROW(exhaustive(table, nan), InvalidInput);
  EXPECT_THROW(robust_value(instance, {greedy(table)}, 1, nan), InvalidInput);
  EXPECT_THROW(evaluate_robustness(instance, {greedy(table)}, 1, nan), InvalidInput);
  EXPECT_THROW(robust_optimal(instance, 1, {.max_evaluations = nan}), InvalidInput);
  const double inf = std::numeric_limits<double>::infinity();  // no limit
  EXPECT_NO_THROW(solve(instance, {.algorithm = Algorithm::exhaustive, .max_combinations = inf}));
}

// Issue 30: SIGTERM waited for a trial's exhaustive search (more than 10 minutes). Every long
// part checks the stop request and throws Stopped.
TEST(Solve, ARequestedStopEndsEveryLongCall) {
  std::stop_source source;
  source.request_stop();
  const std::stop_token stop = source.get_token();
  // 16 robots in pairs on 8 targets: 8·10¹⁰ assignments, a brute force over C(40, 10) removal
  // sets, resilient searches over 25 spares: each hours or minutes without the check.
  const Instance pairs = random_instance({.robots = 16, .targets = 8, .team_size = 2, .seed = 3});
  EXPECT_THROW(solve(pairs, {.algorithm = Algorithm::exhaustive, .max_combinations = 1e300, .stop = stop}), Stopped);
  const Instance spares = random_instance({.robots = 40, .targets = 5, .team_size = 3, .seed = 3});
  for (const Algorithm algorithm : {Algorithm::resilient_greedy, Algorithm::backup_greedy, Algorithm::robust_local_search})
    EXPECT_THROW(solve(spares, {.algorithm = algorithm, .attacks = 10, .max_evaluations = 1e300, .stop = stop}), Stopped)
        << to_string(algorithm);
  EXPECT_THROW(solve(spares, {.attacks = 10, .max_removal_sets = 1e300, .stop = stop}), Stopped);
  const Instance few = random_instance({.robots = 6, .targets = 2, .team_size = 2, .seed = 3});
  EXPECT_THROW(solve(few, {.algorithm = Algorithm::robust_optimal, .attacks = 2, .stop = stop}), Stopped);
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction})
    EXPECT_THROW(solve(few, {.algorithm = algorithm, .stop = stop}), Stopped) << to_string(algorithm);
  EXPECT_NO_THROW(solve(few, {.stop = stop}));  // greedy is not a long call
}

// Only refusals are skipped: an invalid option is an error of the whole call.
TEST(Solve, SolveAllReportsInvalidOptionsInsteadOfSkipping) {
  std::mt19937_64 rng(84);
  const Instance instance = test::random_test_instance(rng, 6, 3, 2);
  EXPECT_THROW(solve_all(instance, {.time_limit_seconds = 0.0}), InvalidInput);
  EXPECT_THROW(solve_all(instance, {.threads = 0}), InvalidInput);
  EXPECT_THROW(solve(instance, {.threads = max_threads + 1}), InvalidInput);
  EXPECT_NO_THROW(solve(instance, {.threads = max_threads}));
}

// One meaning everywhere: no time limit is "none"; a given one must be positive.
TEST(Solve, TimeLimitMustBePositiveWhenGiven) {
  std::mt19937_64 rng(85);
  const Instance instance = test::random_test_instance(rng, 6, 3, 2);
  for (const double seconds : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
    for (const Algorithm algorithm : {Algorithm::optimal, Algorithm::greedy}) {
      try {
        solve(instance, {.algorithm = algorithm, .time_limit_seconds = seconds});
        ADD_FAILURE() << to_string(algorithm) << " accepted a time limit of " << seconds;
      } catch (const InvalidInput& error) {
        EXPECT_EQ(error.where(), "time_limit_seconds");
      }
    }
  const Assignment unlimited = solve(instance, {.algorithm = Algorithm::optimal}).assignment;
  EXPECT_EQ(unlimited.status, AssignmentStatus::proven_optimal);
  EXPECT_NEAR(solve(instance, {.algorithm = Algorithm::optimal, .time_limit_seconds = 60.0}).assignment.value, unlimited.value,
              1e-9);
}

// With attacks, every feasible plan reports its worst case; the resilient algorithms are
// dispatched by name, plan for the attacks, and do not run by default.
TEST(Solve, AttacksAreEvaluatedForEveryAlgorithmAndPlannedForByTheResilientOnes) {
  std::mt19937_64 rng(86);
  const Instance instance = test::random_test_instance(rng, 7, 2, 2);
  const QualityTable table = build_quality_table(instance);
  const SolveResult greedy_plan = solve(instance, {.attacks = 2});
  ASSERT_TRUE(greedy_plan.robustness);
  EXPECT_EQ(greedy_plan.robustness->attacks, 2);
  EXPECT_TRUE(greedy_plan.robustness->attack_exact);
  const Attack worst = robust_value(instance, {greedy_plan.assignment}, 2);
  EXPECT_EQ(greedy_plan.robustness->robust_value, worst.value);
  EXPECT_EQ(greedy_plan.robustness->attack, worst.robots);
  EXPECT_FALSE(solve(instance).robustness);
  EXPECT_FALSE(solve(instance, {.algorithm = Algorithm::lp_bound, .attacks = 2}).robustness);  // a bound, no plan

  const SolveResult resilient = solve(instance, {.algorithm = Algorithm::resilient_greedy, .attacks = 2});
  EXPECT_EQ(resilient.backups.size(), resilient_greedy(instance, table, 2).backups.size());
  EXPECT_EQ(resilient.assignment.value, resilient_greedy(instance, table, 2).assignment.value);
  EXPECT_EQ(solve(instance, {.algorithm = Algorithm::robust_optimal, .attacks = 1}).assignment.value,
            robust_optimal(instance, 1).assignment.value);
  EXPECT_THROW(solve(instance, {.algorithm = Algorithm::robust_optimal, .attacks = 1, .max_evaluations = 10}), LimitExceeded);
  const SolveResult bounded = solve(instance, {.attacks = 2, .max_removal_sets = 5});
  EXPECT_FALSE(bounded.robustness->attack_exact);
  EXPECT_EQ(bounded.robustness->robust_value, greedy_attack(instance, {bounded.assignment}, 2).value);
  try {
    solve(instance, {.attacks = -1});
    ADD_FAILURE() << "negative attacks accepted";
  } catch (const InvalidInput& error) {
    EXPECT_EQ(error.where(), "attacks");
  }
  for (const AlgorithmRun& run : solve_all(instance)) EXPECT_FALSE(is_resilient(run.algorithm));
}

/// What a plan decides: its value, and each team's target, robots, actions and quality.
auto decisions(const Assignment& plan) {
  std::vector<std::tuple<int, std::vector<int>, std::vector<int>, double>> teams;
  for (const TeamAssignment& t : plan.teams) teams.emplace_back(t.target, t.robots, t.actions, t.quality);
  return std::pair{plan.value, teams};
}

TEST(Solve, AForkedChildSolvesOnFreshThreadsAndExits) {
  std::mt19937_64 rng(6);
  const Instance instance = test::random_test_instance(rng, 30, 10, 2);
  const auto expected = decisions(solve(instance, {.threads = 4}).assignment);  // the pool's helpers run in the parent
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(20);  // a hang (helpers inherited as if they ran, or a join at exit) ends the child by SIGALRM
    std::exit(decisions(solve(instance, {.threads = 4}).assignment) == expected ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "child ended by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

TEST(Solve, ConsecutiveCallsOnOtherInstancesGiveWhatAFreshTableGives) {
  // solve() rebuilds the previous call's table in place: larger, smaller and other team sizes in turn.
  std::mt19937_64 rng(5);
  for (const auto& [robots, targets, team_size] :
       {std::tuple{9, 5, 2}, std::tuple{4, 2, 1}, std::tuple{12, 6, 3}, std::tuple{6, 3, 2}, std::tuple{10, 10, 1}}) {
    const Instance instance = test::random_test_instance(rng, robots, targets, team_size);
    for (int threads : {1, 2})
      EXPECT_EQ(decisions(solve(instance, {.threads = threads}).assignment), decisions(greedy(build_quality_table(instance))));
  }
}

TEST(Solve, ConcurrentCallersShareTheThreadPoolAndGetTheOneThreadResult) {
  std::mt19937_64 rng(6);
  const Instance instance = test::random_test_instance(rng, 14, 7, 2);
  const Assignment expected = solve(instance).assignment;
  std::vector<Assignment> results(4);
  std::vector<std::thread> callers;
  for (Assignment& result : results)
    callers.emplace_back([&] {
      for (int call = 0; call < 5; ++call) result = solve(instance, {.threads = 3}).assignment;
    });
  for (std::thread& caller : callers) caller.join();
  for (const Assignment& result : results) EXPECT_EQ(decisions(result), decisions(expected));
}

TEST(SparseSolve, ChoosesTheSparseTableOnlyWhenEveryRobotHasARangeAndItIsSmaller) {
  RandomInstanceOptions options{.robots = 60, .targets = 30, .team_size = 2, .seed = 3, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0};
  Instance instance = random_instance(options);
  for (const Algorithm algorithm : {Algorithm::greedy, Algorithm::optimal, Algorithm::lp_bound, Algorithm::relaxed_hungarian}) {
    const Assignment automatic = solve(instance, {.algorithm = algorithm}).assignment;
    const Assignment dense = solve(instance, {.algorithm = algorithm, .quality_table = TableKind::dense}).assignment;
    EXPECT_EQ(automatic.table_kind, TableKind::sparse);
    EXPECT_EQ(dense.table_kind, TableKind::dense);
    EXPECT_NEAR(automatic.value, dense.value, 1e-9 * (1 + dense.value)) << to_string(algorithm);
    EXPECT_EQ(automatic.uncovered_reasons, dense.uncovered_reasons);
  }
  // A short range leaves about half the targets out of every robot's reach.
  const Instance short_range = random_instance({.robots = 100, .targets = 60, .seed = 5, .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 6.0});
  const Assignment sparse = solve(short_range).assignment,
                   dense = solve(short_range, {.quality_table = TableKind::dense}).assignment;
  EXPECT_EQ(sparse.table_kind, TableKind::sparse);
  EXPECT_GT(sparse.uncovered_reasons.size(), 10u);
  EXPECT_EQ(sparse.uncovered_reasons, dense.uncovered_reasons);
  EXPECT_EQ(test::teams_of(sparse), test::teams_of(dense));
  EXPECT_EQ(solve(instance, {.algorithm = Algorithm::resilient_greedy}).assignment.table_kind, TableKind::dense);
  EXPECT_THROW(solve(instance, {.algorithm = Algorithm::random, .quality_table = TableKind::sparse}), InvalidInput);
  instance.robots[7].max_range = std::numeric_limits<double>::infinity();  // one robot sees everything
  EXPECT_EQ(solve(instance).assignment.table_kind, TableKind::dense);
  EXPECT_EQ(solve(instance, {.quality_table = TableKind::sparse}).assignment.value, solve(instance).assignment.value);
}

TEST(SparseSolve, SolveAllSkipsOnlyTheAlgorithmsOfARefusedSparseTable) {
  const Instance instance = random_instance({.robots = 60, .targets = 30, .team_size = 2, .seed = 3,
                                             .robot_density = 1000.0 / (400.0 * 400.0), .max_range = 15.0});
  const ReachLists reach = reach_lists(instance);
  const auto needed = [](const auto& request) {
    try {
      request();
    } catch (const LimitExceeded& refusal) {
      return refusal.needed();
    }
    return 0.0;
  };
  const double table_bytes = needed([&] { build_sparse_quality_table(instance, reach, {.max_bytes = 1}); });
  const double bound_bytes = needed([&] { relaxed_hungarian(instance, reach, 1, 1); });
  ASSERT_GT(bound_bytes, 0.0);
  ASSERT_LT(bound_bytes, table_bytes);
  const Algorithm algorithms[] = {Algorithm::greedy, Algorithm::relaxed_hungarian, Algorithm::optimal};
  const std::vector<AlgorithmRun> runs =
      solve_all(instance, {.max_memory_bytes = static_cast<std::size_t>(std::ceil(bound_bytes)), .quality_table = TableKind::sparse}, algorithms);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_FALSE(runs[0].result);
  EXPECT_NE(runs[0].skipped.find("sparse quality table"), std::string::npos) << runs[0].skipped;
  ASSERT_TRUE(runs[1].result);
  EXPECT_EQ(runs[1].result->assignment.value, relaxed_hungarian(instance, reach).value);
  EXPECT_FALSE(runs[2].result);
  EXPECT_EQ(runs[2].skipped, runs[0].skipped);
}

}  // namespace
}  // namespace mrtt
