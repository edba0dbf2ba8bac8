#include "mrtt/tracking/initiation.hpp"

#include <Eigen/LU>
#include <cmath>

namespace mrtt {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

Eigen::Vector2d position(const Pose& pose) { return {pose.x, pose.y}; }

/// Where two scalar measurements cross, from their constraint rows: `rows` maps a small move of the
/// point to the two measurements' changes, so the point's covariance is rows⁻¹ R rows⁻ᵀ.
Estimate crossing(const Eigen::Vector2d& point, const Eigen::Matrix2d& rows, double variance_a, double variance_b,
                  const Eigen::Matrix2d& birth_covariance) {
  const Eigen::Matrix2d J = rows.inverse();
  const Eigen::Matrix2d covariance = J * Eigen::Vector2d(variance_a, variance_b).asDiagonal() * J.transpose();
  return {point, 0.5 * (covariance + covariance.transpose()) + birth_covariance};
}

}  // namespace

Estimate initiate_range_bearing(const Pose& pose, const Detection& z, const SensorNoise& noise,
                                const Eigen::Matrix2d& birth_covariance) {
  const double r = z(0), heading = pose.theta + z(1), c = std::cos(heading), s = std::sin(heading);
  const Eigen::Vector2d point = position(pose) + r * Eigen::Vector2d(c, s);
  Eigen::Matrix2d J;
  J << c, -r * s, s, r * c;
  const Measurement variances = noise_variances(SensorKind::range_bearing, noise, pose, point);
  const Eigen::Matrix2d covariance = J * variances.asDiagonal() * J.transpose();
  return {point, 0.5 * (covariance + covariance.transpose()) + birth_covariance};
}

std::optional<Estimate> initiate_bearing_pair(const Pose& a, const Detection& za, const Pose& b, const Detection& zb,
                                              const SensorNoise& noise, const Eigen::Matrix2d& birth_covariance,
                                              double min_angle) {
  const double heading_a = a.theta + za(0), heading_b = b.theta + zb(0);
  const Eigen::Vector2d da(std::cos(heading_a), std::sin(heading_a)), db(std::cos(heading_b), std::sin(heading_b));
  const double sine = cross(da, db);  // of the angle between the rays
  if (!(std::abs(sine) >= std::sin(min_angle))) return std::nullopt;
  const Eigen::Vector2d gap = position(b) - position(a);
  const double ta = cross(gap, db) / sine, tb = cross(gap, da) / sine;
  if (!(ta > 0.0 && tb > 0.0)) return std::nullopt;  // the lines cross behind a robot
  const Eigen::Vector2d point = position(a) + ta * da;
  // A bearing's line holds n·(p − robot) = 0, n its normal; turning it by δ moves that by t·δ.
  Eigen::Matrix2d rows;
  rows << -da.y() / ta, da.x() / ta, -db.y() / tb, db.x() / tb;
  return crossing(point, rows, noise_variances(SensorKind::bearing, noise, a, point)(0),
                  noise_variances(SensorKind::bearing, noise, b, point)(0), birth_covariance);
}

std::vector<Estimate> initiate_range_pair(const Pose& a, const Detection& za, const Pose& b, const Detection& zb,
                                          const SensorNoise& noise, const Eigen::Matrix2d& birth_covariance,
                                          double min_angle) {
  const double ra = za(0), rb = zb(0);
  const Eigen::Vector2d gap = position(b) - position(a);
  const double d = gap.norm();
  if (!(ra > 0.0 && rb > 0.0 && d > 0.0)) return {};
  const double along = (ra * ra - rb * rb + d * d) / (2.0 * d), across_squared = ra * ra - along * along;
  if (!(across_squared > 0.0)) return {};
  const Eigen::Vector2d unit = gap / d, middle = position(a) + along * unit, normal(-unit.y(), unit.x());
  std::vector<Estimate> starts;
  for (const double side : {1.0, -1.0}) {
    const Eigen::Vector2d point = middle + side * std::sqrt(across_squared) * normal;
    const Eigen::Vector2d ua = (point - position(a)) / ra, ub = (point - position(b)) / rb;
    if (!(std::abs(cross(ua, ub)) >= std::sin(min_angle))) return {};  // both points share the angle
    Eigen::Matrix2d rows;  // a range changes by u·δp
    rows << ua.transpose(), ub.transpose();
    starts.push_back(crossing(point, rows, noise_variances(SensorKind::range, noise, a, point)(0),
                              noise_variances(SensorKind::range, noise, b, point)(0), birth_covariance));
  }
  return starts;
}

double initiation_candidates(const std::vector<Scan>& scans, const std::vector<std::vector<int>>& leftover) {
  double candidates = 0.0;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const auto here = static_cast<double>(leftover[i].size());
    if (scans[i].sensor == SensorKind::range_bearing) {
      candidates += here;
      continue;
    }
    const double per_pair = scans[i].sensor == SensorKind::range ? 2.0 : 1.0;
    for (std::size_t j = i + 1; j < scans.size(); ++j)
      if (scans[j].sensor == scans[i].sensor && scans[j].robot != scans[i].robot)
        candidates += per_pair * here * static_cast<double>(leftover[j].size());
  }
  return candidates;
}

std::vector<Estimate> initiate_tracks(const std::vector<Scan>& scans, const std::vector<std::vector<int>>& leftover,
                                      const SensorNoise& noise, const Eigen::Matrix2d& birth_covariance,
                                      double min_angle) {
  std::vector<Estimate> starts;
  for (std::size_t i = 0; i < scans.size(); ++i) {
    const Scan& scan = scans[i];
    if (scan.sensor == SensorKind::range_bearing) {
      for (const int k : leftover[i])
        starts.push_back(initiate_range_bearing(scan.pose, scan.detections[static_cast<std::size_t>(k)], noise,
                                                birth_covariance));
      continue;
    }
    for (std::size_t j = i + 1; j < scans.size(); ++j) {
      const Scan& other = scans[j];
      if (other.sensor != scan.sensor || other.robot == scan.robot) continue;
      for (const int k : leftover[i]) {
        for (const int l : leftover[j]) {
          const Detection& z = scan.detections[static_cast<std::size_t>(k)];
          const Detection& w = other.detections[static_cast<std::size_t>(l)];
          std::vector<Estimate> found;
          if (scan.sensor == SensorKind::bearing) {
            if (auto start = initiate_bearing_pair(scan.pose, z, other.pose, w, noise, birth_covariance, min_angle))
              found.push_back(*start);
          } else {
            found = initiate_range_pair(scan.pose, z, other.pose, w, noise, birth_covariance, min_angle);
          }
          for (const Estimate& start : found)
            if (scan.region.contains(scan.pose, start.mean) && other.region.contains(other.pose, start.mean))
              starts.push_back(start);
        }
      }
    }
  }
  return starts;
}

}  // namespace mrtt
