#include "mrtt/sim/simulator.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mrtt/assign/solve.hpp"
#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "portable_random.hpp"

namespace mrtt {

namespace {

using Clock = std::chrono::steady_clock;

/// A draw from N(0, covariance) through its Cholesky factor.
Eigen::Vector2d gaussian(detail::PortableRandom& random, const Eigen::Matrix2d& cholesky_factor) {
  const double a = random.normal(), b = random.normal();
  return cholesky_factor * Eigen::Vector2d(a, b);
}

Eigen::Matrix2d cholesky_factor(const Eigen::Matrix2d& covariance) { return covariance.llt().matrixL(); }

bool is_down(const Scenario& scenario, int robot, int step) {
  return std::any_of(scenario.failures.begin(), scenario.failures.end(), [&](const RobotFailure& f) {
    return f.robot == robot && f.step <= step && (!f.recover_step || step < *f.recover_step);
  });
}

/// A noisy measurement of the true target position, with the sensor's distance-dependent noise.
Measurement noisy_measurement(detail::PortableRandom& random, SensorKind sensor, const SensorNoise& noise,
                              const Pose& pose, const Eigen::Vector2d& truth) {
  Measurement z = measure(sensor, pose, truth);
  const Measurement variances = noise_variances(sensor, noise, (truth - Eigen::Vector2d(pose.x, pose.y)).norm());
  for (int k = 0; k < z.size(); ++k) z(k) += std::sqrt(variances(k)) * random.normal();
  if (sensor != SensorKind::range) z(z.size() - 1) = wrap_angle(z(z.size() - 1));
  return z;
}

/// A filter that has left the representable range (e.g. a huge process noise on a target no
/// robot sees) must stop the run with the step and target, never reach the outputs as NaN or inf.
void check_estimate(const Estimate& estimate, int step, std::size_t target, const char* stage) {
  const Eigen::Matrix2d& P = estimate.covariance;
  if (estimate.mean.allFinite() && P.allFinite() && P(0, 0) > 0.0 && P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0) > 0.0) return;
  throw std::runtime_error("step " + std::to_string(step) + ", target " + std::to_string(target) + ": the " +
                           stage + " estimate is no longer finite and positive definite (covariance trace " +
                           std::to_string(P.trace()) + ")");
}

/// The action of an unassigned robot: the best single-robot quality for any target, so it heads
/// where it will be useful (first such action on ties, e.g. when nothing is in reach).
int idle_action(const Instance& instance, int robot) {
  int best_action = 0;
  double best = -1.0;
  const int actions = static_cast<int>(robot_actions(instance, robot).size());
  for (int a = 0; a < actions; ++a)
    for (int j = 0; j < static_cast<int>(instance.targets.size()); ++j) {
      const double q = team_quality(instance, j, std::span(&robot, 1), std::span(&a, 1));
      if (q > best) best = q, best_action = a;
    }
  return best_action;
}

}  // namespace

/// What the loop carries from step to step besides the public record.
struct Simulator::Loop {
  detail::PortableRandom random;
  std::vector<TargetMotion> tracker_motion;
  std::vector<Eigen::Matrix2d> tracker_noise;
  std::vector<Eigen::Matrix2d> truth_noise_factor;
  QualityTable table;  // buffers reused from step to step
};

Simulator::Simulator(Scenario scenario, SimulationOptions options)
    : scenario_(std::move(scenario)), options_(std::move(options)) {
  validate(scenario_);
  loop_ = std::make_unique<Loop>(Loop{detail::PortableRandom(scenario_.seed), {}, {}, {}, {}});
  for (const RobotSpec& robot : scenario_.robots) current_.robots.push_back({robot.pose, RobotStatus::idle, -1, -1});
  for (const ScenarioTarget& target : scenario_.targets) {
    const bool own_model = scenario_.tracker.motion == TrackerMotion::target;
    loop_->tracker_motion.push_back(own_model ? target.motion : TargetMotion{RandomWalk{}});
    loop_->tracker_noise.push_back(scenario_.tracker.process_noise.value_or(target.process_noise));
    loop_->truth_noise_factor.push_back(cholesky_factor(target.process_noise));
    const Eigen::Vector2d error =
        target.initial_error.value_or(gaussian(loop_->random, cholesky_factor(target.initial_covariance)));
    current_.targets.push_back({target.position, {target.position + error, target.initial_covariance}, {}});
  }
}

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

const StepRecord& Simulator::step() {
  if (done()) return current_;
  const Scenario& s = scenario_;
  Loop& loop = *loop_;
  StepRecord next;
  next.step = current_.step + 1;
  next.time = next.step * s.dt;

  // Predict every target; plan with the robots that are up.
  Instance instance = planning_instance(s);
  instance.robots.clear();
  std::vector<int> up;  // instance robot -> scenario robot
  for (int i = 0; i < static_cast<int>(s.robots.size()); ++i) {
    if (is_down(s, i, next.step)) continue;
    up.push_back(i);
    RobotSpec robot = s.robots[static_cast<std::size_t>(i)];
    robot.pose = current_.robots[static_cast<std::size_t>(i)].pose;
    instance.robots.push_back(std::move(robot));
  }
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    instance.targets.push_back(predict(current_.targets[j].estimate, loop.tracker_motion[j], s.dt, loop.tracker_noise[j]));
    check_estimate(instance.targets.back(), next.step, j, "predicted");
  }

  const auto planning_start = Clock::now();
  Assignment plan;
  if (static_cast<int>(up.size()) >= s.tracker.team_size) {
    build_quality_table(instance, loop.table, {.threads = options_.threads, .max_bytes = options_.max_memory_bytes});
    plan = solve(instance, loop.table,
                 {.algorithm = s.tracker.algorithm, .threads = options_.threads, .seed = s.seed + static_cast<std::uint64_t>(next.step)});
  }
  next.planning_seconds = std::chrono::duration<double>(Clock::now() - planning_start).count();
  next.planned_value = plan.value;

  // Act: planned actions for team members, the idle policy for the others; down robots stay.
  next.robots.resize(s.robots.size());
  for (std::size_t i = 0; i < s.robots.size(); ++i)
    next.robots[i] = {current_.robots[i].pose, RobotStatus::failed, -1, -1};
  std::vector<int> planned(up.size(), -1);
  for (const TeamAssignment& team : plan.teams)
    for (std::size_t k = 0; k < team.robots.size(); ++k) {
      const auto r = static_cast<std::size_t>(team.robots[k]);
      planned[r] = team.actions[k];
      next.robots[static_cast<std::size_t>(up[r])].target = team.target;
    }
  for (std::size_t r = 0; r < up.size(); ++r) {
    RobotRecord& robot = next.robots[static_cast<std::size_t>(up[r])];
    robot.status = planned[r] >= 0 ? RobotStatus::assigned : RobotStatus::idle;
    robot.action = planned[r] >= 0 ? planned[r] : idle_action(instance, static_cast<int>(r));
    robot.pose = pose_after_action(instance, static_cast<int>(r), robot.action);
  }

  // The targets move; each team measures its target; each target's filter takes the stacked measurements.
  next.targets.resize(s.targets.size());
  for (std::size_t j = 0; j < s.targets.size(); ++j) {
    next.targets[j].truth = propagate(s.targets[j].motion, current_.targets[j].truth, s.dt) +
                            gaussian(loop.random, loop.truth_noise_factor[j]);
    next.targets[j].estimate = instance.targets[j];
  }
  for (const TeamAssignment& team : plan.teams) {
    TargetRecord& target = next.targets[static_cast<std::size_t>(team.target)];
    std::vector<Observation> observations;
    for (const int r : team.robots) {
      const int robot = up[static_cast<std::size_t>(r)];
      const RobotRecord& record = next.robots[static_cast<std::size_t>(robot)];
      const SensorKind sensor = s.robots[static_cast<std::size_t>(robot)].sensor;
      target.robots.push_back(robot);
      observations.push_back(
          {sensor, record.pose, noisy_measurement(loop.random, sensor, s.sensor_noise, record.pose, target.truth)});
    }
    target.estimate = update(target.estimate, observations, s.sensor_noise);
    check_estimate(target.estimate, next.step, static_cast<std::size_t>(team.target), "updated");
  }
  current_ = std::move(next);
  return current_;
}

std::size_t simulation_bytes(const Scenario& scenario) {
  // Per step: the records, plus the text of the CSV tables and the replay page, all held at
  // once while the files are written: about 400 bytes per robot and per target (calibrated on
  // large.yaml: 8000 steps peak at 281 MB).
  const double robots = static_cast<double>(scenario.robots.size()), targets = static_cast<double>(scenario.targets.size());
  const double per_step = static_cast<double>(sizeof(StepRecord)) + robots * (sizeof(RobotRecord) + 400.0) +
                          targets * (sizeof(TargetRecord) + sizeof(int) * scenario.tracker.team_size + 400.0);
  const double bytes = (static_cast<double>(std::max(scenario.steps, 0)) + 1.0) * per_step;
  return bytes >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes);
}

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options) {
  const std::size_t bytes = simulation_bytes(scenario), limit = memory_limit_or_default(options.max_memory_bytes);
  if (bytes > limit)
    throw InvalidInput("steps", std::to_string(scenario.steps) + " steps of " + std::to_string(scenario.robots.size()) +
                                    " robots and " + std::to_string(scenario.targets.size()) + " targets need about " +
                                    format_bytes(bytes) + " for the records and outputs, above the limit of " +
                                    format_bytes(limit) + " (--max-memory)");
  Simulator simulator(scenario, options);
  SimulationResult result{simulator.scenario(), {simulator.current()}};
  result.steps.reserve(static_cast<std::size_t>(scenario.steps) + 1);
  while (!simulator.done() && !options.stop.stop_requested()) {
    result.steps.push_back(simulator.step());
    if (options.progress) options.progress(simulator.current().step, scenario.steps);
  }
  return result;
}

double mean_estimation_error(const StepRecord& step) {
  double sum = 0.0;
  for (const TargetRecord& t : step.targets) sum += (t.estimate.mean - t.truth).norm();
  return step.targets.empty() ? 0.0 : sum / static_cast<double>(step.targets.size());
}

double mean_covariance_trace(const StepRecord& step) {
  double sum = 0.0;
  for (const TargetRecord& t : step.targets) sum += t.estimate.covariance.trace();
  return step.targets.empty() ? 0.0 : sum / static_cast<double>(step.targets.size());
}

SimulationSummary summarize(const SimulationResult& result) {
  SimulationSummary summary;
  if (result.steps.empty()) return summary;
  // Steps 1..T; a run of zero steps summarises its initial state.
  const auto first = result.steps.size() > 1 ? result.steps.begin() + 1 : result.steps.begin();
  const double count = static_cast<double>(result.steps.end() - first);
  std::vector<double> planning;
  for (auto it = first; it != result.steps.end(); ++it) {
    summary.mean_trace += mean_covariance_trace(*it) / count;
    summary.mean_error += mean_estimation_error(*it) / count;
    planning.push_back(it->planning_seconds);
  }
  summary.final_trace = mean_covariance_trace(result.steps.back());
  summary.final_error = mean_estimation_error(result.steps.back());
  std::sort(planning.begin(), planning.end());
  const std::size_t n = planning.size();
  summary.median_planning_seconds = n % 2 ? planning[n / 2] : 0.5 * (planning[n / 2 - 1] + planning[n / 2]);
  summary.max_planning_seconds = planning.back();
  return summary;
}

}  // namespace mrtt
