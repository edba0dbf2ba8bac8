#pragma once
/// Extended Kalman filter for one target's 2-D position.

#include <Eigen/Core>
#include <span>

#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/model/target_motion.hpp"

namespace mrtt {

/// Gaussian estimate of a target position.
struct Estimate {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Identity();
};

/// One robot's measurement of the target, taken from `pose`.
struct Observation {
  SensorKind sensor = SensorKind::range_bearing;
  Pose pose{};
  Measurement value{};
};

/// Prediction: mean ← g(mean), P ← G P Gᵀ + Q.
Estimate predict(const Estimate& estimate, const TargetMotion& motion, double dt,
                 const Eigen::Matrix2d& process_noise);

/// Update with the stacked measurements of any number of robots (Joseph form, so the
/// covariance stays symmetric positive definite). Jacobians and noise are evaluated at the
/// prior mean; bearing innovations are wrapped. A robot at zero range from the mean adds nothing.
Estimate update(const Estimate& prior, std::span<const Observation> observations, const SensorNoise& noise);

/// Posterior covariance of the planning update in information form,
/// P⁺ = (P⁻⁻¹ + Σ Hᵀ R⁻¹ H)⁻¹, for a hypothetical team whose summed information is given.
Eigen::Matrix2d planning_update(const Eigen::Matrix2d& prior_covariance, const Eigen::Matrix2d& added_information);

}  // namespace mrtt
