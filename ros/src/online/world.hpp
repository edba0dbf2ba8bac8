#pragma once
/// The simulator's world without its planner: robots integrate the commands they are given,
/// targets move with their own models and process noise, and each robot assigned to a target
/// measures it with the sensor's distance-dependent noise. The scenario's failures silence
/// robots: while down they neither move nor measure.

#include <Eigen/Core>
#include <random>
#include <span>
#include <vector>

#include "mrtt/sim/scenario.hpp"
#include "target_measurement.hpp"

namespace mrtt::online {

class World {
 public:
  /// The scenario's step 0 (robots placed, targets at their start), validated (InvalidInput).
  explicit World(Scenario scenario);

  const Scenario& scenario() const { return scenario_; }
  int step() const { return step_; }
  double time() const { return step_ * scenario_.dt; }
  const std::vector<Pose>& robots() const { return robots_; }
  const std::vector<Eigen::Vector2d>& targets() const { return targets_; }
  /// Whether robot `robot` is up at the current step (the scenario's failures).
  bool up(int robot) const;

  /// One step of dt: robot i executes commands[i] (if up), the targets move, and every robot up
  /// with target_of_robot[i] ≥ 0 measures that target. Stamps are the new time().
  std::vector<TargetMeasurement> advance(std::span<const Action> commands, std::span<const int> target_of_robot);

 private:
  Scenario scenario_;
  int step_ = 0;
  std::vector<Pose> robots_{};
  std::vector<Eigen::Vector2d> targets_{};
  std::vector<Eigen::Matrix2d> noise_factors_{};  ///< Cholesky factors of the targets' Q
  std::mt19937_64 random_;
  std::normal_distribution<double> normal_{};
};

}  // namespace mrtt::online
