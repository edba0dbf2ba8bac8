// The tracker's steps: against the labelled target bank, the M-of-N and miss rules written out,
// and its input checks.

#include "mrtt/tracking/tracker.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "mrtt/error.hpp"
#include "mrtt/tracking/gating.hpp"
#include "test_support.hpp"

namespace mrtt {
namespace {

const SensorNoise noise{{1e-4, 1e-3}, {1e-5, 1e-5}};

Scan scan_of(int robot, SensorKind kind, const Pose& pose, const std::vector<Eigen::Vector2d>& seen,
             SensingRegion region = {}) {
  Scan s{robot, pose, kind, region, {}};
  for (const Eigen::Vector2d& t : seen) s.detections.push_back(measure(kind, pose, t));
  return s;
}

AssociationSettings quiet_settings() {
  AssociationSettings s;
  s.noise = noise;
  s.birth_model = {RandomWalk{}, 0.01 * Eigen::Matrix2d::Identity()};
  s.birth_covariance = 0.1 * Eigen::Matrix2d::Identity();
  return s;
}

std::string where_of(const std::function<void()>& call) {
  return test::where_refused([&] { call(); });
}

TEST(Tracker, GnnWithCertainDetectionAndNoClutterIsTheLabelledUpdateBitForBit) {
  const std::vector<Eigen::Vector2d> start{{0.0, 0.0}, {20.0, 5.0}, {5.0, 25.0}};
  const TargetModel model{RandomWalk{}, 0.01 * Eigen::Matrix2d::Identity()};
  std::vector<KnownTarget> known;
  std::vector<Estimate> initial;
  for (const Eigen::Vector2d& p : start) {
    initial.push_back({p + Eigen::Vector2d(0.3, -0.2), 0.5 * Eigen::Matrix2d::Identity()});
    known.push_back({initial.back(), model});
  }
  AssociationSettings settings = quiet_settings();
  settings.gate_probability = 1 - 1e-9;  // every true detection in its gate
  Tracker tracker(settings, known);
  TargetBank labelled(std::vector<TargetModel>(3, model), initial, noise, settings.dt);

  const std::vector<std::pair<Pose, SensorKind>> robots{{{-30.0, -30.0, 0.3}, SensorKind::range_bearing},
                                                        {{60.0, 60.0, -2.0}, SensorKind::bearing},
                                                        {{-30.0, 60.0, 1.0}, SensorKind::range}};
  std::mt19937_64 rng(5);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector2d> truth = start;
  for (int step = 1; step <= 12; ++step) {
    const double stamp = step * settings.dt;
    for (Eigen::Vector2d& t : truth) t += 0.1 * Eigen::Vector2d(gauss(rng), gauss(rng));
    std::vector<Scan> scans;
    std::vector<TargetObservation> observations;
    for (int i = 0; i < 3; ++i) {
      Scan scan{i, robots[static_cast<std::size_t>(i)].first, robots[static_cast<std::size_t>(i)].second, {}, {}};
      for (int j = 0; j < 3; ++j) {
        Measurement z = measure(scan.sensor, scan.pose, truth[static_cast<std::size_t>(j)]);
        const Measurement v = noise_variances(scan.sensor, noise, scan.pose, truth[static_cast<std::size_t>(j)]);
        for (int r = 0; r < z.size(); ++r) z(r) += std::sqrt(v(r)) * gauss(rng);
        scan.detections.push_back(z);
        observations.push_back({stamp, j, i, {scan.sensor, scan.pose, z}});
      }
      std::shuffle(scan.detections.begin(), scan.detections.end(), rng);  // no labels, no order
      scans.push_back(scan);
    }
    std::shuffle(scans.begin(), scans.end(), rng);
    labelled.fuse(observations);
    const TrackerStepReport report = tracker.step(stamp, scans);
    EXPECT_TRUE(report.born.empty());
    EXPECT_TRUE(report.deleted.empty());
    ASSERT_EQ(tracker.tracks().size(), 3u);
    for (int j = 0; j < 3; ++j) {
      const Track& track = tracker.tracks()[static_cast<std::size_t>(j)];
      EXPECT_EQ(track.id, j);
      EXPECT_EQ(track.status, TrackStatus::confirmed);
      EXPECT_EQ(track.estimate.mean, labelled.estimate(j).mean) << "step " << step << ", target " << j;
      EXPECT_EQ(track.estimate.covariance, labelled.estimate(j).covariance);
    }
  }
}

TEST(Tracker, ConfirmsAfterHitsInExactlyMOfTheFirstNSteps) {
  const Eigen::Vector2d target(5.0, 5.0);
  const Pose pose{};
  for (const auto& [m, n] : {std::pair{2, 3}, std::pair{3, 5}, std::pair{1, 2}, std::pair{4, 4}}) {
    for (int pattern = 0; pattern < 1 << (n - 1); ++pattern) {  // hits after the birth step
      AssociationSettings settings = quiet_settings();
      settings.detection.probability = 0.9;
      settings.confirm_hits = m;
      settings.confirm_steps = n;
      settings.miss_limit = 100;
      Tracker tracker(settings);
      tracker.step(0.0, {scan_of(0, SensorKind::range_bearing, pose, {target})});
      ASSERT_EQ(tracker.tracks().size(), 1u);
      int hits = 1;
      for (int age = 1; age <= n; ++age) {
        if (age > 1) {
          const bool hit = (pattern >> (age - 2)) & 1;
          hits += hit;
          const TrackerStepReport report = tracker.step(age - 1.0, {scan_of(0, SensorKind::range_bearing, pose,
                                                                            hit ? std::vector{target} : std::vector<Eigen::Vector2d>{})});
          EXPECT_TRUE(report.born.empty());
          if (hits < m && age == n) {  // the last chance is gone
            EXPECT_TRUE(tracker.tracks().empty()) << m << " of " << n << ", pattern " << pattern;
            ASSERT_EQ(report.deleted.size(), 1u);
            EXPECT_EQ(report.deleted[0].status, TrackStatus::deleted);
            break;
          }
        }
        ASSERT_EQ(tracker.tracks().size(), 1u) << m << " of " << n << ", pattern " << pattern << ", age " << age;
        EXPECT_EQ(tracker.tracks()[0].status, hits >= m ? TrackStatus::confirmed : TrackStatus::tentative)
            << m << " of " << n << ", pattern " << pattern << ", age " << age;
        EXPECT_EQ(tracker.tracks()[0].hits, hits);
      }
    }
  }
}

TEST(Tracker, DeletesAfterMissLimitExpectedMisses) {
  const Eigen::Vector2d target(5.0, 5.0);
  AssociationSettings settings = quiet_settings();
  settings.detection.probability = 0.4;
  settings.miss_limit = 4;
  const Pose a{}, b{10.0, 0.0, 0.0};
  const SensingRegion blind{2.0, 2 * std::numbers::pi};  // does not reach the target
  {
    // One robot with p_D 0.4 does not expect the target: no miss counts.
    Tracker tracker(settings, {{{target, Eigen::Matrix2d::Identity()}, settings.birth_model}});
    for (int k = 1; k <= 10; ++k) tracker.step(k, {scan_of(0, SensorKind::range_bearing, a, {})});
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_EQ(tracker.tracks()[0].misses, 0);
  }
  {
    // Two robots (0.8) do; a blind third adds nothing.
    Tracker tracker(settings, {{{target, Eigen::Matrix2d::Identity()}, settings.birth_model}});
    for (int k = 1; k <= settings.miss_limit; ++k) {
      const TrackerStepReport report = tracker.step(k, {scan_of(0, SensorKind::range_bearing, a, {}),
                                                        scan_of(1, SensorKind::range_bearing, b, {}),
                                                        scan_of(2, SensorKind::range_bearing, a, {}, blind)});
      if (k < settings.miss_limit) {
        ASSERT_EQ(tracker.tracks().size(), 1u);
        EXPECT_EQ(tracker.tracks()[0].misses, k);
        EXPECT_EQ(tracker.tracks()[0].status, TrackStatus::confirmed);
      } else {
        EXPECT_TRUE(tracker.tracks().empty());
        ASSERT_EQ(report.deleted.size(), 1u);
        EXPECT_EQ(report.deleted[0].id, 0);
        EXPECT_EQ(report.deleted[0].misses, settings.miss_limit);
      }
    }
  }
  {
    // A hit resets the count.
    Tracker tracker(settings, {{{target, Eigen::Matrix2d::Identity()}, settings.birth_model}});
    const std::vector<Scan> empty{scan_of(0, SensorKind::range_bearing, a, {}), scan_of(1, SensorKind::range_bearing, b, {})};
    for (int k = 1; k <= 3; ++k) tracker.step(k, empty);
    tracker.step(4, {scan_of(0, SensorKind::range_bearing, a, {target})});
    EXPECT_EQ(tracker.tracks()[0].misses, 0);
  }
}

TEST(Tracker, AStepHitsATrackWhenAtLeastHalfTheDetectionsExpectedOfItFoundIt) {
  // Three robots see the target with p_D 0.9 each (1.35 is half of what they expect): the step is
  // a hit with two or three detections, a miss with one or none.
  const Eigen::Vector2d target(5.0, 5.0);
  const std::vector<Pose> poses{{0.0, 0.0, 0.0}, {10.0, 0.0, 2.0}, {5.0, 12.0, -1.5}};
  AssociationSettings settings = quiet_settings();
  settings.detection.probability = 0.9;
  for (int found = 0; found <= 3; ++found) {
    Tracker tracker(settings, {{{target, 0.01 * Eigen::Matrix2d::Identity()}, settings.birth_model}});
    std::vector<Scan> scans;
    for (int i = 0; i < 3; ++i)
      scans.push_back(scan_of(i, SensorKind::range_bearing, poses[static_cast<std::size_t>(i)],
                              i < found ? std::vector{target} : std::vector<Eigen::Vector2d>{}));
    const TrackerStepReport report = tracker.step(1.0, scans);
    EXPECT_TRUE(report.born.empty());
    ASSERT_EQ(tracker.tracks().size(), 1u);
    const bool hit = found >= 0.5 * 3 * 0.9;
    EXPECT_EQ(tracker.tracks()[0].hits, hit ? 2 : 1) << found << " found";
    EXPECT_EQ(tracker.tracks()[0].misses, hit ? 0 : 1) << found << " found";
  }
}

TEST(Tracker, StartsNoTrackFromADetectionInsideATracksGate) {
  // A confirmed track takes the nearer of two detections in its gate; the other is not a
  // newcomer. A detection outside every gate is.
  const Eigen::Vector2d target(5.0, 5.0);
  const Pose pose{0.0, 0.0, 0.0};
  AssociationSettings settings = quiet_settings();
  for (const Association association : {Association::gnn, Association::jpda}) {
    settings.association = association;
    Tracker tracker(settings, {{{target, 0.25 * Eigen::Matrix2d::Identity()}, settings.birth_model}});
    const TrackerStepReport report = tracker.step(
        1.0, {scan_of(0, SensorKind::range_bearing, pose, {target, target + Eigen::Vector2d(0.4, 0.0), {-8.0, 3.0}})});
    ASSERT_EQ(report.born.size(), 1u) << to_string(association);
    EXPECT_NEAR((tracker.tracks().back().estimate.mean - Eigen::Vector2d(-8.0, 3.0)).norm(), 0.0, 1e-9);
  }
}

TEST(Tracker, SeveralRobotsDetectingOneNewcomerStartOneTrack) {
  // Three robots' detections of one new point start one track (the lowest robot's), two apart
  // points two; the same with one robot's detection far off.
  const std::vector<Pose> poses{{0.0, 0.0, 0.0}, {10.0, 0.0, 2.0}, {5.0, 12.0, -1.5}};
  const Eigen::Vector2d a(5.0, 5.0), b(-6.0, 4.0);
  AssociationSettings settings = quiet_settings();
  for (const auto& [points, starts] : {std::pair{std::vector{a, a, a}, 1u}, std::pair{std::vector{a, b, a}, 2u},
                                       std::pair{std::vector{b, a, b}, 2u}}) {
    Tracker tracker(settings);
    std::vector<Scan> scans;
    for (int i = 0; i < 3; ++i)
      scans.push_back(scan_of(i, SensorKind::range_bearing, poses[static_cast<std::size_t>(i)], {points[static_cast<std::size_t>(i)]}));
    const TrackerStepReport report = tracker.step(0.0, scans);
    ASSERT_EQ(report.born.size(), starts);
    EXPECT_NEAR((tracker.tracks()[0].estimate.mean - points[0]).norm(), 0.0, 1e-9);
  }
}

TEST(Tracker, DeletesATentativeTrackOnceAConfirmedTrackIsInItsGate) {
  // A tentative track led towards a confirmed one by detections stays while the two are apart in
  // their joint gate, and goes in the first step their means are inside it; a confirmed track
  // there would stay.
  const Eigen::Vector2d confirmed(0.0, 0.0);
  const Pose pose{0.0, -5.0, 0.0};
  for (const int confirm_hits : {6, 1}) {
    AssociationSettings settings = quiet_settings();
    settings.birth_model = {RandomWalk{}, Eigen::Matrix2d::Identity()};
    settings.confirm_hits = confirm_hits;
    settings.confirm_steps = 10;
    settings.miss_limit = 100;
    Tracker tracker(settings, {{{confirmed, 0.01 * Eigen::Matrix2d::Identity()}, {RandomWalk{}, 1e-6 * Eigen::Matrix2d::Identity()}}});
    const double gate = chi_square_quantile(settings.gate_probability, 2);
    int deleted_at = -1;
    for (int step = 1; step <= 5 && deleted_at < 0; ++step) {
      // Detections at x = 4, 3, 2, 1, then none: the newcomer follows them.
      const std::vector<Eigen::Vector2d> seen = step < 5 ? std::vector{Eigen::Vector2d(5.0 - step, 0.0)} : std::vector<Eigen::Vector2d>{};
      const TrackerStepReport report = tracker.step(step, {scan_of(0, SensorKind::range_bearing, pose, seen)});
      EXPECT_EQ(report.born.size(), step == 1 ? 1u : 0u) << step;
      const Track& first = tracker.tracks()[0];
      if (tracker.tracks().size() == 2) {
        const Track& newcomer = tracker.tracks()[1];
        const Eigen::Vector2d gap = newcomer.estimate.mean - first.estimate.mean;
        const double d2 = gap.dot((newcomer.estimate.covariance + first.estimate.covariance).inverse() * gap);
        EXPECT_TRUE(newcomer.status == TrackStatus::confirmed || d2 > gate) << step << ": d² " << d2;
      } else {
        ASSERT_EQ(report.deleted.size(), 1u);
        EXPECT_EQ(report.deleted[0].id, 1);
        deleted_at = step;
      }
    }
    // Tentative: deleted at the first step the gap is in the gate; confirmed: never.
    EXPECT_EQ(deleted_at, confirm_hits == 6 ? 5 : -1);
  }
}

TEST(Tracker, ClutterAloneRarelyLeavesAConfirmedTrackThatOutlivesMissLimit) {
  // One robot sees only clutter: λ = 2 false detections per step, uniform in range [0, 10] m and
  // bearing. A clutter track is confirmed when M − 1 of its next N − 1 steps hit it, and outlives
  // miss_limit steps after that only if one of them hits it too. Each step hits it with
  // probability q ≤ κ·V_gate, V_gate = π γ √det S of its 2-D gate, S at most 2R + H(B + N Q)Hᵀ
  // (born at a detection: H J R Jᵀ Hᵀ = R) for a track at r ≥ r0. So per seed of T steps
  //   E[such tracks] ≤ T λ (C(N−1, M−1) q^(M−1) · miss_limit · q + r0 / r_max),
  // the last term for the tracks born nearer than r0, whose gates this bound does not hold.
  AssociationSettings settings;
  settings.association = Association::gnn;
  settings.noise = {{0.01, 0.0}, {0.01, 0.0}};  // R = diag(0.01 m², 0.01 rad²) everywhere
  settings.detection.probability = 0.9;
  settings.clutter_rate = 2.0;
  settings.birth_model = {RandomWalk{}, 1e-9 * Eigen::Matrix2d::Identity()};
  settings.birth_covariance = 1e-9 * Eigen::Matrix2d::Identity();
  settings.confirm_hits = 2;  // 2 of 3: false tracks are confirmed (a few per seed), so deletion is exercised
  settings.confirm_steps = 3;
  settings.miss_limit = 3;
  const SensingRegion region{10.0, 2 * std::numbers::pi};
  const Pose pose{};
  const int steps = 40, seeds = 20;

  const double gamma = chi_square_quantile(settings.gate_probability, 2), r0 = 1e-3, r_max = region.max_range;
  const double kappa = clutter_intensity(settings, SensorKind::range_bearing, region);
  const double spread = settings.birth_covariance(0, 0) + settings.confirm_steps * settings.birth_model.process_noise(0, 0);
  const double det_s = (2 * 0.01 + spread) * (2 * 0.01 + spread / (r0 * r0));
  const double q = kappa * std::numbers::pi * gamma * std::sqrt(det_s);
  const double ways = 2.0;  // C(N − 1, M − 1) = C(2, 1)
  const double expected = steps * settings.clutter_rate *
                          (ways * std::pow(q, settings.confirm_hits - 1) * settings.miss_limit * q + r0 / r_max);
  ASSERT_LT(expected, 0.25) << "q " << q;
  // With E ≤ 0.25 per seed, P(such a track) ≤ 0.25 (Markov), and 10 or more of 20 seeds with one
  // has probability below 1.4 %.

  int seeds_with_one = 0, confirmations = 0;
  for (int seed = 0; seed < seeds; ++seed) {
    std::mt19937_64 rng(100 + seed);
    std::poisson_distribution<int> count(settings.clutter_rate);
    std::uniform_real_distribution<double> range(0.0, r_max), bearing(-std::numbers::pi, std::numbers::pi);
    Tracker tracker(settings);
    std::map<int, int> confirmed_at;  // track id: the step it was first seen confirmed (kept after deletion)
    bool outlived = false;
    for (int step = 0; step < steps; ++step) {
      Scan scan{0, pose, SensorKind::range_bearing, region, {}};
      for (int k = count(rng); k > 0; --k) {
        Detection z(2);
        z << range(rng), bearing(rng);
        scan.detections.push_back(z);
      }
      tracker.step(step * settings.dt, {scan});
      for (const Track& t : tracker.tracks()) {
        if (t.status != TrackStatus::confirmed) continue;
        const int since = step - confirmed_at.try_emplace(t.id, step).first->second;
        outlived |= since >= settings.miss_limit;
      }
    }
    seeds_with_one += outlived;
    confirmations += static_cast<int>(confirmed_at.size());
  }
  EXPECT_LE(seeds_with_one, 9) << "expected at most " << expected << " per seed";
  EXPECT_GT(confirmations, seeds) << "clutter does confirm tracks now and then: their deletion is what is tested";
}

TEST(Tracker, DeletesWhenTheCovarianceTraceExceedsItsLimit) {
  AssociationSettings settings = quiet_settings();
  settings.max_trace = 10.0;
  const TargetModel model{RandomWalk{}, 0.5 * Eigen::Matrix2d::Identity()};
  Tracker tracker(settings, {{{{0.0, 0.0}, Eigen::Matrix2d::Identity()}, model}});
  // trace after k steps: 2 + k·1, above 10 from k = 9.
  for (int k = 1; k <= 9; ++k) {
    const TrackerStepReport report = tracker.step(k, {});
    EXPECT_EQ(tracker.tracks().size(), k < 9 ? 1u : 0u) << k;
    EXPECT_EQ(report.deleted.size(), k < 9 ? 0u : 1u) << k;
  }
}

TEST(Tracker, NeverReusesAnId) {
  AssociationSettings settings = quiet_settings();
  settings.confirm_steps = 2;
  settings.confirm_hits = 2;
  settings.detection.probability = 0.4;  // one robot does not expect a track: the known one lives on
  Tracker tracker(settings, {{{{0.0, 0.0}, Eigen::Matrix2d::Identity()}, settings.birth_model}});
  std::set<int> ids{0};
  int last = 0;
  for (int k = 1; k <= 12; ++k) {
    // A new point far from every track each step: it starts a track that dies unconfirmed.
    const Eigen::Vector2d point(100.0 * k, 0.0);
    const TrackerStepReport report = tracker.step(k, {scan_of(0, SensorKind::range_bearing, {}, {point})});
    ASSERT_EQ(report.born.size(), 1u);
    EXPECT_GT(report.born[0], last);
    last = report.born[0];
    EXPECT_TRUE(ids.insert(report.born[0]).second);
    for (const Track& t : tracker.tracks()) EXPECT_TRUE(ids.count(t.id));
  }
  EXPECT_EQ(tracker.tracks().size(), 2u);  // the known target and the newest
}

// Two bearing-only robots' clutter starts a track where any two of their rays cross: the step is
// refused up front when the candidates would exceed max_tracks (the count is the pairs', written
// out), and the refused step leaves the tracker as it was.
TEST(Tracker, RefusesAStepThatCouldStartMoreThanMaxTracks) {
  AssociationSettings settings = quiet_settings();
  const Pose a{0.0, 0.0, 0.0}, b{50.0, 0.0, 0.0};
  Tracker tracker(settings, {{{{25.0, 25.0}, Eigen::Matrix2d::Identity()}, settings.birth_model}});
  const auto rays = [](int robot, const Pose& pose, int count) {
    Scan s{robot, pose, SensorKind::bearing, {}, {}};
    for (int k = 0; k < count; ++k) s.detections.push_back(Detection::Constant(1, 0.1 + 0.02 * k));
    return s;
  };
  // 30 × 40 pairs, the known track taking at most one of each robot's rays: at least 29 × 39.
  settings.max_tracks = 29 * 39;
  Tracker limited(settings, {{{{25.0, 25.0}, Eigen::Matrix2d::Identity()}, settings.birth_model}});
  const std::vector<Track> before = limited.tracks();
  try {
    limited.step(1.0, {rays(0, a, 30), rays(1, b, 40)});
    FAIL() << "the step was not refused";
  } catch (const LimitExceeded& refusal) {
    EXPECT_EQ(refusal.kind(), Limit::tracks);
    EXPECT_GE(refusal.needed(), 1.0 + 29.0 * 39.0);
    EXPECT_LE(refusal.needed(), 1.0 + 30.0 * 40.0);
    EXPECT_EQ(refusal.limit(), 29.0 * 39.0);
  }
  EXPECT_EQ(limited.time(), 0.0);
  ASSERT_EQ(limited.tracks().size(), before.size());
  EXPECT_EQ(limited.tracks()[0].estimate.mean, before[0].estimate.mean);
  EXPECT_EQ(limited.tracks()[0].age, before[0].age);
  // Under the default limit the same step runs, and starts a track per crossing ahead of both.
  const TrackerStepReport report = tracker.step(1.0, {rays(0, a, 30), rays(1, b, 40)});
  EXPECT_GT(report.born.size(), 0u);
  EXPECT_LE(tracker.tracks().size(), 1u + 30u * 40u);
}

TEST(Tracker, JpdaOfOneCertainDetectionIsTheEkfUpdate) {
  AssociationSettings settings = quiet_settings();
  const KnownTarget known{{{3.0, 4.0}, Eigen::Matrix2d::Identity()}, settings.birth_model};
  const std::vector<Scan> scans{scan_of(0, SensorKind::range_bearing, {}, {{3.5, 3.8}}),
                                scan_of(1, SensorKind::bearing, {10.0, 0.0, 1.0}, {{3.5, 3.8}})};
  Tracker gnn(settings, {known});
  settings.association = Association::jpda;
  Tracker jpda(settings, {known});
  gnn.step(1.0, {scans[0]});
  jpda.step(1.0, {scans[0]});
  EXPECT_TRUE(jpda.tracks()[0].estimate.mean.isApprox(gnn.tracks()[0].estimate.mean, 1e-12));
  EXPECT_TRUE(jpda.tracks()[0].estimate.covariance.isApprox(gnn.tracks()[0].estimate.covariance, 1e-12));
  EXPECT_EQ(jpda.tracks()[0].hits, 2);
}

TEST(Tracker, JpdaAboveMaxJointEventsAssociatesByGnnAndSaysSo) {
  AssociationSettings settings = quiet_settings();
  settings.detection.probability = 0.9;
  settings.clutter_rate = 1.0;
  const std::vector<KnownTarget> known{{{{0.0, 5.0}, Eigen::Matrix2d::Identity()}, settings.birth_model},
                                       {{{1.0, 5.0}, Eigen::Matrix2d::Identity()}, settings.birth_model},
                                       {{{30.0, 5.0}, Eigen::Matrix2d::Identity()}, settings.birth_model}};
  const Scan scan = scan_of(0, SensorKind::range_bearing, {}, {{0.2, 5.1}, {0.9, 4.8}, {30.1, 5.0}});
  Tracker gnn(settings, known);
  settings.association = Association::jpda;
  settings.max_joint_events = 2;  // the close pair's cluster has 7 events, the far track's 2
  Tracker jpda(settings, known);
  gnn.step(1.0, {scan});
  const TrackerStepReport report = jpda.step(1.0, {scan});
  EXPECT_EQ(report.gnn_clusters, 1);
  for (int j = 0; j < 2; ++j) {
    EXPECT_EQ(jpda.tracks()[static_cast<std::size_t>(j)].estimate.mean, gnn.tracks()[static_cast<std::size_t>(j)].estimate.mean);
    EXPECT_EQ(jpda.tracks()[static_cast<std::size_t>(j)].estimate.covariance,
              gnn.tracks()[static_cast<std::size_t>(j)].estimate.covariance);
  }
}

TEST(Tracker, SeesExactlyTheTracksInsideEachRegion) {
  // Tracks on a 3 m lattice around limited-range robots, each detected where it is: a track takes
  // its detection exactly when its mean is inside the scan's region.
  AssociationSettings settings = quiet_settings();
  settings.detection.probability = 0.9;
  std::vector<KnownTarget> known;
  for (int x = -12; x <= 12; ++x)
    for (int y = -12; y <= 12; ++y)
      known.push_back({{{3.0 * x + 0.1 * y, 3.0 * y}, 0.01 * Eigen::Matrix2d::Identity()}, settings.birth_model});
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    const Pose pose{60 * unit(rng) - 30, 60 * unit(rng) - 30, 7 * unit(rng) - 3.5};
    const SensingRegion region{2.0 + 20.0 * unit(rng), trial % 2 ? 2 * std::numbers::pi : 0.3 + 3.0 * unit(rng)};
    Tracker tracker(settings, known);
    std::vector<Eigen::Vector2d> points;
    for (const KnownTarget& k : known)
      if (k.estimate.mean != Eigen::Vector2d(pose.x, pose.y)) points.push_back(k.estimate.mean);
    const TrackerStepReport report =
        tracker.step(1.0, {scan_of(0, SensorKind::range_bearing, pose, points, region)});
    std::size_t outside = 0;
    for (std::size_t j = 0; j < known.size(); ++j) {
      const bool inside = region.contains(pose, known[j].estimate.mean);
      outside += !inside;
      EXPECT_EQ(tracker.tracks()[j].hits, inside ? 2 : 1) << j;
    }
    // Each detection no track took sits on a confirmed track: a duplicate, not a newcomer.
    EXPECT_TRUE(report.born.empty()) << outside << " outside";
      }
}

TEST(TrackerInput, NamesTheBadSetting) {
  const auto named = [](const std::function<void(AssociationSettings&)>& change) {
    AssociationSettings s = quiet_settings();
    change(s);
    return where_of([&] { Tracker tracker(s); });
  };
  EXPECT_EQ(named([](AssociationSettings&) {}), "accepted");
  EXPECT_EQ(named([](AssociationSettings& s) { s.detection.probability = 0.0; }), "detection_probability");
  EXPECT_EQ(named([](AssociationSettings& s) { s.detection.probability = 1.5; }), "detection_probability");
  EXPECT_EQ(named([](AssociationSettings& s) { s.detection.probability = std::nan(""); }), "detection_probability");
  EXPECT_EQ(named([](AssociationSettings& s) { s.detection.edge_probability = 0.0; }), "p_edge");
  EXPECT_EQ(named([](AssociationSettings& s) { s.clutter_rate = -1.0; }), "clutter_rate");
  EXPECT_EQ(named([](AssociationSettings& s) { s.clutter_rate = std::nan(""); }), "clutter_rate");
  EXPECT_EQ(named([](AssociationSettings& s) { s.confirm_hits = 3, s.confirm_steps = 2; }), "confirm");
  EXPECT_EQ(named([](AssociationSettings& s) { s.gate_probability = 1.0; }), "gate_probability");
  EXPECT_EQ(named([](AssociationSettings& s) { s.miss_limit = 0; }), "miss_limit");
  EXPECT_EQ(named([](AssociationSettings& s) { s.max_trace = std::nan(""); }), "max_trace");
  EXPECT_EQ(named([](AssociationSettings& s) { s.max_joint_events = 0; }), "max_joint_events");
  EXPECT_EQ(named([](AssociationSettings& s) { s.max_tracks = 0; }), "max_tracks");
  EXPECT_EQ(named([](AssociationSettings& s) { s.birth_covariance(0, 1) = 5.0; }), "birth_covariance");
}

TEST(TrackerInput, NamesTheBadScanOrStamp) {
  Tracker tracker(quiet_settings());
  Scan scan = scan_of(0, SensorKind::range_bearing, {}, {{1.0, 1.0}, {2.0, 2.0}});
  scan.detections[1](0) = std::nan("");
  EXPECT_EQ(where_of([&] { tracker.step(1.0, {scan}); }), "scans[0].detections[1]");
  Scan wrong = scan_of(0, SensorKind::bearing, {}, {{1.0, 1.0}});
  wrong.detections[0] = Measurement::Zero(2);
  EXPECT_EQ(where_of([&] { tracker.step(1.0, {scan_of(1, SensorKind::range, {}, {}), wrong}); }), "scans[1].detections[0]");
  Scan lost = scan_of(0, SensorKind::range, {}, {});
  lost.pose.theta = std::numeric_limits<double>::infinity();
  EXPECT_EQ(where_of([&] { tracker.step(1.0, {lost}); }), "scans[0].pose");
  tracker.step(2.0, {});
  EXPECT_EQ(where_of([&] { tracker.step(1.5, {}); }), "stamp");
  EXPECT_EQ(where_of([&] { tracker.step(std::nan(""), {}); }), "stamp");
  EXPECT_EQ(tracker.time(), 2.0);
}

}  // namespace
}  // namespace mrtt
