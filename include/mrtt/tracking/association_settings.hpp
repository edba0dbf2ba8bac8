#pragma once
/// The settings of tracking from detections (DESIGN.md §9) as a plain aggregate, validated once.

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>

#include "mrtt/model/sensor.hpp"
#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

enum class Association { gnn, jpda };

/// "gnn" or "jpda".
std::string_view to_string(Association association);
/// The association of that name, or none.
std::optional<Association> parse_association(std::string_view name);

struct AssociationSettings {
  Association association = Association::gnn;
  DetectionModel detection{};
  double clutter_rate = 0.0;       ///< λ: false detections per robot and step
  double clutter_range = 100.0;    ///< m: range extent of the clutter space when max_range is infinite
  double gate_probability = 0.99;  ///< of the chi-square gate
  SensorNoise noise{};             ///< the measurement noise model (h, H and R of sensor.hpp)
  double dt = 1.0;                 ///< s: the step the models' Q is given for
  TargetModel birth_model{};       ///< how tracks started from detections move
  Eigen::Matrix2d birth_covariance = Eigen::Matrix2d::Identity();  ///< m², added to a new track's
  double min_crossing_angle = 10.0 * std::numbers::pi / 180.0;     ///< rad, between two robots' rays
  int confirm_hits = 2;   ///< M of `confirm: [M, N]`
  int confirm_steps = 3;  ///< N
  int miss_limit = 5;
  double max_trace = std::numeric_limits<double>::infinity();  ///< m²
  long long max_joint_events = 100000;                         ///< per JPDA cluster; above it, GNN
  /// A step is refused (LimitExceeded, Limit::tracks) when the tracks it keeps plus those it could
  /// start (every leftover range-and-bearing detection, every pair of two robots' leftover
  /// bearings, two per pair of ranges) exceed this: clutter seen by bearing-only robots starts
  /// tracks quadratically, and each one is gated against every detection of the next step.
  long long max_tracks = 10000;
};

/// Throws InvalidInput naming the field (`detection_probability`, `clutter_rate`, `confirm`, ...)
/// of the first setting out of its range; NaN is out of every range.
void validate(const AssociationSettings& settings);

/// Clutter intensity κ = λ / V of a scan's measurement space (range extent × bearing extent, or
/// the one of them the sensor measures; DESIGN.md §9).
double clutter_intensity(const AssociationSettings& settings, SensorKind sensor, const SensingRegion& region);

}  // namespace mrtt
