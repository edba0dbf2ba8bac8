#pragma once
/// Where tracks start from detections that no track took (DESIGN.md §9).

#include <optional>
#include <vector>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/tracking/scan.hpp"

namespace mrtt {

/// A range-and-bearing detection's point, with covariance J R Jᵀ (J of the polar-to-Cartesian map,
/// R at that point) plus `birth_covariance`.
Estimate initiate_range_bearing(const Pose& pose, const Detection& z, const SensorNoise& noise,
                                const Eigen::Matrix2d& birth_covariance);

/// Where two bearing rays from different poses cross, ahead of both, when the angle between them
/// is at least `min_angle` (and at most π − min_angle); the covariance is the linearised one of
/// the bearings' noise, plus `birth_covariance`.
std::optional<Estimate> initiate_bearing_pair(const Pose& a, const Detection& za, const Pose& b, const Detection& zb,
                                              const SensorNoise& noise, const Eigen::Matrix2d& birth_covariance,
                                              double min_angle);

/// Both points where two range circles cross (none when they do not, or when the angle between
/// the directions from the two robots is under `min_angle` or over π − min_angle, where the
/// point is ill-determined), each with the linearised covariance plus `birth_covariance`.
std::vector<Estimate> initiate_range_pair(const Pose& a, const Detection& za, const Pose& b, const Detection& zb,
                                          const SensorNoise& noise, const Eigen::Matrix2d& birth_covariance,
                                          double min_angle);

/// How many tracks initiate_tracks could start at most, before any geometry: one per leftover
/// range-and-bearing detection, one per pair of two robots' leftover bearings, two per pair of
/// ranges. A double: the pairs' count can exceed every integer type's range in a hostile input.
double initiation_candidates(const std::vector<Scan>& scans, const std::vector<std::vector<int>>& leftover);

/// The tracks a step's leftover detections start: `leftover[i]` lists the detections of
/// `scans[i]` no track took. Each range-and-bearing detection starts one; each pair of
/// range-only (bearing-only) detections of two different robots starts one where they cross
/// inside both robots' regions; a lone range-only or bearing-only detection starts none.
std::vector<Estimate> initiate_tracks(const std::vector<Scan>& scans, const std::vector<std::vector<int>>& leftover,
                                      const SensorNoise& noise, const Eigen::Matrix2d& birth_covariance,
                                      double min_angle);

}  // namespace mrtt
