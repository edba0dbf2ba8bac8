#include "mrtt/tracking/target_bank.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace mrtt {

namespace {

bool well_formed(const TargetObservation& o, int targets) {
  const Observation& z = o.observation;
  return o.target >= 0 && o.target < targets && std::isfinite(o.stamp) && std::isfinite(z.pose.x) &&
         std::isfinite(z.pose.y) && std::isfinite(z.pose.theta) && z.value.size() == measurement_size(z.sensor) &&
         z.value.allFinite();
}

}  // namespace

TargetBank::TargetBank(std::vector<TargetModel> models, std::vector<Estimate> initial, SensorNoise noise, double dt,
                       double start_time)
    : models_(std::move(models)), estimates_(std::move(initial)), noise_(noise), dt_(dt),
      times_(estimates_.size(), start_time) {}

Estimate TargetBank::predicted(int target, double time) const {
  const auto j = static_cast<std::size_t>(target);
  const TargetModel& model = models_[j];
  Estimate estimate = estimates_[j];
  // Times are computed as step · dt by callers: a relative tolerance absorbs their rounding, so
  // a step of "almost dt" is one whole step and never a whole step plus a sliver.
  const double tolerance = 1e-9 * dt_, elapsed = time - times_[j];
  if (!(elapsed > tolerance)) return estimate;
  const double whole_steps = std::floor((elapsed + tolerance) / dt_);
  double steps = whole_steps;
  // Beyond a million steps (about a week at the usual dt) the excess is one long step: a stamp
  // far in the future must not keep the caller busy for ever.
  constexpr double max_steps = 1 << 20;
  if (steps > max_steps) {
    const double excess = steps - max_steps;
    estimate = predict(estimate, model.motion, excess * dt_, model.process_noise * excess);
    steps = max_steps;
  }
  for (double k = 0; k < steps; ++k) estimate = predict(estimate, model.motion, dt_, model.process_noise);
  const double rest = elapsed - whole_steps * dt_;
  if (rest > tolerance) estimate = predict(estimate, model.motion, rest, model.process_noise * (rest / dt_));
  return estimate;
}

std::vector<Estimate> TargetBank::predicted(double time) const {
  std::vector<Estimate> result;
  result.reserve(estimates_.size());
  for (int j = 0; j < size(); ++j) result.push_back(predicted(j, time));
  return result;
}

void TargetBank::predict_to(double time) {
  for (int j = 0; j < size(); ++j) {
    const auto k = static_cast<std::size_t>(j);
    if (times_[k] >= time) continue;
    estimates_[k] = predicted(j, time);
    times_[k] = time;
  }
}

FuseResult TargetBank::admissible(const TargetObservation& observation) const {
  if (!well_formed(observation, size())) return FuseResult::malformed;
  return observation.stamp < time(observation.target) ? FuseResult::out_of_order : FuseResult::fused;
}

std::vector<FuseResult> TargetBank::fuse(std::span<const TargetObservation> observations) {
  std::vector<FuseResult> results(observations.size(), FuseResult::fused);
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (well_formed(observations[k], size())) {
      order.push_back(k);
    } else {
      results[k] = FuseResult::malformed;
    }
  }
  const auto key = [&](std::size_t k) {
    const TargetObservation& o = observations[k];
    return std::tuple(o.target, o.stamp, o.robot);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(a) < key(b); });

  std::vector<Observation> stacked;
  for (auto group = order.begin(); group != order.end();) {
    const TargetObservation& first = observations[*group];
    const auto end = std::find_if(group, order.end(), [&](std::size_t k) {
      return observations[k].target != first.target || observations[k].stamp != first.stamp;
    });
    const auto j = static_cast<std::size_t>(first.target);
    if (first.stamp < times_[j]) {
      for (auto it = group; it != end; ++it) results[*it] = FuseResult::out_of_order;
    } else {
      stacked.clear();
      for (auto it = group; it != end; ++it) stacked.push_back(observations[*it].observation);
      estimates_[j] = update(predicted(first.target, first.stamp), stacked, noise_);
      times_[j] = first.stamp;
    }
    group = end;
  }
  return results;
}

}  // namespace mrtt
