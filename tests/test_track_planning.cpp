// Planning over a tracker's tracks: the confirmed tracks first, the robots left idle over the
// tentative ones, against the planner run on each part directly.

#include "mrtt/tracking/track_planning.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

/// `estimates` as tracks, the first `confirmed` of them confirmed.
std::vector<Track> tracks_of(const std::vector<Estimate>& estimates, std::size_t confirmed) {
  std::vector<Track> tracks;
  for (std::size_t k = 0; k < estimates.size(); ++k)
    tracks.push_back({.id = 10 + static_cast<int>(k),
                      .status = k < confirmed ? TrackStatus::confirmed : TrackStatus::tentative,
                      .estimate = estimates[k]});
  return tracks;
}

std::vector<std::optional<Pose>> poses_of(const Instance& instance) {
  std::vector<std::optional<Pose>> poses;
  for (const RobotSpec& robot : instance.robots) poses.emplace_back(robot.pose);
  return poses;
}

TEST(TrackPlanning, WithEveryTrackConfirmedItIsThePlannersPlan) {
  std::mt19937_64 rng(3);
  const Instance fleet = test::random_test_instance(rng, 7, 4, 2);
  Planner direct(fleet), over_tracks(fleet);
  const std::vector<std::optional<Pose>> poses = poses_of(fleet);
  const Plan expected = direct.plan(2, poses, fleet.targets);
  const Plan plan = plan_tracks(over_tracks, 2, poses, tracks_of(fleet.targets, 4), fleet.targets);
  EXPECT_EQ(test::teams_of(plan.result.assignment), test::teams_of(expected.result.assignment));
  EXPECT_EQ(plan.result.assignment.value, expected.result.assignment.value);
}

TEST(TrackPlanning, TentativeTracksTakeOnlyTheRobotsTheConfirmedOnesLeaveIdle) {
  std::mt19937_64 rng(11);
  int with_second_plan = 0, with_a_confirmed_track_uncovered = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int robots = std::uniform_int_distribution<int>(2, 9)(rng);
    Instance fleet = test::random_test_instance(rng, robots, 5, 2);
    for (std::size_t k = 2; k < 5; ++k) fleet.targets[k].covariance *= 25.0;  // clutter-like: a large reduction promised
    const std::vector<Track> tracks = tracks_of(fleet.targets, 2);
    const std::vector<std::optional<Pose>> poses = poses_of(fleet);
    Planner planner(fleet);
    const Plan plan = plan_tracks(planner, 1, poses, tracks, fleet.targets);

    Planner first_planner(fleet), second_planner(fleet);
    const std::vector<Estimate> confirmed(fleet.targets.begin(), fleet.targets.begin() + 2);
    const std::vector<Estimate> tentative(fleet.targets.begin() + 2, fleet.targets.end());
    const Plan first = first_planner.plan(1, poses, confirmed);
    std::vector<std::optional<Pose>> idle = poses;
    for (std::size_t r = 0; r < idle.size(); ++r)
      if (first.robots[r].status != RobotStatus::idle) idle[r].reset();
    const bool second_runs = first.result.assignment.uncovered_targets.empty() &&
                             std::ranges::any_of(idle, [](const auto& pose) { return pose.has_value(); });
    double expected_value = first.result.assignment.value;
    std::set<int> expected_on_tentative;
    with_second_plan += second_runs;
    with_a_confirmed_track_uncovered += !first.result.assignment.uncovered_targets.empty();
    if (second_runs) {
      const Plan second = second_planner.plan(1, idle, tentative);
      expected_value += second.result.assignment.value;
      for (const TeamAssignment& team : second.result.assignment.teams) expected_on_tentative.insert(team.robots.begin(), team.robots.end());
    }
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(robots) + " robots");
    EXPECT_EQ(plan.result.assignment.value, expected_value);
    std::set<int> on_tentative;
    for (const TeamAssignment& team : plan.result.assignment.teams) {
      ASSERT_GE(team.target, 0);
      ASSERT_LT(team.target, 5);  // named by track index
      if (team.target >= 2) on_tentative.insert(team.robots.begin(), team.robots.end());
      for (const int robot : team.robots) {
        EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].status, RobotStatus::assigned);
        EXPECT_EQ(plan.robots[static_cast<std::size_t>(robot)].target, team.target);
      }
    }
    EXPECT_EQ(on_tentative, expected_on_tentative);
    if (!first.result.assignment.uncovered_targets.empty()) {
      EXPECT_TRUE(on_tentative.empty());
    }
  }
  EXPECT_GT(with_second_plan, 0);  // both cases met
  EXPECT_GT(with_a_confirmed_track_uncovered, 0);
}

TEST(TrackPlanning, WithASearchMapTheRobotsLeftIdleSearchAndNoneTakesATentativeTrack) {
  std::mt19937_64 rng(8);
  Instance fleet = test::random_test_instance(rng, 7, 4, 1);
  for (std::size_t k = 1; k < 4; ++k) fleet.targets[k].covariance *= 25.0;
  const SearchMap map(10.0, 10.0, {.cell = 0.5, .expected_targets = 2.0}, {});
  const std::vector<std::optional<Pose>> poses = poses_of(fleet);
  Planner planner(fleet), direct(fleet);
  const Plan plan = plan_tracks(planner, 1, poses, tracks_of(fleet.targets, 1), fleet.targets, &map);
  const Plan expected = direct.plan(1, poses, std::span(fleet.targets).first(1), &map);  // the confirmed track alone
  EXPECT_EQ(test::teams_of(plan.result.assignment), test::teams_of(expected.result.assignment));
  ASSERT_EQ(plan.robots.size(), expected.robots.size());
  int searching = 0;
  for (std::size_t r = 0; r < plan.robots.size(); ++r) {
    EXPECT_EQ(plan.robots[r].status, expected.robots[r].status);
    EXPECT_EQ(plan.robots[r].action, expected.robots[r].action);
    searching += plan.robots[r].status == RobotStatus::idle;
  }
  EXPECT_EQ(searching, 6);
}

TEST(TrackPlanning, RefusesEstimatesThatAreNotOnePerTrack) {
  std::mt19937_64 rng(5);
  const Instance fleet = test::random_test_instance(rng, 3, 2, 1);
  Planner planner(fleet);
  const std::vector<Track> tracks = tracks_of(fleet.targets, 1);
  const std::vector<Estimate> one(fleet.targets.begin(), fleet.targets.begin() + 1);
  EXPECT_EQ(test::where_refused([&] { plan_tracks(planner, 0, poses_of(fleet), tracks, one); }), "predicted");
}

}  // namespace
}  // namespace mrtt
