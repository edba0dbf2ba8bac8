// The closed loop: one step checked against the formulas it wires together, determinism, the
// paper's qualitative behaviour, the idle policy, and failures with resilient reassignment.
#include "mrtt/format/scenario_yaml.hpp"
#include "mrtt/sim/simulator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <set>

#include "mrtt/solve/solve.hpp"
#include "mrtt/error.hpp"
#include "mrtt/report/simulation_files.hpp"
#include "mrtt/tracking/gospa.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/tracking/search_policy.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

Scenario shipped(std::string_view name, const ScenarioOverrides& overrides = {}) {
  const auto yaml = builtin_scenario(name);
  if (!yaml) throw std::runtime_error("no shipped scenario " + std::string(name));
  return parse_scenario(*yaml, std::string(name), overrides);
}

/// The instance the loop should plan on at the step after `state`: current poses of the given
/// robots, every estimate predicted with the target's model.
Instance expected_instance(const Scenario& s, const StepRecord& state, const std::vector<int>& up) {
  Instance instance = planning_instance(s);
  instance.robots.clear();
  for (const int i : up) {
    RobotSpec robot = s.fleet.robots[static_cast<std::size_t>(i)];
    robot.pose = state.robots[static_cast<std::size_t>(i)].pose;
    instance.robots.push_back(robot);
  }
  for (std::size_t j = 0; j < s.world.targets.size(); ++j)
    instance.targets.push_back(predict(state.targets[j].estimate, s.world.targets[j].motion, s.dt, s.world.targets[j].process_noise));
  return instance;
}

std::vector<int> all_robots(const Scenario& s) {
  std::vector<int> robots(s.fleet.robots.size());
  std::iota(robots.begin(), robots.end(), 0);
  return robots;
}

/// Mean over steps [from, to) of the mean covariance trace.
double mean_trace(const SimulationResult& result, std::size_t from, std::size_t to) {
  double sum = 0.0;
  for (std::size_t k = from; k < to; ++k) sum += mean_covariance_trace(result.steps[k]);
  return sum / static_cast<double>(to - from);
}

TEST(Simulator, StepZeroIsTheInitialState) {
  const Scenario s = shipped("paper-sufficient");
  const Simulator simulator(s);
  const StepRecord& start = simulator.current();
  EXPECT_EQ(start.step, 0);
  ASSERT_EQ(start.robots.size(), s.fleet.robots.size());
  ASSERT_EQ(start.targets.size(), s.world.targets.size());
  for (std::size_t j = 0; j < s.world.targets.size(); ++j) {
    EXPECT_EQ(start.targets[j].truth, s.world.targets[j].position);
    EXPECT_EQ(start.targets[j].estimate.covariance, s.tracker.priors[j].covariance);
    EXPECT_TRUE(start.targets[j].robots.empty());
  }
  for (std::size_t i = 0; i < s.fleet.robots.size(); ++i) EXPECT_EQ(start.robots[i].pose.x, s.fleet.robots[i].pose.x);
}

TEST(Simulator, OneStepExecutesThePlanAndUpdatesLikeThePlanningModel) {
  const Scenario s = shipped("paper-limited");
  Simulator simulator(s);
  for (int warm = 0; warm < 5; ++warm) simulator.step();
  const StepRecord before = simulator.current();
  const Instance instance = expected_instance(s, before, all_robots(s));
  const Assignment plan = solve(instance, {.algorithm = Algorithm::greedy}).assignment;
  const StepRecord& after = simulator.step();

  EXPECT_EQ(after.step, 6);
  EXPECT_DOUBLE_EQ(after.time, 6 * s.dt);
  EXPECT_NEAR(after.planned_value, plan.value, 1e-12 * std::max(1.0, plan.value));
  ASSERT_EQ(plan.teams.size(), s.world.targets.size()) << "six robots form three pairs";
  for (const TeamAssignment& team : plan.teams) {
    const TargetRecord& target = after.targets[static_cast<std::size_t>(team.target)];
    EXPECT_EQ(target.robots, team.robots);
    for (std::size_t k = 0; k < team.robots.size(); ++k) {
      const RobotRecord& robot = after.robots[static_cast<std::size_t>(team.robots[k])];
      EXPECT_EQ(robot.status, RobotStatus::assigned);
      EXPECT_EQ(robot.action, team.actions[k]);
      EXPECT_EQ(robot.target, team.target);
      const Pose expected = pose_after_action(instance, team.robots[k], team.actions[k]);
      EXPECT_DOUBLE_EQ(robot.pose.x, expected.x);
      EXPECT_DOUBLE_EQ(robot.pose.y, expected.y);
      EXPECT_DOUBLE_EQ(robot.pose.theta, expected.theta);
    }
    // The EKF evaluates its Jacobians and noise at the prior mean, so its covariance is the
    // planning model's posterior whatever the measurement was.
    const Eigen::Matrix2d planned = test::planned_posterior(instance, team.target, team.robots, team.actions);
    EXPECT_TRUE(target.estimate.covariance.isApprox(planned, 1e-9)) << "target " << team.target;
    EXPECT_NE(target.estimate.mean, instance.targets[static_cast<std::size_t>(team.target)].mean) << "measured";
  }
}

TEST(Simulator, RobotsWithoutATeamTakeTheirBestSingleRobotAction) {
  Scenario s = shipped("paper-sufficient", {.steps = 3});
  s.fleet.robots.push_back({.pose = {10.0, 10.0, 0.3}, .sensor = SensorKind::range_bearing});  // a fifth robot: one idle
  Simulator simulator(s);
  const StepRecord before = simulator.current();
  const Instance instance = expected_instance(s, before, all_robots(s));
  const StepRecord& after = simulator.step();
  const auto idle = std::find_if(after.robots.begin(), after.robots.end(),
                                 [](const RobotRecord& r) { return r.status == RobotStatus::idle; });
  ASSERT_NE(idle, after.robots.end());
  EXPECT_EQ(std::count_if(after.robots.begin(), after.robots.end(), [](const RobotRecord& r) { return r.status == RobotStatus::idle; }), 1);
  const int robot = static_cast<int>(idle - after.robots.begin());
  EXPECT_EQ(idle->target, -1);
  double best = -1.0;
  int best_action = -1;
  for (int a = 0; a < static_cast<int>(s.fleet.actions.size()); ++a)
    for (int j = 0; j < static_cast<int>(s.world.targets.size()); ++j) {
      const double q = team_quality(instance, j, std::span(&robot, 1), std::span(&a, 1));
      if (q > best) best = q, best_action = a;
    }
  EXPECT_EQ(idle->action, best_action);
  EXPECT_DOUBLE_EQ(idle->pose.x, pose_after_action(instance, robot, best_action).x);
  for (const TargetRecord& target : after.targets)
    EXPECT_EQ(std::count(target.robots.begin(), target.robots.end(), robot), 0);
}

TEST(Simulator, IdleRobotsSearchTheMapAndTheMapFollowsEachStep) {
  // Three known targets, seven to find, births: the idle robots take the search policy's actions
  // on the map as it stood, and after the step the map is the previous one with the births'
  // mass (the world's process, then the map's own rate), every robot's look and the newly
  // confirmed tracks' cells emptied, in that order. No find value: only the idle robots search.
  Scenario s = shipped("search", {.steps = 40});
  s.world.births = BirthProcess{.rate = 0.2, .low = {5.0, 5.0}, .high = {35.0, 30.0}};
  s.search->find_value = 0.0;
  s.search->birth_rate = 0.05;
  Simulator simulator(s);
  SearchMap map(s.world.width, s.world.height, *s.search, s.world.detection);
  ASSERT_TRUE(simulator.current().search);
  EXPECT_EQ(simulator.current().search->mass, map.total());
  std::set<int> confirmed;
  for (const TrackRecord& t : simulator.current().detection->tracks) confirmed.insert(t.track.id);
  int searched = 0;
  while (!simulator.done()) {
    const StepRecord before = simulator.current();
    const StepRecord& after = simulator.step();
    std::vector<int> idle;
    for (int i = 0; i < static_cast<int>(after.robots.size()); ++i)
      if (after.robots[static_cast<std::size_t>(i)].status == RobotStatus::idle) idle.push_back(i);
    if (!idle.empty()) {
      Instance instance = planning_instance(s);
      for (std::size_t i = 0; i < instance.robots.size(); ++i) instance.robots[i].pose = before.robots[i].pose;
      const std::vector<int> actions = search_actions(instance, idle, map, {});
      for (std::size_t k = 0; k < idle.size(); ++k)
        EXPECT_EQ(after.robots[static_cast<std::size_t>(idle[k])].action, actions[k]) << "step " << after.step << ", robot " << idle[k];
      searched += static_cast<int>(idle.size());
    }
    map.add(s.world.births->low, s.world.births->high, s.world.births->rate * s.dt);
    map.add({0.0, 0.0}, {s.world.width, s.world.height}, 0.05 * s.dt);
    for (std::size_t i = 0; i < after.robots.size(); ++i) map.observe(after.robots[i].pose, sensing_region(s, static_cast<int>(i)));
    for (const TrackRecord& t : after.detection->tracks)
      if (t.track.status == TrackStatus::confirmed && confirmed.insert(t.track.id).second) map.remove_found(t.track.estimate);
    ASSERT_TRUE(after.search);
    ASSERT_EQ(after.search->cells.size(), map.masses().size());
    EXPECT_EQ(after.search->mass, map.total()) << "step " << after.step;
    for (std::size_t c = 0; c < map.masses().size(); ++c) ASSERT_EQ(after.search->cells[c], static_cast<float>(map.masses()[c]));
  }
  EXPECT_GT(searched, 40);  // the idle robots were searching most of the time
}

TEST(Simulator, WithoutASearchMapTheIdlePolicyIsUnchanged) {
  Scenario s = shipped("search", {.steps = 10});
  s.search.reset();
  const SimulationResult result = simulate(s);
  for (const StepRecord& step : result.steps) EXPECT_FALSE(step.search);
  EXPECT_EQ(steps_csv(result).find("search_mass"), std::string::npos);
  EXPECT_EQ(summary_json(result, {}).find("undiscovered_targets"), std::string::npos);
  s.search = SearchSettings{};
  EXPECT_NE(steps_csv(simulate(s)).find(",search_mass\n"), std::string::npos);
}

TEST(Simulator, SearchFiguresCountTheTargetsNotKnownAtTheStart) {
  const SimulationResult result = simulate(shipped("search"));
  const SimulationSummary summary = summarize(result);
  // Five hidden at t = 0 and two born later; the three known ones are not counted.
  EXPECT_EQ(summary.undiscovered, 7);
  EXPECT_LE(summary.discovered, summary.undiscovered);
  EXPECT_LE(summary.detection_delays.size(), static_cast<std::size_t>(summary.undiscovered));
  EXPECT_GE(summary.detection_delays.size(), 5u);
  for (const double delay : summary.detection_delays) EXPECT_GE(delay, 0.0);
  // The summarizer (what --trials keeps) gives the same figures.
  SimulationSummarizer summarizer(result.scenario, result.scenario.steps);
  for (const StepRecord& step : result.steps) summarizer.add(step);
  EXPECT_EQ(summarizer.summary().detection_delays, summary.detection_delays);
  EXPECT_EQ(summarizer.summary().discovered, summary.discovered);
}

TEST(Simulator, TargetsWithoutATeamAreOnlyPredicted) {
  Scenario s = shipped("paper-sufficient", {.steps = 3});
  s.fleet.robots.pop_back();  // three robots for four targets
  Simulator simulator(s);
  const StepRecord before = simulator.current();
  const Instance instance = expected_instance(s, before, all_robots(s));
  const StepRecord& after = simulator.step();
  int uncovered = 0;
  for (std::size_t j = 0; j < after.targets.size(); ++j) {
    if (!after.targets[j].robots.empty()) continue;
    ++uncovered;
    EXPECT_EQ(after.targets[j].estimate.mean, instance.targets[j].mean);
    EXPECT_EQ(after.targets[j].estimate.covariance, instance.targets[j].covariance);
    EXPECT_GT(after.targets[j].estimate.covariance.trace(), before.targets[j].estimate.covariance.trace());
  }
  EXPECT_EQ(uncovered, 1);
}

TEST(Simulator, SameSeedGivesIdenticalStepsWhateverTheThreadCount) {
  for (const std::string_view name : {"paper-limited", "mixed-sensors"}) {
    const Scenario s = shipped(name, {.steps = 60});
    const std::string one = steps_csv(simulate(s, {.execution = {.threads = 1}}));
    EXPECT_EQ(one, steps_csv(simulate(s, {.execution = {.threads = 2}}))) << name;
    EXPECT_EQ(one, steps_csv(simulate(s, {.execution = {.threads = 1}}))) << name;
    EXPECT_NE(one, steps_csv(simulate(shipped(name, {.seed = s.seed + 1, .steps = 60})))) << name << ": the seed matters";
  }
}

TEST(Simulator, GivingOneTargetItsInitialErrorLeavesEveryOtherDrawAsItWas) {
  const Scenario drawn = shipped("paper-limited", {.steps = 20});
  Scenario given = drawn;
  given.tracker.priors[0].error = Eigen::Vector2d(0.5, -0.25);
  const SimulationResult a = simulate(drawn), b = simulate(given);
  EXPECT_EQ(b.steps[0].targets[0].estimate.mean, given.world.targets[0].position + *given.tracker.priors[0].error);
  for (std::size_t j = 1; j < drawn.world.targets.size(); ++j)
    EXPECT_EQ(a.steps[0].targets[j].estimate.mean, b.steps[0].targets[j].estimate.mean) << "target " << j;
  for (std::size_t k = 0; k < a.steps.size(); ++k)
    for (std::size_t j = 0; j < drawn.world.targets.size(); ++j)
      EXPECT_EQ(a.steps[k].targets[j].truth, b.steps[k].targets[j].truth) << "the truth's noise, step " << k;
}

TEST(Simulator, PaperScenariosTrackWellAndGreedyBeatsRandom) {
  for (const std::string_view name : {"paper-sufficient", "paper-limited"}) {
    const Scenario s = shipped(name);
    const SimulationResult greedy = simulate(s);
    ASSERT_EQ(greedy.steps.size(), static_cast<std::size_t>(s.steps) + 1);
    const double initial = mean_covariance_trace(greedy.steps[0]);
    const double second_half = mean_trace(greedy, greedy.steps.size() / 2, greedy.steps.size());
    EXPECT_LT(second_half, 0.1 * initial) << name;
    const SimulationResult random = simulate(shipped(name, {.algorithm = Algorithm::random}));
    EXPECT_LT(summarize(greedy).mean_error, summarize(random).mean_error) << name;
    EXPECT_LT(summarize(greedy).mean_trace, summarize(random).mean_trace) << name;
  }
}

/// Per target, the fraction of steps 1..T in which some robot measured it.
std::vector<double> measured_fractions(const SimulationResult& result) {
  std::vector<double> fractions(result.scenario.world.targets.size(), 0.0);
  for (std::size_t k = 1; k < result.steps.size(); ++k)
    for (std::size_t j = 0; j < fractions.size(); ++j)
      fractions[j] += result.steps[k].targets[j].measured ? 1.0 / static_cast<double>(result.steps.size() - 1) : 0.0;
  return fractions;
}

TEST(Simulator, ATargetIsMeasuredWhenItsTruePositionIsInATeamMembersRegion) {
  for (const std::string_view name : {"limited-range", "cameras", "paper-limited"}) {
    const Scenario s = shipped(name, {.steps = 80});
    const SimulationResult run = simulate(s);
    int measured = 0, missed = 0;
    for (std::size_t k = 1; k < run.steps.size(); ++k)
      for (const TargetRecord& target : run.steps[k].targets) {
        const bool seen = std::any_of(target.robots.begin(), target.robots.end(), [&](int i) {
          return sensing_region(s, i).contains(run.steps[k].robots[static_cast<std::size_t>(i)].pose, target.truth);
        });
        EXPECT_EQ(target.measured, seen) << name << ", step " << k;
        measured += seen ? 1 : 0;
        missed += !seen && !target.robots.empty() ? 1 : 0;
      }
    if (name == "paper-limited") {
      EXPECT_EQ(missed, 0) << "without limits every team measures";
    }
    EXPECT_GT(measured, 0) << name;
  }
}

TEST(Simulator, WithSensingLimitsGreedyFindsAndKeepsEveryTargetBetterThanRandom) {
  for (const std::string_view name : {"limited-range", "cameras"}) {
    const SimulationResult greedy = simulate(shipped(name));
    const SimulationResult random = simulate(shipped(name, {.algorithm = Algorithm::random}));
    const std::vector<double> by_greedy = measured_fractions(greedy), by_random = measured_fractions(random);
    for (std::size_t j = 0; j < by_greedy.size(); ++j) {
      EXPECT_GT(by_greedy[j], by_random[j]) << name << ", target " << j;
      EXPECT_GT(by_greedy[j], 0.75) << name << ", target " << j << ": found and kept";
    }
    EXPECT_LT(summarize(greedy).mean_error, summarize(random).mean_error) << name;
  }
}

/// The mean over targets of tr(P) over steps [first, first + count).
double mean_trace(const SimulationResult& run, int first, int count) {
  double sum = 0.0;
  for (int k = first; k < first + count; ++k) sum += mean_covariance_trace(run.steps[static_cast<std::size_t>(k)]);
  return sum / count;
}

TEST(Simulator, AnAttackRemovesTheRobotsWhoseLossCostsThePlanMost) {
  const Scenario s = shipped("attack");
  ASSERT_EQ(s.world.adversarial_failures.size(), 1u);
  const int k = s.world.adversarial_failures[0].step, alpha = s.world.adversarial_failures[0].attacks;
  const SimulationResult run = simulate(s, {});
  const StepRecord& attacked = run.steps[static_cast<std::size_t>(k)];
  std::vector<int> failed;
  for (std::size_t i = 0; i < attacked.robots.size(); ++i)
    if (attacked.robots[i].status == RobotStatus::failed) failed.push_back(static_cast<int>(i));
  ASSERT_EQ(static_cast<int>(failed.size()), alpha);
  for (const RobotRecord& robot : run.steps[static_cast<std::size_t>(k - 1)].robots) EXPECT_NE(robot.status, RobotStatus::failed);
  // They were members of the step's plan (removing another robot would cost it nothing).
  std::vector<int> members;
  for (const TargetRecord& target : attacked.targets) members.insert(members.end(), target.robots.begin(), target.robots.end());
  for (int r : failed) EXPECT_NE(std::find(members.begin(), members.end(), r), members.end()) << "robot " << r;
  // Afterwards they stay down, and the others are replanned: every target covered by a pair again.
  for (std::size_t step = static_cast<std::size_t>(k); step < run.steps.size(); ++step) {
    for (int r : failed) EXPECT_EQ(run.steps[step].robots[static_cast<std::size_t>(r)].status, RobotStatus::failed);
    if (step == static_cast<std::size_t>(k)) continue;
    for (const TargetRecord& target : run.steps[step].targets) EXPECT_EQ(target.robots.size(), 2u);
  }
}

TEST(Simulator, ThroughTheAttackResilientGreedyTracksBetterThanGreedy) {
  const Scenario s = shipped("attack");
  const int k = s.world.adversarial_failures[0].step, ten_seconds = static_cast<int>(10.0 / s.dt);
  const SimulationResult greedy = simulate(s);
  const SimulationResult resilient = simulate(shipped("attack", {.algorithm = Algorithm::resilient_greedy}));
  EXPECT_LT(mean_trace(resilient, k, ten_seconds), mean_trace(greedy, k, ten_seconds));
  // Its backups measure: some target has more than a pair of robots, each of them measuring.
  bool backed_up = false;
  for (const TargetRecord& target : resilient.steps[static_cast<std::size_t>(k - 1)].targets)
    backed_up = backed_up || (target.robots.size() > 2 && target.measured);
  EXPECT_TRUE(backed_up);
}

TEST(Simulator, AMismatchedRandomWalkTrackerCostsAccuracy) {
  const Scenario own = shipped("paper-sufficient");
  Scenario mismatched = own;
  mismatched.tracker.motion = TrackerMotion::random_walk;
  EXPECT_LT(summarize(simulate(own)).mean_error, summarize(simulate(mismatched)).mean_error);
}

TEST(Simulator, FailedRobotsLeaveThePlanningAndTheOthersAreReassigned) {
  const Scenario s = shipped("failures");
  ASSERT_FALSE(s.world.failures.empty());
  const SimulationResult result = simulate(s);
  const auto down = [&](int robot, int step) {
    return std::any_of(s.world.failures.begin(), s.world.failures.end(), [&](const RobotFailure& f) {
      return f.robot == robot && f.step <= step && (!f.recover_step || step < *f.recover_step);
    });
  };
  bool saw_uncovered = false;
  for (std::size_t k = 1; k < result.steps.size(); ++k) {
    const StepRecord& step = result.steps[k];
    std::set<int> members;
    int up = 0;
    for (std::size_t i = 0; i < step.robots.size(); ++i) {
      const int robot = static_cast<int>(i);
      if (down(robot, step.step)) {
        EXPECT_EQ(step.robots[i].status, RobotStatus::failed) << "robot " << i << " step " << k;
        EXPECT_EQ(step.robots[i].pose.x, result.steps[k - 1].robots[i].pose.x) << "a failed robot stays";
      } else {
        ++up;
        EXPECT_NE(step.robots[i].status, RobotStatus::failed);
      }
    }
    int covered = 0;
    for (const TargetRecord& target : step.targets) {
      if (target.robots.empty()) continue;
      ++covered;
      EXPECT_EQ(static_cast<int>(target.robots.size()), s.tracker.team_size);
      for (const int r : target.robots) {
        EXPECT_FALSE(down(r, step.step)) << "robot " << r << " is down at step " << k;
        EXPECT_TRUE(members.insert(r).second) << "robot " << r << " in two teams";
      }
    }
    const int expected = std::min(static_cast<int>(s.world.targets.size()), up / s.tracker.team_size);
    EXPECT_EQ(covered, expected) << "step " << k;
    saw_uncovered = saw_uncovered || covered < static_cast<int>(s.world.targets.size());
    EXPECT_LT(mean_estimation_error(step), 1.5) << "step " << k << ": the error stays bounded";
  }
  EXPECT_TRUE(saw_uncovered) << "the scenario should have a step where robots do not suffice";
  // Once every robot is back, the covariance recovers to its pre-failure level.
  EXPECT_LT(mean_trace(result, result.steps.size() - 20, result.steps.size()), 2.0 * mean_trace(result, 40, 60));
}

TEST(Simulator, SummaryAveragesStepsOneToT) {
  const SimulationResult result = simulate(shipped("paper-sufficient", {.steps = 10}));
  const SimulationSummary summary = summarize(result);
  double trace = 0.0, error = 0.0, max_planning = 0.0;
  for (std::size_t k = 1; k < result.steps.size(); ++k) {
    trace += mean_covariance_trace(result.steps[k]) / 10.0;
    error += mean_estimation_error(result.steps[k]) / 10.0;
    max_planning = std::max(max_planning, result.steps[k].planning_seconds);
  }
  EXPECT_NEAR(summary.mean_trace, trace, 1e-12);
  EXPECT_NEAR(summary.mean_error, error, 1e-12);
  EXPECT_EQ(summary.final_trace, mean_covariance_trace(result.steps.back()));
  EXPECT_EQ(summary.max_planning_seconds, max_planning);
  EXPECT_LE(summary.median_planning_seconds, summary.max_planning_seconds);
}

TEST(Simulator, AStopRequestEndsTheRunAfterTheCurrentStep) {
  const Scenario s = shipped("paper-sufficient", {.steps = 50});
  const SimulationResult full = simulate(s);
  std::stop_source stop;
  const SimulationResult partial =
      simulate(s, {.execution = {.stop = stop.get_token()}, .progress = [&](int done, int) { if (done == 7) stop.request_stop(); }});
  ASSERT_EQ(partial.steps.size(), 8U);
  EXPECT_EQ(partial.steps_completed(), 7);
  EXPECT_EQ(full.steps_completed(), 50);
  EXPECT_EQ(steps_csv(partial), steps_csv({full.scenario, {full.steps.begin(), full.steps.begin() + 8}}));
}

// Issue 30, item 15: robust-optimal's refusal at a step lost every step before it.
TEST(Simulator, AStepThatFailsEndsTheRunAndTheStepsBeforeItAreKeptWhenAsked) {
  Scenario s = shipped("attack", {.steps = 5});
  s.tracker.algorithm = Algorithm::robust_optimal;
  const SimulationOptions limited{.execution = {.max_evaluations = 1.0}};  // every step of robust-optimal needs more
  EXPECT_THROW(simulate(s, limited), LimitExceeded);
  std::exception_ptr error;
  const SimulationResult partial = simulate(s, limited, &error);
  ASSERT_TRUE(error);
  EXPECT_THROW(std::rethrow_exception(error), LimitExceeded);
  EXPECT_EQ(partial.steps_completed(), 0);  // step 1 was refused: only the initial state
  // With the limit raised, the same run goes through.
  EXPECT_EQ(simulate(s, {.execution = {.max_evaluations = 1e9}}, &error).steps_completed(), 5);
}

TEST(Simulator, RefusesARunAboveTheMemoryLimitBeforeStarting) {
  const Scenario s = shipped("large", {.steps = 40});
  const std::size_t estimate = simulation_bytes(s);
  const SimulationResult result = simulate(s, {.execution = {.max_memory_bytes = estimate}});
  // The estimate covers the records' output text (and the records themselves).
  EXPECT_GT(estimate, steps_csv(result).size() + robots_csv(result).size());
  try {
    simulate(s, {.execution = {.max_memory_bytes = estimate - 1}});
    ADD_FAILURE() << "ran above the limit";
  } catch (const LimitExceeded& error) {
    EXPECT_NE(std::string(error.what()).find("40 steps of 50 robots and 25 targets need about"), std::string::npos)
        << error.what();
    EXPECT_EQ(error.kind(), Limit::memory_bytes);
    EXPECT_EQ(error.needed(), static_cast<double>(estimate));
    EXPECT_EQ(error.limit(), static_cast<double>(estimate - 1));
  }
  EXPECT_GT(simulation_bytes(shipped("large", {.steps = 80})), estimate) << "grows with the steps";
}

// Issue 30: the decentralized loop records every robot's own estimates at every step, which the
// estimate left out: 2500 steps of 200 robots and 100 targets (dec_wide.yaml) were accepted under
// --max-memory 400M and peaked at 2.84 GB. The step's links are recorded too.
TEST(Simulator, TheMemoryEstimateCountsEveryRobotsBeliefsAndTheLinks) {
  Scenario apart = shipped("decentralized", {.steps = 2500});
  apart.fleet.communication->radio.comm_range = 0.0;
  apart.fleet.robots.resize(200, apart.fleet.robots.front());
  apart.world.targets.resize(100, apart.world.targets.front());
  apart.tracker.priors.resize(100, apart.tracker.priors.front());
  Scenario centralized = apart;
  centralized.fleet.communication.reset();
  const double beliefs = 2501.0 * 200 * 100 * sizeof(Estimate);
  EXPECT_GE(static_cast<double>(simulation_bytes(apart)) - static_cast<double>(simulation_bytes(centralized)), beliefs);
  EXPECT_THROW(simulate(apart, {.execution = {.max_memory_bytes = std::size_t{400} << 20}}), LimitExceeded);
  Scenario all_linked = apart;
  all_linked.fleet.communication->radio.comm_range = std::numeric_limits<double>::infinity();
  EXPECT_GE(static_cast<double>(simulation_bytes(all_linked)) - static_cast<double>(simulation_bytes(apart)),
            2501.0 * (200 * 199 / 2) * sizeof(LinkRecord));
}

TEST(Simulator, ZeroStepsRecordOnlyTheInitialState) {
  const SimulationResult result = simulate(shipped("paper-sufficient", {.steps = 0}));
  ASSERT_EQ(result.steps.size(), 1U);
  EXPECT_EQ(summarize(result).final_trace, mean_covariance_trace(result.steps[0]));
}

TEST(Simulator, RejectsAnInvalidScenario) {
  Scenario s = shipped("paper-limited");
  s.world.failures.push_back({.robot = 17, .step = 3});
  EXPECT_THROW(Simulator{s}, InvalidInput);
}

/// `s` in the decentralized closed loop: every robot with its own bank and planner.
Scenario decentralized(Scenario s, Algorithm algorithm, Communication radio) {
  s.tracker.algorithm = algorithm;
  s.fleet.communication = ScenarioCommunication{radio, {}};
  return s;
}

TEST(DecentralizedLoop, FullDeliveryIsTheCentralizedRunStepForStep) {
  // Every robot hears every measurement and fuses it in the same order, so every robot's belief
  // is the centralized filter's, bit for bit; on beliefs that agree, distributed-greedy is
  // centralized greedy (DESIGN.md §6 "Exactness"), so the teams, actions and poses are too.
  const Scenario s = shipped("paper-limited");
  const SimulationResult centralized = simulate(s);
  const SimulationResult loop = simulate(decentralized(s, Algorithm::distributed_greedy, {}));
  ASSERT_EQ(loop.steps.size(), centralized.steps.size());
  for (std::size_t k = 0; k < loop.steps.size(); ++k) {
    const StepRecord &a = loop.steps[k], &b = centralized.steps[k];
    ASSERT_EQ(a.beliefs.size(), s.fleet.robots.size());
    for (std::size_t i = 0; i < s.fleet.robots.size(); ++i) {
      EXPECT_EQ(a.robots[i].pose.x, b.robots[i].pose.x) << "step " << k << ", robot " << i;
      EXPECT_EQ(a.robots[i].pose.y, b.robots[i].pose.y);
      EXPECT_EQ(a.robots[i].pose.theta, b.robots[i].pose.theta);
      EXPECT_EQ(a.robots[i].status, b.robots[i].status);
      EXPECT_EQ(a.robots[i].action, b.robots[i].action);
      EXPECT_EQ(a.robots[i].target, b.robots[i].target);
      for (std::size_t j = 0; j < s.world.targets.size(); ++j) {
        EXPECT_EQ(a.beliefs[i][j].mean, b.targets[j].estimate.mean) << "step " << k << ", robot " << i << ", target " << j;
        EXPECT_EQ(a.beliefs[i][j].covariance, b.targets[j].estimate.covariance);
      }
    }
    for (std::size_t j = 0; j < s.world.targets.size(); ++j) {
      EXPECT_EQ(a.targets[j].robots, b.targets[j].robots) << "step " << k << ", target " << j;
      EXPECT_EQ(a.targets[j].spread, 0.0);
    }
    EXPECT_NEAR(a.planned_value, b.planned_value, 1e-9 * std::max(1.0, b.planned_value));
    if (k > 0) {
      ASSERT_TRUE(a.radio);
      EXPECT_GT(a.radio->planning.rounds, 0);
      EXPECT_GT(a.radio->bytes(), 0);
      EXPECT_EQ(a.radio->links.size(), s.fleet.robots.size() * (s.fleet.robots.size() - 1) / 2) << "comm range inf: complete";
    }
  }
}

TEST(DecentralizedLoop, WithLossesAndPartitionsEveryRobotActsAndMeasuresOnItsOwnDecision) {
  for (const std::string_view name : {"decentralized", "partition"}) {
    const Scenario s = shipped(name);
    const SimulationResult result = simulate(s);
    const int M = static_cast<int>(s.world.targets.size()), n = s.tracker.team_size;
    int duplicated = 0, duplicated_in_reach = 0;
    for (const StepRecord& step : result.steps) {
      // Who claims each target, from the robots' own records (a robot has one target at most).
      std::vector<std::vector<int>> claimants(s.world.targets.size());
      for (std::size_t i = 0; i < s.fleet.robots.size(); ++i) {
        const RobotRecord& r = step.robots[i];
        if (r.status != RobotStatus::assigned) {
          EXPECT_EQ(r.target, -1) << name << " step " << step.step << ", robot " << i;
          continue;
        }
        ASSERT_GE(r.target, 0) << name << " step " << step.step << ", robot " << i;
        ASSERT_LT(r.target, M);
        EXPECT_GE(r.action, 0);
        claimants[static_cast<std::size_t>(r.target)].push_back(static_cast<int>(i));
      }
      for (std::size_t j = 0; j < s.world.targets.size(); ++j)
        EXPECT_EQ(step.targets[j].robots, claimants[j]) << name << " step " << step.step << ": target " << j
                                                        << " is measured by every robot that claims it";
      if (!step.radio) continue;
      for (const int robot : step.radio->planning.duplicated_robots) {
        ++duplicated;
        const RobotRecord& r = step.robots[static_cast<std::size_t>(robot)];
        ASSERT_EQ(r.status, RobotStatus::assigned) << name << " step " << step.step << ": duplicated robot " << robot
                                                   << " goes for the target its team claimed";
        const std::vector<int>& rivals = claimants[static_cast<std::size_t>(r.target)];
        EXPECT_GE(rivals.size(), static_cast<std::size_t>(2 * n)) << "its team and the one kept both claim the target";
        if (sensing_region(s, robot).contains(r.pose, step.targets[static_cast<std::size_t>(r.target)].truth)) {
          ++duplicated_in_reach;
          EXPECT_TRUE(step.targets[static_cast<std::size_t>(r.target)].measured) << name << " step " << step.step;
        }
      }
    }
    if (name == "partition") {
      EXPECT_GT(duplicated, 0) << "the two groups claim one target, not knowing of each other";
      EXPECT_GT(duplicated_in_reach, 0) << "and the team the tie-break left out measures it";
    }
  }
}

TEST(DecentralizedLoop, BeliefsSpreadDuringThePartitionAndReconvergeAfterIt) {
  const Scenario s = shipped("partition");
  const CommunicationPartition& cut = s.fleet.communication->partitions.at(0);
  const SimulationResult result = simulate(s);
  const auto spread = [&](int step) {
    double worst = 0.0;
    for (const TargetRecord& t : result.steps[static_cast<std::size_t>(step)].targets) worst = std::max(worst, t.spread);
    return worst;
  };
  double before = 0.0, during = 0.0, late = 0.0;
  for (int k = 1; k < cut.from_step; ++k) before = std::max(before, spread(k));
  for (int k = cut.from_step; k < cut.to_step; ++k) during = std::max(during, spread(k));
  const int settled = cut.to_step + static_cast<int>(std::lround(10.0 / s.dt));
  for (int k = settled; k <= s.steps; ++k) late = std::max(late, spread(k));
  EXPECT_EQ(before, 0.0) << "one radio, no losses: every robot holds every measurement";
  EXPECT_GT(during, 0.2) << "each group fuses only its own measurements";
  EXPECT_LT(late, 0.05) << "from 10 s after the rejoin on";
}

TEST(DecentralizedLoop, SameSeedGivesIdenticalRunsWhateverTheThreadCount) {
  const Scenario s = shipped("decentralized", {.steps = 60});
  const SimulationResult one = simulate(s, {.execution = {.threads = 1}}), two = simulate(s, {.execution = {.threads = 2}});
  ASSERT_EQ(one.steps.size(), two.steps.size());
  for (std::size_t k = 0; k < one.steps.size(); ++k) {
    const StepRecord &a = one.steps[k], &b = two.steps[k];
    for (std::size_t i = 0; i < a.beliefs.size(); ++i)
      for (std::size_t j = 0; j < s.world.targets.size(); ++j) EXPECT_EQ(a.beliefs[i][j].mean, b.beliefs[i][j].mean) << k;
    for (std::size_t i = 0; i < s.fleet.robots.size(); ++i) EXPECT_EQ(a.robots[i].action, b.robots[i].action) << k;
    ASSERT_EQ(a.radio.has_value(), b.radio.has_value());
    if (!a.radio) continue;
    EXPECT_EQ(a.radio->planning.rounds, b.radio->planning.rounds);
    EXPECT_EQ(a.radio->bytes(), b.radio->bytes());
    EXPECT_EQ(a.radio->planning.duplicated_robots, b.radio->planning.duplicated_robots);
    ASSERT_EQ(a.radio->links.size(), b.radio->links.size());
    for (std::size_t l = 0; l < a.radio->links.size(); ++l) EXPECT_EQ(a.radio->links[l].dropped, b.radio->links[l].dropped);
  }
  const std::string again = steps_csv(simulate(s, {.execution = {.threads = 2}}));
  EXPECT_EQ(steps_csv(one), again);
}

TEST(DecentralizedLoop, SummaryAveragesTheRadioOverStepsOneToT) {
  const SimulationResult result = simulate(shipped("partition", {.steps = 80}));
  double rounds = 0.0, bytes = 0.0, spread = 0.0;
  int max_rounds = 0;
  for (std::size_t k = 1; k < result.steps.size(); ++k) {
    const StepRecord& step = result.steps[k];
    rounds += step.radio->planning.rounds, max_rounds = std::max(max_rounds, step.radio->planning.rounds);
    bytes += static_cast<double>(step.radio->bytes()) / static_cast<double>(step.robots.size());  // every robot up
    for (const TargetRecord& t : step.targets) spread = std::max(spread, t.spread);
  }
  const SimulationSummary summary = summarize(result);
  EXPECT_NEAR(summary.mean_rounds, rounds / 80.0, 1e-12);
  EXPECT_EQ(summary.max_rounds, max_rounds);
  EXPECT_NEAR(summary.mean_bytes_per_robot, bytes / 80.0, 1e-9);
  EXPECT_EQ(summary.max_spread, spread);
  EXPECT_GT(summary.max_spread, 0.0) << "the partition starts at step 60";
  EXPECT_EQ(summarize(simulate(shipped("paper-limited", {.steps = 10}))).mean_rounds, 0.0) << "centralized: no radio";
}

}  // namespace
}  // namespace mrtt

namespace mrtt {
namespace {

// --- tracking from detections (DESIGN.md §9) --------------------------------------------------

/// With every target detected, no clutter and each sensor pointed at its team's track, GNN finds
/// the true labels (a gate wide enough that no true detection falls outside it): every track's
/// estimate equals the known mode's estimate of its target, bit for bit, at every step.
TEST(SimulatorDetections, GnnWithoutClutterOrMissesEqualsKnownLabelsBitForBit) {
  // paper-limited's targets 1 and 2 pass within 0.2 m of each other at step 91: not well separated,
  // so the labels can no longer be told from the detections; the steps before are checked.
  for (const auto& [name, steps] : {std::pair{"paper-limited", 90}, std::pair{"paper-sufficient", 120}}) {
    Scenario known = shipped(name, {.steps = steps});
    known.tracker.gate_probability = 1.0 - 1e-12;
    Scenario gnn = known;
    gnn.tracker.association = Association::gnn;
    const SimulationResult a = simulate(known), b = simulate(gnn);
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t k = 0; k < a.steps.size(); ++k) {
      const DetectionRecord& d = *b.steps[k].detection;
      ASSERT_EQ(d.tracks.size(), a.steps[k].targets.size()) << name << " step " << k;
      for (std::size_t j = 0; j < d.tracks.size(); ++j) {
        EXPECT_EQ(d.tracks[j].track.id, static_cast<int>(j));
        EXPECT_EQ(d.tracks[j].track.status, TrackStatus::confirmed);
        EXPECT_EQ(d.tracks[j].track.estimate.mean, a.steps[k].targets[j].estimate.mean) << name << " step " << k;
        EXPECT_EQ(d.tracks[j].track.estimate.covariance, a.steps[k].targets[j].estimate.covariance);
      }
      EXPECT_EQ(d.clutter, 0);
    }
  }
}

/// A step's GOSPA is the tracking core's gospa() between the targets alive and the confirmed
/// tracks' means, and its parts sum to its square.
TEST(SimulatorDetections, GospaPerStepIsTheCoresOnTheSameSets) {
  const SimulationResult result = simulate(shipped("clutter", {.steps = 40}));
  for (const StepRecord& step : result.steps) {
    std::vector<Eigen::Vector2d> truths, means;
    for (const TargetRecord& t : step.targets)
      if (t.alive) truths.push_back(t.truth);
    for (const TrackRecord& t : step.detection->tracks)
      if (t.track.status == TrackStatus::confirmed) means.push_back(t.track.estimate.mean);
    const Gospa g = gospa(truths, means, result.scenario.tracker.gospa_cutoff);
    const DetectionRecord& d = *step.detection;
    EXPECT_EQ(d.gospa, g.distance);
    EXPECT_EQ(d.gospa_missed, g.missed);
    EXPECT_EQ(d.gospa_false, g.false_tracks);
    EXPECT_NEAR(d.gospa_localisation + d.gospa_missed + d.gospa_false, d.gospa * d.gospa, 1e-9 * (1 + d.gospa * d.gospa));
  }
}

/// Each step records every detection the tracker was given, with its robot and its source: the
/// counts are the tracker's and the world's, each detection of a target lies where the noise puts
/// it about that target as seen from its robot's recorded pose (range and bearing within 5 σ),
/// clutter lies in its robot's region, and a target is `measured` exactly when some detection
/// came from it.
TEST(SimulatorDetections, EachStepRecordsItsDetectionsWithTheirRobotAndSource) {
  const SimulationResult result = simulate(shipped("clutter", {.steps = 30}));
  const Scenario& s = result.scenario;
  int from_targets = 0;
  for (std::size_t k = 1; k < result.steps.size(); ++k) {
    const StepRecord& step = result.steps[k];
    const DetectionRecord& d = *step.detection;
    ASSERT_EQ(static_cast<int>(d.reported.size()), d.detections) << "step " << k;
    EXPECT_EQ(std::ranges::count(d.reported, -1, &ReportedDetection::target), d.clutter) << "step " << k;
    std::vector<bool> measured(step.targets.size(), false);
    for (const ReportedDetection& z : d.reported) {
      ASSERT_GE(z.robot, 0);
      ASSERT_LT(z.robot, static_cast<int>(step.robots.size()));
      ASSERT_EQ(z.value.size(), 2);  // clutter.yaml's sensors measure range and bearing
      const Pose& pose = step.robots[static_cast<std::size_t>(z.robot)].pose;
      const SensingRegion region = sensing_region(s, z.robot);
      if (z.target < 0) {
        EXPECT_GE(z.value(0), 0.0);
        EXPECT_LE(z.value(0), region.max_range);
        continue;
      }
      ++from_targets;
      const TargetRecord& target = step.targets[static_cast<std::size_t>(z.target)];
      ASSERT_TRUE(target.alive);
      measured[static_cast<std::size_t>(z.target)] = true;
      const Measurement h = measure(SensorKind::range_bearing, pose, target.truth);
      const Measurement sigma = noise_variances(SensorKind::range_bearing, s.fleet.sensor_noise, pose, target.truth).cwiseSqrt();
      EXPECT_LE(std::abs(z.value(0) - h(0)), 5.0 * sigma(0)) << "step " << k << ", target " << z.target;
      EXPECT_LE(std::abs(wrap_angle(z.value(1) - h(1))), 5.0 * sigma(1)) << "step " << k << ", target " << z.target;
    }
    for (std::size_t j = 0; j < step.targets.size(); ++j) EXPECT_EQ(step.targets[j].measured, measured[j]) << "step " << k;
  }
  EXPECT_GT(from_targets, 30 * 4) << "clutter.yaml's robots see several targets a step";
  EXPECT_TRUE(result.steps[0].detection->reported.empty()) << "step 0 has no scans";
}

/// The planner's targets are the tracks: a false track (no target anywhere near it) draws a team,
/// whose robots then point at nothing (target -1), and a target the tracker has no track of draws
/// none.
TEST(SimulatorDetections, PlanningInstanceHoldsTracksSoAFalseTrackDrawsATeam) {
  Scenario s = shipped("paper-sufficient", {.steps = 1});
  s.tracker.association = Association::gnn;
  s.tracker.team_size = 1;
  s.tracker.priors.assign(s.world.targets.size(), TargetPrior{});
  s.tracker.priors[0].error = Eigen::Vector2d(30.0, 30.0);  // track 0 believes target 0 far from it
  s.tracker.priors[0].covariance = 0.01 * Eigen::Matrix2d::Identity();
  const SimulationResult result = simulate(s);
  const StepRecord& step = result.steps[1];
  bool false_track_drew_a_team = false;
  for (const RobotRecord& robot : step.robots)
    if (robot.status == RobotStatus::assigned && robot.track == 0) {
      false_track_drew_a_team = true;
      EXPECT_EQ(robot.target, -1);  // its sensor points where no target is
    }
  EXPECT_TRUE(false_track_drew_a_team);
  EXPECT_TRUE(step.targets[0].robots.empty());  // the target itself, with no track, draws no team
}

/// Confirmed tracks are planned for first: a robot goes to a tentative track (probably clutter)
/// only at a step where every confirmed track has its team. Sixteen robots for eight targets, so
/// that some steps have robots to spare.
TEST(SimulatorDetections, ATentativeTrackDrawsARobotOnlyOnceEveryConfirmedTrackHasATeam) {
  Scenario s = shipped("clutter", {.steps = 60});
  const std::vector<RobotSpec> robots = s.fleet.robots;
  for (RobotSpec robot : robots) {
    robot.pose.x = s.world.width - robot.pose.x;
    s.fleet.robots.push_back(robot);
  }
  const SimulationResult result = simulate(s);
  int steps_with_a_robot_on_a_tentative_track = 0;
  for (std::size_t k = 1; k < result.steps.size(); ++k) {
    std::map<int, TrackStatus> planned;  // the tracks step k was planned on: those step k - 1 kept
    for (const TrackRecord& t : result.steps[k - 1].detection->tracks)
      if (t.track.status != TrackStatus::deleted) planned[t.track.id] = t.track.status;
    std::set<int> with_a_team;
    bool on_a_tentative_track = false;
    for (const RobotRecord& robot : result.steps[k].robots) {
      if (robot.status != RobotStatus::assigned) continue;
      with_a_team.insert(robot.track);
      on_a_tentative_track |= planned.at(robot.track) == TrackStatus::tentative;
    }
    if (!on_a_tentative_track) continue;
    ++steps_with_a_robot_on_a_tentative_track;
    for (const auto& [id, status] : planned)
      if (status == TrackStatus::confirmed) {
        EXPECT_TRUE(with_a_team.contains(id)) << "step " << k << ", track " << id;
      }
  }
  EXPECT_GT(steps_with_a_robot_on_a_tentative_track, 0);
}

TEST(SimulatorDetections, ADecentralizedSearchMapIsRefused) {
  Scenario s = shipped("search");
  s.tracker.algorithm = Algorithm::gather;
  s.fleet.communication = ScenarioCommunication{};
  EXPECT_EQ(test::where_refused([&] { Simulator simulator(s); }), "search");
}

/// Every field of two tracks, the estimates bit for bit.
void expect_same_track(const Track& a, const Track& b, const std::string& where) {
  EXPECT_EQ(a.id, b.id) << where;
  EXPECT_EQ(a.status, b.status) << where;
  EXPECT_EQ(a.hits, b.hits) << where;
  EXPECT_EQ(a.misses, b.misses) << where;
  EXPECT_EQ(a.age, b.age) << where;
  EXPECT_EQ(a.birth_time, b.birth_time) << where;
  EXPECT_EQ(a.estimate.mean, b.estimate.mean) << where;
  EXPECT_EQ(a.estimate.covariance, b.estimate.covariance) << where;
}

TEST(DecentralizedDetections, FullDeliveryGivesEveryRobotTheCentralTracksStepByStep) {
  // Every robot holds every scan and tracks them in robot order, so it holds the central
  // tracker's tracks; on tracks that agree, gather and distributed-greedy are centralized
  // greedy, so the robots move, and the world detects, as in the central run.
  for (const auto& [name, algorithm] : {std::pair{"clutter", Algorithm::gather}, {"births", Algorithm::gather},
                                        {"clutter", Algorithm::distributed_greedy}, {"births", Algorithm::distributed_greedy}}) {
    const Scenario s = shipped(name);
    ASSERT_EQ(s.tracker.algorithm, Algorithm::greedy);
    const SimulationResult central = simulate(s);
    const SimulationResult loop = simulate(decentralized(s, algorithm, {}));
    ASSERT_EQ(loop.steps.size(), central.steps.size());
    int confirmed = 0, tentative = 0;
    for (std::size_t k = 0; k < loop.steps.size(); ++k) {
      const StepRecord &a = loop.steps[k], &b = central.steps[k];
      ASSERT_TRUE(a.detection && b.detection);
      const std::size_t live = static_cast<std::size_t>(b.detection->confirmed + b.detection->tentative);
      ASSERT_EQ(a.detection->robot_tracks.size(), s.fleet.robots.size());
      for (std::size_t i = 0; i < s.fleet.robots.size(); ++i) {
        const std::string where = std::string(name) + " step " + std::to_string(k) + ", robot " + std::to_string(i);
        EXPECT_EQ(a.robots[i].pose.x, b.robots[i].pose.x) << where;
        EXPECT_EQ(a.robots[i].pose.y, b.robots[i].pose.y) << where;
        EXPECT_EQ(a.robots[i].pose.theta, b.robots[i].pose.theta) << where;
        EXPECT_EQ(a.robots[i].track, b.robots[i].track) << where;
        const std::vector<Track>& tracks = a.detection->robot_tracks[i];
        ASSERT_EQ(tracks.size(), live) << where;
        for (std::size_t t = 0; t < live; ++t) expect_same_track(tracks[t], b.detection->tracks[t].track, where);
      }
      EXPECT_EQ(a.detection->gospa, b.detection->gospa);
      EXPECT_EQ(a.detection->belief_gospa_max, 0.0) << name << " step " << k;
      EXPECT_NEAR(a.planned_value, b.planned_value, 1e-9 * std::max(1.0, b.planned_value));
      confirmed += b.detection->confirmed, tentative += b.detection->tentative;
      if (k > 0) {
        EXPECT_GT(a.radio->exchange_bytes, 0);
      }
    }
    EXPECT_GT(tentative, 0) << name << ": clutter starts tentative tracks, which the robots must agree on";
    EXPECT_GT(confirmed, 0);
  }
}

/// A robot's tracks at the end of the step before (what it planned on) and its command's track.
struct Belief {
  const std::vector<Track>* tracks;
  int track;
};

TEST(DecentralizedDetections, UnderLossesAndPartitionsTheBeliefsDivergeAndEveryTeamStaysWithinTeamSize) {
  Scenario s = shipped("clutter", {.steps = 120});
  s.tracker.team_size = 2;
  for (const Algorithm algorithm : {Algorithm::gather, Algorithm::distributed_greedy, Algorithm::auction}) {
    Scenario run = decentralized(s, algorithm, {.drop_probability = 0.3});
    run.fleet.communication->partitions = {{.from_step = 20, .to_step = 60, .groups = {{0, 1, 2, 3}, {4, 5, 6, 7}}}};
    const SimulationResult result = simulate(run);
    double spread = 0.0;
    int assigned = 0;
    for (std::size_t k = 1; k < result.steps.size(); ++k) {
      const StepRecord& step = result.steps[k];
      const std::vector<std::vector<Track>>& before = result.steps[k - 1].detection->robot_tracks;
      // Robots that planned on the same tracks and aim at the same one are one team: at most n.
      std::vector<std::vector<int>> teams;
      for (std::size_t i = 0; i < step.robots.size(); ++i) {
        if (step.robots[i].status != RobotStatus::assigned) continue;
        ++assigned;
        ASSERT_GE(step.robots[i].track, 0);
        bool joined = false;
        for (std::vector<int>& team : teams) {
          const auto j = static_cast<std::size_t>(team.front());
          if (step.robots[j].track == step.robots[i].track && before[j].size() == before[i].size() &&
              std::ranges::equal(before[j], before[i], [](const Track& x, const Track& y) {
                return x.id == y.id && x.status == y.status && x.hits == y.hits && x.misses == y.misses && x.age == y.age &&
                       x.estimate.mean == y.estimate.mean && x.estimate.covariance == y.estimate.covariance;
              }))
            team.push_back(static_cast<int>(i)), joined = true;
        }
        if (!joined) teams.push_back({static_cast<int>(i)});
      }
      for (const std::vector<int>& team : teams)
        EXPECT_LE(team.size(), static_cast<std::size_t>(run.tracker.team_size)) << to_string(algorithm) << " step " << k;
      spread = std::max(spread, step.detection->belief_gospa_max);
      EXPECT_LE(step.detection->belief_gospa_mean, step.detection->belief_gospa_max);
    }
    EXPECT_GT(spread, 0.0) << to_string(algorithm) << ": the robots' tracks diverge";
    EXPECT_GT(assigned, 0) << to_string(algorithm);
  }
}

TEST(DecentralizedDetections, PartitionClutterBeliefsDivergeDuringThePartitionAndReconvergeAfterIt) {
  const Scenario s = shipped("partition-clutter");
  const CommunicationPartition& cut = s.fleet.communication->partitions.at(0);
  const SimulationResult result = simulate(s);
  const auto spread = [&](int step) { return result.steps[static_cast<std::size_t>(step)].detection->belief_gospa_max; };
  double before = 0.0, during = 0.0, late = 0.0;
  for (int k = 1; k < cut.from_step; ++k) before = std::max(before, spread(k));
  for (int k = cut.from_step; k < cut.to_step; ++k) during = std::max(during, spread(k));
  const int settled = cut.to_step + static_cast<int>(std::lround(10.0 / s.dt));
  for (int k = settled; k <= s.steps; ++k) late = std::max(late, spread(k));
  EXPECT_EQ(before, 0.0) << "one radio, no losses: every robot holds every scan";
  EXPECT_GT(during, 0.2) << "each group tracks only its own scans";
  EXPECT_LT(late, 0.05) << "from 10 s after the rejoin on";
}

}  // namespace
}  // namespace mrtt
