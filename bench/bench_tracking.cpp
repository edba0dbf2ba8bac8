// One tracker step at the scale of issue 31: 100 robots with range-and-bearing sensors of 15 m
// range and 500 targets uniform in a square of 126 m (the sparse benchmarks' robot density),
// p_D = 0.9 in the region and λ = 5 clutter detections per robot, every robot detecting every
// target in its region (`measure: region`); range noise 0.01 + 0.001·r m², bearing
// 1e-4 + 1e-5·r rad² (the default noise, 0.1·r rad², would put a whole scan in one JPDA cluster).
// The 500 targets are confirmed tracks; a case is one Tracker::step: gating through the grid of
// track means, association and fusion, births and the life cycle, on 1 thread (docs/tracking.md).
// Argument: 0 GNN, 1 JPDA.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <random>

#include "mrtt/mrtt.hpp"

namespace {

constexpr int robots = 100, targets = 500;
constexpr double side = 126.0, range = 15.0, p_d = 0.9, clutter_rate = 5.0;

struct Step {
  mrtt::Tracker tracker;
  std::vector<mrtt::Scan> scans;
};

Step one_step(mrtt::Association association) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  mrtt::AssociationSettings settings;
  settings.association = association;
  settings.detection.probability = p_d;
  settings.clutter_rate = clutter_rate;
  settings.birth_model = {mrtt::RandomWalk{}, 0.01 * Eigen::Matrix2d::Identity()};
  settings.noise = {{0.01, 0.001}, {1e-4, 1e-5}};
  std::vector<Eigen::Vector2d> truth;
  std::vector<mrtt::KnownTarget> known;
  for (int j = 0; j < targets; ++j) {
    truth.emplace_back(side * unit(rng), side * unit(rng));
    known.push_back({{truth.back() + 0.3 * Eigen::Vector2d(gauss(rng), gauss(rng)), 0.1 * Eigen::Matrix2d::Identity()},
                     settings.birth_model});
  }
  std::vector<mrtt::Scan> scans;
  for (int i = 0; i < robots; ++i) {
    mrtt::Scan scan{i, {side * unit(rng), side * unit(rng), 2 * std::numbers::pi * unit(rng)},
                    mrtt::SensorKind::range_bearing, {range, 2 * std::numbers::pi}, {}};
    for (const Eigen::Vector2d& t : truth) {
      if (!scan.region.contains(scan.pose, t) || unit(rng) >= p_d) continue;
      mrtt::Measurement z = mrtt::measure(scan.sensor, scan.pose, t);
      const mrtt::Measurement v = mrtt::noise_variances(scan.sensor, settings.noise, scan.pose, t);
      for (int r = 0; r < 2; ++r) z(r) += std::sqrt(v(r)) * gauss(rng);
      scan.detections.push_back(z);
    }
    const int clutter = std::poisson_distribution<int>(clutter_rate)(rng);
    for (int k = 0; k < clutter; ++k) {
      mrtt::Measurement z(2);
      z << range * unit(rng), std::numbers::pi * (2 * unit(rng) - 1);
      scan.detections.push_back(z);
    }
    scans.push_back(scan);
  }
  return {mrtt::Tracker(settings, known), scans};
}

void tracker_step(benchmark::State& state) {
  const Step setup = one_step(state.range(0) == 0 ? mrtt::Association::gnn : mrtt::Association::jpda);
  mrtt::TrackerStepReport report;
  for (auto _ : state) {
    state.PauseTiming();
    mrtt::Tracker tracker = setup.tracker;
    state.ResumeTiming();
    report = tracker.step(setup.tracker.settings().dt, setup.scans);
    benchmark::DoNotOptimize(tracker.tracks().data());
  }
  state.counters["detections"] = report.detections;
  state.counters["born"] = static_cast<double>(report.born.size());
  state.counters["gnn_clusters"] = report.gnn_clusters;
}
BENCHMARK(tracker_step)->ArgNames({"jpda"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
