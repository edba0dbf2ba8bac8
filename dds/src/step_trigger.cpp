#include "step_trigger.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "mrtt/error.hpp"

namespace mrtt::dds_io {

StepTrigger::StepTrigger(int robots, double dt, double wait)
    : dt_(dt), wait_(wait), latest_(static_cast<std::size_t>(std::max(robots, 0))) {
  if (!(std::isfinite(dt) && dt > 0.0)) throw InvalidInput("dt", "must be finite and > 0, got " + std::to_string(dt));
  if (!(std::isfinite(wait) && wait > 0.0))
    throw InvalidInput("step_wait", "must be finite and > 0 seconds, got " + std::to_string(wait));
}

void StepTrigger::report(int robot, double stamp, double wall) {
  if (robot < 0 || robot >= static_cast<int>(latest_.size()) || !std::isfinite(stamp)) return;
  std::optional<double>& latest = latest_[static_cast<std::size_t>(robot)];
  if (!latest || stamp > *latest) latest = stamp;
  if (!open_ && (!last_planned_ || stamp >= *last_planned_ + 0.5 * dt_)) {
    open_ = stamp;
    opened_wall_ = wall;
  }
}

std::optional<double> StepTrigger::due(double wall) const {
  if (!open_) return std::nullopt;
  const bool all = std::all_of(latest_.begin(), latest_.end(),
                               [&](const std::optional<double>& latest) { return latest && *latest >= *open_; });
  if (all || wall >= opened_wall_ + wait_) return open_;
  return std::nullopt;
}

std::optional<double> StepTrigger::deadline() const {
  if (!open_) return std::nullopt;
  return opened_wall_ + wait_;
}

void StepTrigger::planned() {
  last_planned_ = open_;
  open_.reset();
}

}  // namespace mrtt::dds_io
