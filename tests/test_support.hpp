#pragma once
/// Shared helpers for the tests: refusals, files, the SVG figures' elements, random instances
/// with every feature, and brute-force oracles. The functions are defined in test_support.cpp,
/// compiled once (library mrtt_test_support): every test file includes this header, and their
/// bodies (std::regex above all) cost each file seconds of compile time when they were inline.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "mrtt/assign/assignment.hpp"
#include "mrtt/error.hpp"
#include "mrtt/estimation/ekf.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/quality/quality_table.hpp"
#include "mrtt/quality/team_quality.hpp"
#include "mrtt/format/scan_json.hpp"
#include "mrtt/model/sensor.hpp"
#include "mrtt/sim/simulator.hpp"
#include "mrtt/tracking/gating.hpp"
#include "mrtt/vector_isa.hpp"

namespace mrtt::test {

/// The `Refusal` (an mrtt::Error subclass, or Error itself) that `call()` throws; none when it
/// returns. Any other exception propagates, so a refusal of the wrong kind fails the test.
template <typename Refusal, typename Call>
std::optional<Refusal> thrown(Call&& call) {
  try {
    call();
  } catch (const Refusal& refusal) {
    return refusal;
  }
  return std::nullopt;
}

/// The InvalidInput that `call()` throws; none when it returns.
template <typename Call>
std::optional<InvalidInput> invalid_input(Call&& call) {
  return thrown<InvalidInput>(call);
}

/// Where `call()` is refused (InvalidInput::where), or "accepted": one string to compare.
template <typename Call>
std::string where_refused(Call&& call) {
  const std::optional<InvalidInput> refusal = invalid_input(call);
  return refusal ? refusal->where() : "accepted";
}

/// The whole message of `call()`'s refusal (a `Refusal`, InvalidInput unless given), or "accepted".
template <typename Refusal = InvalidInput, typename Call>
std::string refusal_message(Call&& call) {
  const std::optional<Refusal> refusal = thrown<Refusal>(call);
  return refusal ? std::string(refusal->what()) : "accepted";
}

/// How many times `needle` occurs in `text`, overlapping ones included.
std::size_t count(const std::string& text, const std::string& needle);

/// An SVG element's attributes by name.
using SvgAttributes = std::map<std::string, std::string>;

/// Attributes of every start tag that begins with `start`: `<use ` for every use element,
/// `<path class="robot ` for the robots' paths.
std::vector<SvgAttributes> svg_tags(const std::string& xml, const std::string& start);

/// Every `<text class="cls" ...>...</text>`: the tag's attributes and the text.
std::vector<std::pair<SvgAttributes, std::string>> svg_texts(const std::string& xml, const std::string& cls);

/// Records of tracking from detections for a hand-made run of at least three robots and three
/// targets, with sensing reaching `range` m. At every step robot 0 (range and bearing)
/// detects target 0 without noise and one clutter point at (1.5 m, 0.4 rad); robot 1 (bearing only)
/// target 1; robot 2 (range only) target 2. The tracks: 0 confirmed and paired with target 0, at
/// its estimate; 3 confirmed and false (no target), 2 m beside target 1, the track robot 1's team
/// was planned for; 5 tentative, at the clutter; 6 deleted by the step. GOSPA's parts vary with
/// the step and sum to its square.
void add_detection_records(SimulationResult& result, double range = 6.0);

/// A file's whole contents ("" when it cannot be read).
std::string slurp(const std::filesystem::path& path);

double uniform(std::mt19937_64& rng, double low, double high);

/// Recorded scans of `robots` robots with mixed sensors and regions (some unlimited) watching
/// `targets` targets that walk from random starts, at stamps 0, dt, 2 dt, ...: noisy detections
/// of the targets in reach, each with probability 0.9, and up to 2 false detections per scan,
/// in shuffled order.
std::vector<ScanStep> random_recorded_scans(std::mt19937_64& rng, int steps, int robots, int targets,
                                               double dt = 0.5);

/// A small random instance with mixed sensors, random covariances and some robots with their own
/// actions: exercises every code path of the quality table.
Instance random_test_instance(std::mt19937_64& rng, int robots, int targets, int team_size,
                              Metric metric = Metric::trace);

/// Gives the robots of a random_test_instance (a 10 m × 10 m world) random sensing limits — a
/// shared default, and per robot its own range, field of view, both or none — so that many
/// qualities are 0; now and then also bearing-dependent noise and the turn-then-move unicycle.
void add_random_sensing_limits(std::mt19937_64& rng, Instance& instance);

/// Gives the robots of an instance a random p_D (DESIGN.md §10): a shared detection_probability
/// and, when the shared range is finite, a p_edge; now and then a robot's own detection_probability,
/// and its own p_edge where its range is finite.
void add_random_detection(std::mt19937_64& rng, Instance& instance);

/// The expected information p_D(r) Hᵀ R⁻¹ H that `robot`'s measurement after `action` adds about
/// `target`, spelled out from DESIGN.md §2, §7, §9 and §10 rather than through the library's
/// sensor model: the robot's own limits and p_D or the shared ones, the region test by angle,
/// R from the distance and the relative bearing.
Eigen::Matrix2d direct_expected_information(const Instance& instance, int robot, int action, int target);

/// f(P) of DESIGN.md §2, directly: trace, log det or largest eigenvalue.
double direct_metric(Metric metric, const Eigen::Matrix2d& P);

/// q = f(P⁻) − f(Y⁺⁻¹), Y⁺ = (P⁻)⁻¹ + Σ_k p_D,k H_kᵀ R_k⁻¹ H_k (DESIGN.md §10), directly.
double direct_expected_quality(const Instance& instance, int target, std::span<const int> robots,
                               std::span<const int> actions);

/// Calls visit(actions) for every joint action of `team`, in lexicographic order.
void for_each_joint_action(const Instance& instance, std::span<const int> team,
                           const std::function<void(const std::vector<int>&)>& visit);

/// w(S, j) by the direct formula: the best direct_expected_quality over the team's joint actions.
double direct_best_quality(const Instance& instance, int target, std::span<const int> team);

/// Calls f(isa) with the kernels set to each instruction set this processor runs, then restores
/// the process-wide choice.
template <class F>
void for_each_supported_isa(F&& f) {
  struct Restore {
    VectorIsa saved = vector_isa();
    ~Restore() { set_vector_isa(saved); }
  } restore;
  for (VectorIsa isa : {VectorIsa::portable, VectorIsa::avx2, VectorIsa::avx512}) {
    if (!supported(isa)) continue;
    set_vector_isa(isa);
    f(isa);
  }
}

/// An exchange of robot agents (RobotAgent, RobotScanAgent) in lockstep rounds over `graph`
/// (each robot's neighbours), until no agent has news.
template <class Agent>
void exchange_in_rounds(std::vector<Agent>& agents, const std::vector<std::vector<int>>& graph) {
  for (bool news = true; news;) {
    std::vector<std::optional<std::vector<std::uint8_t>>> sent;
    for (Agent& agent : agents) sent.push_back(agent.exchange_outbox());
    news = std::ranges::any_of(sent, [](const auto& s) { return s.has_value(); });
    for (std::size_t receiver = 0; receiver < agents.size(); ++receiver)
      for (const int sender : graph[receiver])
        if (const auto& bytes = sent[static_cast<std::size_t>(sender)]) agents[receiver].receive_exchange(*bytes);
  }
}

/// Calls visit(team_of_target) for every assignment of disjoint teams to targets that covers
/// exactly covered_target_count targets (team index -1: uncovered).
void for_each_feasible_assignment(const QualityTable& table, const std::function<void(const std::vector<int>&)>& visit);

/// Optimum by enumerating every feasible assignment.
double brute_force_optimum(const QualityTable& table);

/// P⁺ of `target` by the planning model if `robots[k]` executes `actions[k]` and measures it:
/// the prior updated with the summed action_information.
Eigen::Matrix2d planned_posterior(const Instance& instance, int target, std::span<const int> robots,
                                  std::span<const int> actions);

/// The sparse quality table's property tests: instances of limited reach and whole assignments.

/// A random test instance (10 m × 10 m) whose robots see as far as `range` (inf: unlimited), some
/// with their own range or field of view, on one of the three metrics.
Instance limited_instance(std::mt19937_64& rng, int robots, int targets, int team_size, double range);

/// The ranges the property tests sweep: from nothing in reach to everything.
inline constexpr double reach_ranges[] = {0.3, 1.0, 2.0, 4.0, 8.0, std::numeric_limits<double>::infinity()};

/// Teams, actions and qualities of an assignment, for comparing two of them whole.
std::vector<std::tuple<int, std::vector<int>, std::vector<int>, double>> teams_of(const Assignment& a);

/// Whether the assignment is feasible: teams of n distinct robots, each robot and target at most
/// once, idle robots the rest, qualities those of the dense table.
void expect_feasible_on_dense(const Assignment& a, const Instance& instance, const QualityTable& dense);

/// Calls visit(track_of_detection) for every partial matching of `detections` detections to
/// `tracks` tracks (each at most once, -1: none) whose pairs all satisfy `allowed(track, detection)`.
void for_each_partial_matching(int detections, int tracks, const std::function<bool(int, int)>& allowed,
                               const std::function<void(const std::vector<int>&)>& visit);

/// Random gated pairs of a small scan: each (track, detection) gated with probability
/// `density`, ratios uniform in [low, high]; ordered by track, then detection.
std::vector<GatedPair> random_gated_pairs(std::mt19937_64& rng, int tracks, int detections, double density,
                                          double low, double high);

}  // namespace mrtt::test
