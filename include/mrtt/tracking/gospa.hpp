#pragma once
/// The GOSPA metric between true targets and confirmed tracks, and track switches (DESIGN.md §9).

#include <Eigen/Core>
#include <span>
#include <vector>

namespace mrtt {

/// GOSPA with p = 2, α = 2 and cut-off c: d² = min over partial assignments of
/// Σ_assigned ‖x − y‖² + (c²/2)(|X| + |Y| − 2·assigned), only pairs closer than c assigned.
struct Gospa {
  double distance = 0.0;      ///< d
  double localisation = 0.0;  ///< Σ_assigned ‖x − y‖²
  double missed = 0.0;        ///< (c²/2) · unassigned truths
  double false_tracks = 0.0;  ///< (c²/2) · unassigned tracks
  std::vector<int> track_of_truth;  ///< the estimate each truth is paired with, -1: none
};

/// Throws InvalidInput on a cut-off that is not positive and finite or a non-finite point.
Gospa gospa(std::span<const Eigen::Vector2d> truths, std::span<const Eigen::Vector2d> estimates, double cutoff);

/// Track switches over a run: `partner_ids[s][t]` is the id of the track true target t is paired
/// with at step s (-1: none; every step lists the same targets). A switch is a change of a
/// target's partner between consecutive steps where it has one.
int count_track_switches(const std::vector<std::vector<int>>& partner_ids);

}  // namespace mrtt
