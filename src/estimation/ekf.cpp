#include "mrtt/estimation/ekf.hpp"

#include <Eigen/Dense>

namespace mrtt {

namespace {

Eigen::Matrix2d symmetrized(const Eigen::Matrix2d& m) { return 0.5 * (m + m.transpose()); }

}  // namespace

Estimate predict(const Estimate& estimate, const TargetMotion& motion, double dt,
                 const Eigen::Matrix2d& process_noise) {
  const Eigen::Matrix2d G = motion_jacobian(motion, dt);
  return {propagate(motion, estimate.mean, dt),
          symmetrized(G * estimate.covariance * G.transpose() + process_noise)};
}

Estimate update(const Estimate& prior, std::span<const Observation> observations, const SensorNoise& noise) {
  int rows = 0;
  for (const Observation& o : observations) rows += measurement_size(o.sensor);

  Eigen::VectorXd innovation(rows);
  Eigen::MatrixXd H(rows, 2);
  Eigen::VectorXd variances(rows);
  int row = 0;
  for (const Observation& o : observations) {
    const int m = measurement_size(o.sensor);
    const MeasurementJacobian Hi = measurement_jacobian(o.sensor, o.pose, prior.mean);
    if (Hi.isZero()) continue;  // zero range: no information, and R may be singular there
    const Measurement predicted = measure(o.sensor, o.pose, prior.mean);
    Measurement nu = o.value - predicted;
    if (measures_bearing(o.sensor)) nu(m - 1) = wrap_angle(nu(m - 1));
    innovation.segment(row, m) = nu;
    H.middleRows(row, m) = Hi;
    variances.segment(row, m) = noise_variances(o.sensor, noise, o.pose, prior.mean);
    row += m;
  }
  if (row == 0) return prior;
  innovation.conservativeResize(row);
  H.conservativeResize(row, 2);
  variances.conservativeResize(row);

  const Eigen::MatrixXd R = variances.asDiagonal();
  const Eigen::MatrixXd PHt = prior.covariance * H.transpose();
  const Eigen::MatrixXd S = H * PHt + R;
  const Eigen::MatrixXd K = S.llt().solve(PHt.transpose()).transpose();
  const Eigen::Matrix2d I_KH = Eigen::Matrix2d::Identity() - K * H;
  return {prior.mean + K * innovation,
          symmetrized(I_KH * prior.covariance * I_KH.transpose() + K * R * K.transpose())};
}

Eigen::Matrix2d planning_update(const Eigen::Matrix2d& prior_covariance, const Eigen::Matrix2d& added_information) {
  return symmetrized((prior_covariance.inverse() + added_information).inverse());
}

}  // namespace mrtt
