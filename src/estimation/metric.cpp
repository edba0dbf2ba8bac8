#include "mrtt/estimation/metric.hpp"

#include <cmath>

#include "enum_names.hpp"

namespace mrtt {

namespace {

constexpr detail::EnumNames<Metric, 3> metric_names{{
    {Metric::trace, "trace"}, {Metric::logdet, "logdet"}, {Metric::max_eigenvalue, "max_eigenvalue"}}};

}  // namespace

std::string_view to_string(Metric metric) { return detail::name_of(metric_names, metric); }

std::optional<Metric> parse_metric(std::string_view name) { return detail::value_named(metric_names, name); }

double metric_value(Metric metric, const Eigen::Matrix2d& covariance) {
  const double a = covariance(0, 0), b = 0.5 * (covariance(0, 1) + covariance(1, 0)), c = covariance(1, 1);
  switch (metric) {
    case Metric::trace: return a + c;
    case Metric::logdet: return std::log(a * c - b * b);
    case Metric::max_eigenvalue: return 0.5 * (a + c) + std::hypot(0.5 * (a - c), b);
  }
  return std::nan("");
}

double quality(Metric metric, const Eigen::Matrix2d& prior, const Eigen::Matrix2d& posterior) {
  return metric_value(metric, prior) - metric_value(metric, posterior);
}

}  // namespace mrtt
