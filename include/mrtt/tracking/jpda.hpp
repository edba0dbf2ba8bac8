#pragma once
/// Joint probabilistic data association of one scan (DESIGN.md §9).

#include <optional>
#include <span>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/tracking/cluster.hpp"
#include "mrtt/tracking/gating.hpp"

namespace mrtt {

/// The marginal association probabilities of one cluster.
struct JointMarginals {
  std::vector<double> pair;      ///< β_kj, one per cluster pair, in the cluster's order
  std::vector<double> missed;    ///< β_0j, one per cluster track
  std::vector<double> clutter;   ///< one per cluster detection: the probability that it is clutter
  long long events = 0;          ///< the joint events enumerated
};

/// Enumerates every feasible joint event of `cluster` (each detection to one gated track or to
/// clutter, each track at most one detection). An event's weight is
/// Π_assigned p_D N(ν; 0, S) · Π_missed (1 − p_D) · κ^clutter, which, divided by the same factor
/// for the all-clutter event, is Π_assigned exp(ℓ); normalised, the weights give the marginals.
/// Empty when the cluster has more than `max_events` events (none is enumerated past it).
std::optional<JointMarginals> joint_marginals(const GatedCluster& cluster, long long max_events);

/// The probabilistic data association update of one track from one scan: with K = P⁻ Hᵀ S⁻¹,
/// mean ŷ⁻ + K Σ β_k ν_k; covariance β_0 P⁻ + (1 − β_0) P_c + K (Σ β_k ν_k ν_kᵀ − ν ν_cᵀ) Kᵀ,
/// P_c the updated covariance of one detection (Joseph form, as the EKF's).
Estimate pda_update(const Estimate& predicted, const PredictedMeasurement& measurement,
                    std::span<const Measurement> innovations, std::span<const double> probabilities,
                    double missed_probability);

}  // namespace mrtt
