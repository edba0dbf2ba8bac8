#pragma once
/// The targets' estimates a tracker starts from. A deployment supplies them (in the ROS graph,
/// on the latched topic mrtt/priors, which the simulated world publishes from its own draw): the
/// planner and robot nodes never derive them from the simulated truth.

#include <cstddef>
#include <span>

#include "mrtt/estimation/ekf.hpp"

namespace mrtt::online {

/// InvalidInput (where: `priors`, `priors[2].mean`, `priors[2].covariance`) unless there is one
/// per target, each with a finite mean and a symmetric positive definite covariance.
void validate_priors(std::span<const Estimate> priors, std::size_t targets);

}  // namespace mrtt::online
