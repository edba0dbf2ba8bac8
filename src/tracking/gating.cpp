#include "mrtt/tracking/gating.hpp"

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt {

namespace {

/// The w >= 0 with erfc(w) = q, q in (0, 1], by bisection to the last bit: erfc is decreasing,
/// and working with q = 1 − p keeps the precision of probabilities close to 1.
double inverse_erfc(double q) {
  double low = 0.0, high = 30.0;  // erfc(30) underflows to 0, below any positive q
  for (;;) {
    const double mid = 0.5 * (low + high);
    if (mid == low || mid == high) return mid;
    (std::erfc(mid) > q ? low : high) = mid;
  }
}

}  // namespace

double chi_square_quantile(double probability, int dimension) {
  if (!(probability > 0.0 && probability < 1.0))
    throw InvalidInput("gate_probability", "must be in (0, 1), got " + std::to_string(probability));
  const double q = 1.0 - probability;
  if (dimension == 2) return -2.0 * std::log(q);  // the exponential with mean 2
  if (dimension == 1) {
    const double w = inverse_erfc(q);  // P(|X| <= x) = erf(x/√2) = p for X standard normal
    return 2.0 * w * w;
  }
  throw InvalidInput("dimension", "must be 1 or 2, got " + std::to_string(dimension));
}

Measurement PredictedMeasurement::innovation(const Measurement& z) const {
  Measurement nu = z - value;
  if (measures_bearing(sensor)) nu(nu.size() - 1) = wrap_angle(nu(nu.size() - 1));
  return nu;
}

double PredictedMeasurement::squared_distance(const Measurement& nu) const { return nu.dot(S_inverse * nu); }

double PredictedMeasurement::log_density(const Measurement& nu) const {
  return log_normaliser - 0.5 * squared_distance(nu);
}

std::optional<PredictedMeasurement> predict_measurement(const Estimate& predicted, SensorKind sensor,
                                                        const Pose& pose, const SensorNoise& noise) {
  PredictedMeasurement m;
  m.sensor = sensor;
  m.H = measurement_jacobian(sensor, pose, predicted.mean);
  if (m.H.isZero()) return std::nullopt;
  m.value = measure(sensor, pose, predicted.mean);
  m.noise_variances = noise_variances(sensor, noise, pose, predicted.mean);
  m.S = m.H * predicted.covariance * m.H.transpose();
  m.S.diagonal() += m.noise_variances;
  m.S_inverse = m.S.inverse();
  const double dimension = static_cast<double>(m.value.size());
  m.log_normaliser = -0.5 * (dimension * std::log(2.0 * std::numbers::pi) + std::log(m.S.determinant()));
  return m;
}

double log_likelihood_ratio(double detection_probability, double log_density, double clutter_intensity) {
  constexpr double epsilon = 1e-12;
  if (detection_probability <= 0.0) return -std::numeric_limits<double>::infinity();
  return std::log(detection_probability) + log_density - std::log(clutter_intensity + epsilon) -
         std::log(1.0 - detection_probability + epsilon);
}

}  // namespace mrtt
