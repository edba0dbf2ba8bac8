#pragma once
/// Scalar measures of a covariance's size, and the tracking quality they define.

#include <Eigen/Core>
#include <optional>
#include <string_view>

namespace mrtt {

enum class Metric { trace, logdet, max_eigenvalue };

/// "trace", "logdet" or "max_eigenvalue".
std::string_view to_string(Metric metric);
std::optional<Metric> parse_metric(std::string_view name);

/// f(P) for a symmetric positive definite 2×2 covariance (closed form).
double metric_value(Metric metric, const Eigen::Matrix2d& covariance);

/// Tracking quality q = f(P⁻) − f(P⁺): how much the update shrinks the covariance.
double quality(Metric metric, const Eigen::Matrix2d& prior, const Eigen::Matrix2d& posterior);

}  // namespace mrtt
