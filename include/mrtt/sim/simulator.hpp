#pragma once
/// The closed tracking loop: predict, plan, act, move, measure, update; one record per step.
/// It wires the tracking core (a target bank and a planner) to a simulated world.

#include <Eigen/Core>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "mrtt/decentralized/network_report.hpp"
#include "mrtt/estimation/ekf.hpp"
#include "mrtt/execution_settings.hpp"
#include "mrtt/model/robot.hpp"
#include "mrtt/sim/scenario.hpp"
#include "mrtt/tracking/scan.hpp"
#include "mrtt/tracking/track.hpp"

namespace mrtt {

struct RobotRecord {
  Pose pose{};                ///< after this step's action
  RobotStatus status = RobotStatus::idle;
  int action = -1;            ///< executed action, index into the robot's action set; -1 when failed
  int target = -1;            ///< the target whose team it is in; -1: none (or its team's track is false)
  /// Tracking from detections: the id of the track its team was planned for; -1: none.
  int track = -1;
};

struct TargetRecord {
  Eigen::Vector2d truth = Eigen::Vector2d::Zero();
  Estimate estimate{};        ///< after this step's update (only predicted when no team measured it)
  /// Its team this step, increasing; empty: uncovered. Decentralized: every robot whose own
  /// decision claims it (both teams of a duplicate claim).
  std::vector<int> robots{};
  bool measured = false;      ///< whether any robot measured (detected) it this step
  /// Decentralized: the largest distance between two robots' estimates of it (robots up); 0 otherwise.
  double spread = 0.0;
  bool alive = true;          ///< whether it exists at this step (only with a tracker of detections may it not)
  /// Tracking from detections: the id of the confirmed track GOSPA pairs it with (its `estimate`
  /// is that track's), -1: none; -1 always with labelled measurements.
  int track = -1;
  /// Whether `estimate` is one: false for a target alive without a paired track, or not alive.
  bool estimated = true;
};

/// A link of a step's communication graph (fleet robots, a < b).
struct LinkRecord {
  int a = 0, b = 0;
  bool dropped = false;  ///< a planner's broadcast or a measurement over it was lost this step
};

/// What the decentralized closed loop's radio did in one step: the planners' network report, and
/// what only the closed loop adds to it, the measurement exchange and the step's graph.
struct RadioRecord {
  NetworkReport planning{};            ///< the planners' (simulate_network's), fleet robots
  int exchange_rounds = 0;             ///< of the measurement exchange, until no robot had news
  std::int64_t exchange_bytes = 0;     ///< the measurements broadcast, all robots
  std::vector<LinkRecord> links{};     ///< the step's graph, increasing
  /// The planners' messages and the measurements, all robots.
  std::int64_t bytes() const { return planning.bytes + exchange_bytes; }
};

/// A track after a step of the tracker of detections, and the true target GOSPA paired it with.
struct TrackRecord {
  Track track{};
  int target = -1;  ///< -1: none (a tentative, deleted or false track)
};

/// A detection of the step as the world made it: the robot that reported it (from its pose in the
/// step's record), what its sensor returned, and what only the world knows, its source.
struct ReportedDetection {
  int robot = 0;
  Detection value{};  ///< [range], [bearing] or [range, bearing], as the robot's sensor returns them
  int target = -1;    ///< the true target it came from; -1: clutter
};

/// What the tracker of detections did in a step, and how good its confirmed tracks are.
struct DetectionRecord {
  /// GOSPA (DESIGN.md §9) between the targets alive and the confirmed tracks: the distance and
  /// its parts (the parts sum to distance²).
  double gospa = 0.0, gospa_localisation = 0.0, gospa_missed = 0.0, gospa_false = 0.0;
  int detections = 0;  ///< in all scans, clutter included
  int clutter = 0;     ///< of them
  int confirmed = 0, tentative = 0;  ///< live tracks after the step
  int gnn_clusters = 0;              ///< JPDA clusters associated by GNN (too many joint events)
  /// Every scan's detections, scans in robot order, each scan's clutter after its targets'.
  std::vector<ReportedDetection> reported{};
  /// The live tracks after the step (ids increasing), then those the step deleted.
  std::vector<TrackRecord> tracks{};
  /// Decentralized (one tracker per robot; `tracks` are the first robot up's): each fleet robot's
  /// live tracks after the step, ids local to the robot; empty otherwise.
  std::vector<std::vector<Track>> robot_tracks{};
  /// Decentralized: GOSPA (the same cut-off) between two robots' confirmed tracks' means, mean and
  /// max over the pairs of robots up (0 with fewer than two up).
  double belief_gospa_mean = 0.0, belief_gospa_max = 0.0;
};

/// The search map after a step (DESIGN.md §10).
struct SearchRecord {
  double mass = 0.0;         ///< the map's total: the targets expected still undetected
  std::vector<float> cells{};  ///< per cell, as SearchMap::masses() (single precision: the figures' heat)
};

/// The state after step `step` (t = step · dt). Step 0 is the initial state: no plan, no actions.
struct StepRecord {
  int step = 0;
  double time = 0.0;
  std::vector<RobotRecord> robots{};
  std::vector<TargetRecord> targets{};
  double planned_value = 0.0;     ///< the assignment's summed quality
  double planning_seconds = 0.0;  ///< quality table and assignment
  /// Decentralized: each fleet robot's own estimates after the step (`targets[j].estimate` is
  /// the first robot up's); empty otherwise.
  std::vector<std::vector<Estimate>> beliefs{};
  std::optional<RadioRecord> radio{};  ///< decentralized only
  std::optional<DetectionRecord> detection{};  ///< tracking from detections only
  std::optional<SearchRecord> search{};        ///< with a search map only
};

struct SimulationOptions {
  /// Every step's planner runs with these (PlannerSettings::execution): results do not depend on
  /// the threads. simulate() also refuses (LimitExceeded, Limit::memory_bytes) a run whose records
  /// and output files would need more than max_memory_bytes, and ends once the stop is
  /// requested: after the current step, or within it when its plan is a long one; the result
  /// then holds the steps done so far.
  ExecutionSettings execution{};
  /// Called after every step with (steps done, steps in total), e.g. for a progress bar.
  std::function<void(int, int)> progress{};
};

/// A running simulation; `step()` advances it by one planning step.
class Simulator {
 public:
  /// Validates the scenario (InvalidInput) and sets up step 0.
  explicit Simulator(Scenario scenario, SimulationOptions options = {});
  ~Simulator();
  Simulator(Simulator&&) noexcept;
  Simulator& operator=(Simulator&&) noexcept;

  /// As resolved (defaults filled in, robots placed), its failures with those the adversarial
  /// failures added so far: the world's, the one failure schedule.
  const Scenario& scenario() const;
  const StepRecord& current() const { return current_; }
  bool done() const { return current_.step >= scenario().steps; }

  /// One loop iteration (predict, plan, act, measure, update, record); returns the new current
  /// record. Throws SolverError, naming the step and the target, when a filter's estimate is no
  /// longer finite and positive definite.
  const StepRecord& step();

  /// The tracker side of a step: central (one target bank) or decentralized (a tracker per
  /// robot and the radio between them), over the same world and planner.
  class Tracking;

 private:
  SimulationOptions options_;
  StepRecord current_;
  // The world, the planner and the tracking live in the implementation.
  struct Loop;
  std::unique_ptr<Loop> loop_;
};

struct SimulationResult {
  Scenario scenario{};             ///< as resolved (defaults filled in, robots placed)
  std::vector<StepRecord> steps{};  ///< steps[k] is step k, k = 0..scenario.steps (fewer when stopped early)

  /// The last step simulated: scenario.steps unless the run was stopped early.
  int steps_completed() const { return steps.empty() ? 0 : steps.back().step; }
};

/// What simulate() keeps in memory for the whole run, and the text of its output files: an
/// estimate from the number of steps, robots and targets, and in the decentralized loop every
/// robot's own estimates and the links of each step.
std::size_t simulation_bytes(const Scenario& scenario);

/// Runs the whole scenario. A step that throws ends the run: the error propagates, unless
/// `error` is given; then it is stored there and the result holds the steps before it, so that
/// what finished can still be written.
SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options = {},
                          std::exception_ptr* error = nullptr);

/// The figures summary.json reports. Traces and errors are means over targets; "mean" values
/// average over steps 1..T, "final" values are step T's.
struct SimulationSummary {
  double mean_trace = 0.0, final_trace = 0.0;
  double mean_error = 0.0, final_error = 0.0;  ///< the paper's err_T = (1/M) Σ‖ŷ − y‖
  double median_planning_seconds = 0.0, max_planning_seconds = 0.0;
  /// The decentralized closed loop's radio (zeros otherwise): the planners' rounds per step, the
  /// bytes each robot up sent per step (planners' messages and measurements), the widest belief
  /// spread of any target at any step.
  double mean_rounds = 0.0;
  int max_rounds = 0;
  double mean_bytes_per_robot = 0.0;
  double max_spread = 0.0;
  /// GOSPA (DESIGN.md §9, the scenario's cut-off) and its parts, means over steps 1..T, between
  /// the targets alive and the confirmed tracks' means (tracking from detections) or each
  /// target's estimate (labelled measurements: what the tracker that is told the labels scores).
  /// Tracking from detections only (zeros otherwise): track switches (count_track_switches of the
  /// targets' GOSPA partners); and for each target not known at the start (known_at_start), the time
  /// from the first step it exists to the first step a confirmed track is paired with it, and
  /// how many targets never got one.
  double mean_gospa = 0.0, mean_gospa_localisation = 0.0, mean_gospa_missed = 0.0, mean_gospa_false = 0.0;
  int track_switches = 0;
  std::vector<double> confirmation_delays{};  ///< s, in the order the targets appear
  int never_confirmed = 0;
  /// Search (tracking from detections): the targets not known at the start (known_at_start) that
  /// were alive at some step, how many of them a confirmed track was paired with at some step,
  /// and for each one a robot detected, the time from its first step alive to the first step a
  /// robot detected it (s, in the order of the targets).
  int undiscovered = 0, discovered = 0;
  std::vector<double> detection_delays{};
  /// The mean of detection_delays (summed in order); none when it is empty.
  std::optional<double> mean_time_to_first_detection() const;
};

SimulationSummary summarize(const SimulationResult& result);

/// summarize() step by step, for a caller that keeps no records (`--trials`): give it the
/// records of steps 0..T in order, and it holds only the step's planning time and a few numbers
/// per target besides the sums. summary() after step T equals summarize() of the result of
/// those steps, bit for bit.
class SimulationSummarizer {
 public:
  /// For a run of `scenario` of `steps` steps (T, the records 0..T), GOSPA with its cut-off; a
  /// run of zero steps summarises its initial state.
  SimulationSummarizer(const Scenario& scenario, int steps);
  void add(const StepRecord& step);
  SimulationSummary summary() const;

 private:
  /// A target not known at the start: when it was first detected (negative: not yet), and
  /// whether a confirmed track was paired with it.
  struct Discovery {
    double detected = -1.0;
    bool found = false;
  };

  int steps_;
  double gospa_cutoff_;
  std::vector<char> known_at_start_{};  ///< per target of the scenario's (those born later are not)
  SimulationSummary sums_{};
  std::vector<double> planning_seconds_{};
  /// Per target: its latest GOSPA partner (-1 before the first), the time of the first step it
  /// is alive and of the first it is paired (-1: not yet), and its discovery.
  std::vector<int> last_partner_{};
  std::vector<double> appeared_{}, confirmed_{};
  std::vector<Discovery> discovery_{};
};

/// err_T of one step: the mean over targets (those `estimated`) of ‖estimate − truth‖.
double mean_estimation_error(const StepRecord& step);
/// The mean over targets (those `estimated`) of tr(P).
double mean_covariance_trace(const StepRecord& step);

}  // namespace mrtt
