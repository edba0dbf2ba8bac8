// One robot's tracker of detections in the decentralized closed loop: what it relays within the
// hop limit, and that robots holding the same scans hold the central tracker's tracks bit for
// bit, whatever the order the scans arrived in.

#include "mrtt/tracking/robot_scan_tracker.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <random>
#include <vector>

#include "mrtt/error.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

AssociationSettings settings_of(Association association) {
  AssociationSettings s;
  s.association = association;
  s.detection.probability = 0.9;
  s.clutter_rate = 1.0;
  s.noise = {{0.0025, 0.0}, {0.0025, 0.0}};
  s.dt = 0.5;
  s.birth_model = {RandomWalk{}, 0.01 * Eigen::Matrix2d::Identity()};
  return s;
}

/// Rounds over `graph` until no tracker has news.
void exchange(std::vector<RobotScanTracker>& trackers, const std::vector<std::vector<int>>& graph) {
  for (bool news = true; news;) {
    news = false;
    std::vector<std::vector<SharedScan>> sent;
    for (RobotScanTracker& tracker : trackers) sent.push_back(tracker.outbox()), news = news || !sent.back().empty();
    for (std::size_t receiver = 0; receiver < trackers.size(); ++receiver)
      for (const int sender : graph[receiver]) trackers[receiver].receive(sent[static_cast<std::size_t>(sender)]);
  }
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

void expect_same_tracks(const std::vector<Track>& got, const std::vector<Track>& central, const std::string& where) {
  ASSERT_EQ(got.size(), central.size()) << where;
  for (std::size_t k = 0; k < got.size(); ++k) {
    const Track &a = got[k], &b = central[k];
    EXPECT_EQ(a.id, b.id) << where;
    EXPECT_EQ(a.status, b.status) << where;
    EXPECT_EQ(a.hits, b.hits) << where;
    EXPECT_EQ(a.misses, b.misses) << where;
    EXPECT_EQ(a.age, b.age) << where;
    for (int e = 0; e < 2; ++e) EXPECT_TRUE(same_bits(a.estimate.mean[e], b.estimate.mean[e])) << where << ", track " << a.id;
    for (int e = 0; e < 4; ++e)
      EXPECT_TRUE(same_bits(a.estimate.covariance(e / 2, e % 2), b.estimate.covariance(e / 2, e % 2))) << where << ", track " << a.id;
  }
}

TEST(RobotScanTracker, RelaysOnlyWithinTheHopLimit) {
  // A line 0 - 1 - 2 - 3, each robot with its own scan.
  const std::vector<std::vector<int>> line{{1}, {0, 2}, {1, 3}, {2}};
  for (const int hops : {1, 2, 3}) {
    std::vector<RobotScanTracker> trackers;
    for (int i = 0; i < 4; ++i) {
      trackers.emplace_back(i, Tracker(settings_of(Association::gnn)), hops);
      trackers.back().begin_exchange(0.5, Scan{.robot = i});
    }
    exchange(trackers, line);
    for (int i = 0; i < 4; ++i)
      for (int other = 0; other < 4; ++other) {
        const auto held = trackers[static_cast<std::size_t>(i)].held();
        const auto it = std::ranges::find(held, other, [](const SharedScan& s) { return s.scan.robot; });
        ASSERT_EQ(it != held.end(), std::abs(i - other) <= hops) << "robot " << i << " of " << other << "'s scan, hops " << hops;
        if (it != held.end()) {
          EXPECT_EQ(it->hops, std::abs(i - other)) << "one delivery per link on the line";
        }
      }
  }
}

TEST(RobotScanTracker, HoldsTheCentralTracksWhateverTheArrivalOrder) {
  // On a line, robot 3 hears robot 2's scan first and robot 0's last; robot 0 the other way.
  const std::vector<std::vector<int>> line{{1}, {0, 2}, {1, 3}, {2}};
  for (const Association association : {Association::gnn, Association::jpda}) {
    std::mt19937_64 rng(11);
    const std::vector<ScanStep> recorded = test::random_recorded_scans(rng, 16, 4, 3);
    Tracker central(settings_of(association));
    std::vector<RobotScanTracker> trackers;
    for (int i = 0; i < 4; ++i) trackers.emplace_back(i, Tracker(settings_of(association)));
    int tracks_seen = 0;
    for (std::size_t k = 1; k < recorded.size(); ++k) {
      const ScanStep& step = recorded[k];
      central.step(step.stamp, step.scans);
      for (RobotScanTracker& tracker : trackers) tracker.begin_exchange(step.stamp, step.scans[static_cast<std::size_t>(tracker.robot())]);
      exchange(trackers, line);
      for (RobotScanTracker& tracker : trackers) {
        ASSERT_EQ(tracker.held().size(), 4u);
        tracker.step();
        expect_same_tracks(tracker.tracker().tracks(), central.tracks(),
                           std::string(to_string(association)) + ", step " + std::to_string(k) + ", robot " + std::to_string(tracker.robot()));
      }
      tracks_seen += static_cast<int>(central.tracks().size());
    }
    EXPECT_GT(tracks_seen, 16) << "the scans start tracks";
  }
}

TEST(RobotScanTracker, AScanMissingChangesTheTracks) {
  // The same scans without robot 3's (hops 1 on the line: robot 0 never gets it).
  const std::vector<std::vector<int>> line{{1}, {0, 2}, {1, 3}, {2}};
  std::mt19937_64 rng(11);
  const std::vector<ScanStep> recorded = test::random_recorded_scans(rng, 16, 4, 3);
  Tracker central(settings_of(Association::gnn));
  std::vector<RobotScanTracker> trackers;
  for (int i = 0; i < 4; ++i) trackers.emplace_back(i, Tracker(settings_of(Association::gnn)), 1);
  bool differed = false;
  for (std::size_t k = 1; k < recorded.size(); ++k) {
    central.step(recorded[k].stamp, recorded[k].scans);
    for (RobotScanTracker& tracker : trackers)
      tracker.begin_exchange(recorded[k].stamp, recorded[k].scans[static_cast<std::size_t>(tracker.robot())]);
    exchange(trackers, line);
    for (RobotScanTracker& tracker : trackers) tracker.step();
    const std::vector<Track>& robot0 = trackers[0].tracker().tracks();
    differed = differed || robot0.size() != central.tracks().size() ||
               !std::ranges::equal(robot0, central.tracks(), [](const Track& a, const Track& b) {
                 return a.id == b.id && a.estimate.mean == b.estimate.mean;
               });
  }
  EXPECT_TRUE(differed);
}

TEST(RobotScanTracker, RefusesAScanOfAnotherStepAndKeepsNothing) {
  RobotScanTracker tracker(0, Tracker(settings_of(Association::gnn)));
  tracker.begin_exchange(1.0, Scan{.robot = 0});
  const std::vector<SharedScan> late{{Scan{.robot = 1}, 1.0, 0}, {Scan{.robot = 2}, 0.5, 0}};
  EXPECT_EQ(test::where_refused([&] { tracker.receive(late); }), "broadcast[1].stamp");
  EXPECT_EQ(tracker.held().size(), 1u);
  tracker.receive(std::span(late).first(1));
  tracker.receive(std::span(late).first(1));
  EXPECT_EQ(tracker.held().size(), 2u) << "a robot's scan is held once";
  EXPECT_EQ(tracker.held()[1].hops, 1);
  tracker.begin_exchange(1.5, Scan{.robot = 4});
  EXPECT_TRUE(tracker.held().empty()) << "another robot's scan is not its own";
}

}  // namespace
}  // namespace mrtt
