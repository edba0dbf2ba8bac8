// JPDA's marginals against a direct enumeration of a scan's joint events with the weights of
// DESIGN.md §9, and its update against the EKF and the PDA formula written out.

#include "mrtt/tracking/jpda.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <random>

#include "test_support.hpp"

namespace mrtt {
namespace {

TEST(Jpda, MarginalsAreThoseOfEveryJointEventOfTheScan) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    const int tracks = 1 + static_cast<int>(rng() % 5), detections = 1 + static_cast<int>(rng() % 6);
    std::vector<double> p_d(static_cast<std::size_t>(tracks));
    for (double& p : p_d) p = 0.3 + 0.65 * unit(rng);
    const double kappa = 0.01 + unit(rng);
    std::vector<GatedPair> pairs = test::random_gated_pairs(rng, tracks, detections, 0.5, -4.0, 1.0);
    std::map<std::pair<int, int>, double> density;  // N(ν; 0, S) of each gated pair
    for (GatedPair& p : pairs) {
      density[{p.track, p.detection}] = std::exp(p.ratio);
      p.ratio = log_likelihood_ratio(p_d[static_cast<std::size_t>(p.track)], p.ratio, kappa);
    }

    // The whole scan's events, weighted Π p_D N · Π (1 − p_D) · κ^clutter.
    std::map<std::pair<int, int>, double> pair_weight;
    std::vector<double> track_weight(static_cast<std::size_t>(tracks), 0.0), clutter_weight(static_cast<std::size_t>(detections), 0.0);
    double total = 0.0;
    test::for_each_partial_matching(
        detections, tracks, [&](int j, int k) { return density.count({j, k}) > 0; },
        [&](const std::vector<int>& track_of) {
          double w = 1.0;
          std::vector<bool> detected(static_cast<std::size_t>(tracks), false);
          for (int k = 0; k < detections; ++k) {
            const int j = track_of[static_cast<std::size_t>(k)];
            if (j < 0) {
              w *= kappa;
            } else {
              w *= p_d[static_cast<std::size_t>(j)] * density.at({j, k});
              detected[static_cast<std::size_t>(j)] = true;
            }
          }
          for (int j = 0; j < tracks; ++j)
            if (!detected[static_cast<std::size_t>(j)]) w *= 1.0 - p_d[static_cast<std::size_t>(j)];
          total += w;
          for (int k = 0; k < detections; ++k) {
            const int j = track_of[static_cast<std::size_t>(k)];
            if (j < 0) {
              clutter_weight[static_cast<std::size_t>(k)] += w;
            } else {
              pair_weight[{j, k}] += w;
              track_weight[static_cast<std::size_t>(j)] += w;
            }
          }
        });

    for (const GatedCluster& cluster : gated_clusters(pairs)) {
      const std::optional<JointMarginals> m = joint_marginals(cluster, 100000);
      ASSERT_TRUE(m);
      for (std::size_t p = 0; p < cluster.pairs.size(); ++p)
        EXPECT_NEAR(m->pair[p], pair_weight[std::pair(cluster.pairs[p].track, cluster.pairs[p].detection)] / total, 1e-9);
      for (std::size_t t = 0; t < cluster.tracks.size(); ++t)
        EXPECT_NEAR(m->missed[t], 1.0 - track_weight[static_cast<std::size_t>(cluster.tracks[t])] / total, 1e-9);
      for (std::size_t d = 0; d < cluster.detections.size(); ++d)
        EXPECT_NEAR(m->clutter[d], clutter_weight[static_cast<std::size_t>(cluster.detections[d])] / total, 1e-9);

      long long events = 0;  // the cluster's own events, counted by the oracle
      test::for_each_partial_matching(
          detections, tracks,
          [&](int j, int k) {
            for (const GatedPair& p : cluster.pairs)
              if (p.track == j && p.detection == k) return true;
            return false;
          },
          [&](const std::vector<int>&) { ++events; });
      EXPECT_EQ(m->events, events);
      EXPECT_FALSE(joint_marginals(cluster, events - 1)) << "a cluster above max_events is not enumerated";
    }
  }
}

TEST(Jpda, HandlesRatiosThatWouldOverflowAsWeights) {
  GatedCluster cluster{{0, 1}, {0}, {{0, 0, 800.0}, {1, 0, 790.0}}};
  const std::optional<JointMarginals> m = joint_marginals(cluster, 10);
  ASSERT_TRUE(m);
  const double odds = std::exp(-10.0);
  EXPECT_NEAR(m->pair[0], 1.0 / (1.0 + odds), 1e-12);
  EXPECT_NEAR(m->pair[1], odds / (1.0 + odds), 1e-12);
  EXPECT_NEAR(m->clutter[0], 0.0, 1e-300);
}

struct PdaCase {
  Estimate predicted{{4.0, 3.0}, Eigen::Matrix2d{{0.9, 0.2}, {0.2, 0.6}}};
  Pose pose{0.5, -0.5, 0.3};
  SensorNoise noise{{0.02, 0.01}, {0.002, 0.001}};
  PredictedMeasurement m = *predict_measurement(predicted, SensorKind::range_bearing, pose, noise);
  Measurement detection(double dr, double db) const {
    Measurement z(2);
    z << m.value(0) + dr, m.value(1) + db;
    return z;
  }
};

TEST(PdaUpdate, WithOneCertainDetectionIsTheEkfUpdate) {
  const PdaCase c;
  const Measurement z = c.detection(0.4, -0.03);
  const Measurement nu = c.m.innovation(z);
  const double one = 1.0;
  const Estimate pda = pda_update(c.predicted, c.m, {&nu, 1}, {&one, 1}, 0.0);
  const Observation o{SensorKind::range_bearing, c.pose, z};
  const Estimate ekf = update(c.predicted, {&o, 1}, c.noise);
  EXPECT_TRUE(pda.mean.isApprox(ekf.mean, 1e-12));
  EXPECT_TRUE(pda.covariance.isApprox(ekf.covariance, 1e-12));
}

TEST(PdaUpdate, WhenCertainlyMissedKeepsThePrediction) {
  const PdaCase c;
  const Estimate pda = pda_update(c.predicted, c.m, {}, {}, 1.0);
  EXPECT_TRUE(pda.mean.isApprox(c.predicted.mean, 1e-15));
  EXPECT_TRUE(pda.covariance.isApprox(c.predicted.covariance, 1e-15));
}

TEST(PdaUpdate, IsTheDirectFormula) {
  const PdaCase c;
  const std::vector<Measurement> innovations{c.m.innovation(c.detection(0.4, -0.03)),
                                             c.m.innovation(c.detection(-0.2, 0.05)),
                                             c.m.innovation(c.detection(0.1, 0.01))};
  const std::vector<double> beta{0.5, 0.2, 0.1};
  const double beta0 = 0.2;
  const Estimate pda = pda_update(c.predicted, c.m, innovations, beta, beta0);

  // Bar-Shalom's form: P⁺ = β₀P + (1 − β₀)(P − K S Kᵀ) + K(Σ β ν νᵀ − ν̄ ν̄ᵀ)Kᵀ.
  const Eigen::MatrixXd P = c.predicted.covariance, H = c.m.H, S = c.m.S;
  const Eigen::MatrixXd K = P * H.transpose() * S.inverse();
  Eigen::VectorXd combined = Eigen::VectorXd::Zero(2);
  Eigen::MatrixXd second = Eigen::MatrixXd::Zero(2, 2);
  for (std::size_t k = 0; k < beta.size(); ++k) {
    combined += beta[k] * Eigen::VectorXd(innovations[k]);
    second += beta[k] * Eigen::VectorXd(innovations[k]) * Eigen::VectorXd(innovations[k]).transpose();
  }
  const Eigen::MatrixXd expected_covariance =
      beta0 * P + (1 - beta0) * (P - K * S * K.transpose()) + K * (second - combined * combined.transpose()) * K.transpose();
  EXPECT_TRUE(pda.mean.isApprox(c.predicted.mean + K * combined, 1e-12));
  EXPECT_TRUE(pda.covariance.isApprox(expected_covariance, 1e-10));
}

}  // namespace
}  // namespace mrtt
