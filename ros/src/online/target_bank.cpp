#include "target_bank.hpp"

#include <array>
#include <utility>

namespace mrtt::online {

TargetBank::TargetBank(const Scenario& scenario, std::vector<Estimate> initial)
    : dt_(scenario.dt), estimates_(std::move(initial)), times_(estimates_.size(), 0.0) {
  for (const ScenarioTarget& target : scenario.targets) {
    const bool own_model = scenario.tracker.motion == TrackerMotion::target;
    models_.push_back({own_model ? target.motion : TargetMotion{RandomWalk{}},
                       scenario.tracker.process_noise.value_or(target.process_noise)});
  }
}

void TargetBank::start(double time) {
  times_.assign(estimates_.size(), time);
  started_ = true;
}

Estimate TargetBank::predicted(int target, double time) const {
  const double elapsed = time - times_[target];
  if (elapsed <= 0.0) return estimates_[target];
  // Q is given per planning step; a random walk's variance grows linearly with time.
  const Model& model = models_[target];
  return predict(estimates_[target], model.motion, elapsed, model.process_noise * (elapsed / dt_));
}

std::vector<Estimate> TargetBank::predicted(double time) const {
  std::vector<Estimate> result;
  for (int j = 0; j < size(); ++j) result.push_back(predicted(j, time));
  return result;
}

FuseResult TargetBank::fuse(const TargetMeasurement& m) {
  if (m.target < 0 || m.target >= size() || !well_formed(m)) return FuseResult::malformed;
  if (!started_ || m.stamp < times_[m.target]) return FuseResult::out_of_order;

  // The message carries the variance it was taken with, so the noise model is flat.
  const SensorNoise noise{{m.range_variance, 0.0}, {m.bearing_variance, 0.0}};
  Measurement value(measurement_size(m.kind));
  if (m.kind == SensorKind::bearing) {
    value << m.bearing;
  } else if (m.kind == SensorKind::range) {
    value << m.range;
  } else {
    value << m.range, m.bearing;
  }
  const std::array observation{Observation{m.kind, m.sensor_pose, value}};
  estimates_[m.target] = update(predicted(m.target, m.stamp), observation, noise);
  times_[m.target] = m.stamp;
  return FuseResult::fused;
}

}  // namespace mrtt::online
