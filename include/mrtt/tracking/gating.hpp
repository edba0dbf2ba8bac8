#pragma once
/// Gating and the log-likelihood ratio of one track and one detection (DESIGN.md §9).

#include <Eigen/Core>
#include <optional>

#include "mrtt/estimation/ekf.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt {

/// The chi-square quantile of `probability` in (0, 1) for 1 or 2 degrees of freedom:
/// 2: −2 ln(1 − p); 1: the square of the standard normal's (1 + p)/2 quantile.
double chi_square_quantile(double probability, int dimension);

using InnovationCovariance = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;

/// A track's predicted measurement from one scan's pose: what every detection of the scan is
/// compared with. H and R are evaluated at the track's mean, as the EKF update does.
struct PredictedMeasurement {
  SensorKind sensor = SensorKind::range_bearing;
  Measurement value{};            ///< h(ŷ⁻)
  MeasurementJacobian H{};
  Measurement noise_variances{};  ///< diagonal of R
  InnovationCovariance S{};       ///< H P⁻ Hᵀ + R
  InnovationCovariance S_inverse{};
  double log_normaliser = 0.0;    ///< −½ ln det(2π S)

  /// ν = z − h(ŷ⁻), its bearing wrapped.
  Measurement innovation(const Measurement& z) const;
  /// d² = νᵀ S⁻¹ ν.
  double squared_distance(const Measurement& innovation) const;
  /// ln N(ν; 0, S).
  double log_density(const Measurement& innovation) const;
};

/// h, H, R and S of `predicted` seen from `pose`; none at zero range, where the measurement
/// carries no information (the EKF skips it too).
std::optional<PredictedMeasurement> predict_measurement(const Estimate& predicted, SensorKind sensor,
                                                        const Pose& pose, const SensorNoise& noise);

/// A detection inside a track's gate (d² ≤ γ), with its log-likelihood ratio ℓ. Tracks and
/// detections are numbered by the caller.
struct GatedPair {
  int track = 0;
  int detection = 0;
  double ratio = 0.0;  ///< ℓ
};

/// ℓ = ln p_D + ln N(ν; 0, S) − ln(κ + ε) − ln(1 − p_D + ε), ε = 1e-12: "the detection is the
/// track's" against "it is clutter and the track was missed". −∞ when p_D = 0.
double log_likelihood_ratio(double detection_probability, double log_density, double clutter_intensity);

}  // namespace mrtt
