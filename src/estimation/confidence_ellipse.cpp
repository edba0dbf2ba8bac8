#include "mrtt/estimation/confidence_ellipse.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace mrtt {

ConfidenceEllipse confidence_ellipse(const Eigen::Matrix2d& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(0.5 * (covariance + covariance.transpose()));
  const Eigen::Vector2d values = eigen.eigenvalues().cwiseMax(0.0);  // increasing
  const Eigen::Vector2d axis = eigen.eigenvectors().col(1);
  return {std::sqrt(chi_square_95_2dof * values(1)), std::sqrt(chi_square_95_2dof * values(0)),
          std::atan2(axis.y(), axis.x())};
}

}  // namespace mrtt
