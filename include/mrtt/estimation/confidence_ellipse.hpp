#pragma once
/// The 95 % confidence ellipse of a 2-D position estimate, as every figure, page and marker
/// draws it.

#include <Eigen/Core>

namespace mrtt {

/// P(χ²₂ ≤ 5.991) = 0.95: the squared Mahalanobis radius of the ellipse that holds 95 % of a
/// 2-D Gaussian's mass.
inline constexpr double chi_square_95_2dof = 5.991;

struct ConfidenceEllipse {
  double major = 0.0, minor = 0.0;  ///< semi-axes (m)
  double angle = 0.0;               ///< of the major axis, from +x counter-clockwise (rad)
};

/// Semi-axes sqrt(χ² λ) along the eigenvectors of `covariance`, symmetrised first; eigenvalues
/// that rounding pushed below zero count as zero.
ConfidenceEllipse confidence_ellipse(const Eigen::Matrix2d& covariance);

}  // namespace mrtt
