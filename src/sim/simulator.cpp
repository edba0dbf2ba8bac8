#include "mrtt/sim/simulator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/resilient/robust_value.hpp"
#include "decentralized/broadcast_rounds.hpp"
#include "mrtt/decentralized/network.hpp"
#include "mrtt/sim/radio_plan.hpp"
#include "mrtt/sim/world.hpp"
#include "mrtt/tracking/gospa.hpp"
#include "mrtt/tracking/planning_envelope.hpp"
#include "mrtt/tracking/robot_scan_tracker.hpp"
#include "mrtt/tracking/robot_tracker.hpp"
#include "mrtt/tracking/track_planning.hpp"
#include "mrtt/tracking/tracker.hpp"

namespace mrtt {

namespace {

/// The robots of `plan` (fleet indices) whose loss costs it most, `attacks` of them, on the
/// step's instance: every robot at `poses`, the targets' predicted estimates.
std::vector<int> worst_attack(const Scenario& scenario, std::span<const std::optional<Pose>> poses,
                              std::span<const Estimate> targets, const SolveResult& plan, int attacks) {
  return evaluate_robustness(step_instance(planning_instance(scenario), poses, targets).instance,
                             {plan.assignment, plan.backups}, attacks, 1e6)
      .attack;
}

/// The step's news shared over `graph` (DESIGN.md §6 "Closed loop"): each robot up has begun
/// the exchange with its own (measurements or a scan) and broadcasts what is new to it each round,
/// until no robot has news or the radio's max_rounds (default: one per robot).
template <class Item, class Holder>
detail::RoundAccount exchange_over(std::vector<Holder>& holders, const std::vector<std::vector<int>>& graph,
                                   std::span<const std::optional<Pose>> poses, const Communication& radio, int step) {
  using Items = std::vector<Item>;
  return detail::run_rounds<Items>(
      radio, graph,
      {.traffic = RadioTraffic::measurements,
       .step = static_cast<std::uint64_t>(step),
       .last_round = radio.max_rounds.value_or(static_cast<int>(holders.size()))},
      [&](std::size_t i) -> std::optional<detail::Broadcast<Items>> {
        if (!poses[i]) return std::nullopt;
        Items news = holders[i].outbox();
        if (news.empty()) return std::nullopt;
        const std::int64_t bytes = broadcast_bytes(news);
        return detail::Broadcast<Items>{std::move(news), bytes};
      },
      [&](std::size_t receiver, const Items& news) { holders[receiver].receive(news); },
      [](bool any_sent) { return !any_sent; });
}

/// The step's measurements shared over `graph`, each robot up starting with its own.
detail::RoundAccount exchange_measurements(std::vector<RobotTracker>& trackers, const std::vector<std::vector<int>>& graph,
                                           std::span<const std::optional<Pose>> poses, const Communication& radio, int step,
                                           std::span<const TargetObservation> observations) {
  for (std::size_t i = 0; i < trackers.size(); ++i)
    if (poses[i]) trackers[i].begin_exchange(observations);
  return exchange_over<SharedObservation>(trackers, graph, poses, radio, step);
}

/// The radio's record of a step: the planners' accounting, the exchange's, and the links (those
/// over which a broadcast of either was lost marked).
RadioRecord radio_record(const NetworkReport& planning, const std::vector<std::array<int, 2>>& planning_dropped,
                         const detail::RoundAccount& exchange, const std::vector<std::array<int, 2>>& links) {
  RadioRecord radio{.planning = planning, .exchange_rounds = exchange.rounds, .exchange_bytes = exchange.bytes};
  for (const std::array<int, 2>& link : links)
    radio.links.push_back({link[0], link[1], std::ranges::binary_search(planning_dropped, link) ||
                                                 std::ranges::binary_search(exchange.dropped_links, link)});
  return radio;
}

/// The index of the first robot up (0 when none is).
std::size_t first_up(std::span<const std::optional<Pose>> poses) {
  const auto first = std::ranges::find_if(poses, [](const std::optional<Pose>& pose) { return pose.has_value(); });
  return first == poses.end() ? 0 : static_cast<std::size_t>(first - poses.begin());
}

/// The largest distance between two robots' estimates of `target`, among the robots up.
double belief_spread(const std::vector<std::vector<Estimate>>& beliefs, std::span<const std::optional<Pose>> poses,
                     std::size_t target) {
  double spread = 0.0;
  for (std::size_t a = 0; a < beliefs.size(); ++a)
    for (std::size_t b = a + 1; b < beliefs.size(); ++b)
      if (poses[a] && poses[b]) spread = std::max(spread, (beliefs[a][target].mean - beliefs[b][target].mean).norm());
  return spread;
}

/// Links of the decentralized loop's graph per step, as recorded: the explicit links, else the
/// pairs within comm_range of robots spread uniformly over the world (all pairs at inf).
double expected_links(const Scenario& scenario) {
  const Communication& radio = scenario.fleet.communication->radio;
  if (radio.links) return static_cast<double>(radio.links->size());
  const double robots = static_cast<double>(scenario.fleet.robots.size()), pairs = robots * (robots - 1.0) / 2.0;
  const double disc = std::numbers::pi * radio.comm_range * radio.comm_range;  // inf at inf
  return pairs * std::min(1.0, disc / (scenario.world.width * scenario.world.height));
}

}  // namespace

/// The tracker side of a step, over the parts every loop has (the planner's fleet and settings):
/// the estimates the robots hold, how they plan on them, who measures what, and how the
/// measurements reach the estimates. Labelled: one target bank for the team (central), or one
/// tracker per robot and the radio between them (decentralized); or a tracker of unlabelled
/// detections. Simulator::step runs the stages in order.
class Simulator::Tracking {
 public:
  virtual ~Tracking() = default;
  /// Predicts every estimate to `time`, the step's end, when the measurements are taken.
  virtual void predict(int step, double time) = 0;
  /// Plans the step for the robots with a pose (none: down): one command per fleet robot; the
  /// idle robots search `search`, if given.
  virtual Plan plan(int step, std::span<const std::optional<Pose>> poses, const SearchMap* search) = 0;
  /// The targets' estimates the plan was made on.
  virtual std::vector<Estimate> planned(std::span<const std::optional<Pose>> poses) const = 0;
  /// Once the commands are carried out: the world's robots measure, the measurements reach the
  /// estimates, and `next` gets its targets (and what this tracker adds to a record).
  virtual void measure(const Plan& plan, std::span<const std::optional<Pose>> poses, World& world, StepRecord& next) = 0;
};

namespace {

/// A filter that has left the representable range (e.g. a huge process noise on a target no
/// robot sees) must stop the run with the step and target, never reach the outputs as NaN or inf.
void check_estimates(const TargetBank& bank, int step, std::span<const int> targets, const char* stage) {
  for (const int target : targets) {
    const Estimate& estimate = bank.estimate(target);
    const Eigen::Matrix2d& P = estimate.covariance;
    if (estimate.mean.allFinite() && P.allFinite() && P(0, 0) > 0.0 && P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0) > 0.0) continue;
    throw SolverError("step " + std::to_string(step) + ", target " + std::to_string(target) + ": the " + stage +
                             " estimate is no longer finite and positive definite (covariance trace " +
                             std::to_string(P.trace()) + ")");
  }
}

std::vector<int> all_targets(const TargetBank& bank) {
  std::vector<int> targets(static_cast<std::size_t>(bank.size()));
  std::iota(targets.begin(), targets.end(), 0);
  return targets;
}

/// Each covered target's team with its backups, robots increasing.
std::vector<TeamAssignment> teams_with_backups(const Plan& plan) {
  std::vector<TeamAssignment> teams = plan.result.assignment.teams;
  for (const Backup& backup : plan.result.backups)
    for (TeamAssignment& team : teams)
      if (team.target == backup.target) {
        const auto at = std::upper_bound(team.robots.begin(), team.robots.end(), backup.robot) - team.robots.begin();
        team.robots.insert(team.robots.begin() + at, backup.robot);
        team.actions.insert(team.actions.begin() + at, backup.action);
      }
  return teams;
}

/// Tracking of labelled measurements: each measurement reaches the filter of its target.
class LabelledTracking : public Simulator::Tracking {
 public:
  std::vector<Estimate> planned(std::span<const std::optional<Pose>> poses) const override {
    return shown(poses).estimates();
  }
  void measure(const Plan& plan, std::span<const std::optional<Pose>> poses, World& world, StepRecord& next) override {
    const std::vector<TeamAssignment> teams = measuring_teams(plan);
    const std::vector<TargetObservation> observations = world.observe(teams);
    update(next.step, poses, observations);
    const TargetBank& bank = shown(poses);
    for (std::size_t j = 0; j < world.targets().size(); ++j)
      next.targets.push_back({world.targets()[j], bank.estimate(static_cast<int>(j)), {}});
    for (const TargetObservation& observation : observations)
      next.targets[static_cast<std::size_t>(observation.target)].measured = true;
    for (const TeamAssignment& team : teams) {
      next.targets[static_cast<std::size_t>(team.target)].robots = team.robots;
      for (const TargetBank* member : banks()) check_estimates(*member, next.step, std::span(&team.target, 1), "updated");
    }
    record(next, poses);
  }

 protected:
  /// Who measures each target, once the commands are carried out.
  virtual std::vector<TeamAssignment> measuring_teams(const Plan& plan) const = 0;
  /// Brings the step's measurements to the estimates.
  virtual void update(int step, std::span<const std::optional<Pose>> poses,
                      std::span<const TargetObservation> observations) = 0;
  /// Every bank the step checks.
  virtual std::vector<const TargetBank*> banks() const = 0;
  /// The estimates a record shows.
  virtual const TargetBank& shown(std::span<const std::optional<Pose>> poses) const = 0;
  /// What this tracker adds to the record.
  virtual void record(StepRecord& /*next*/, std::span<const std::optional<Pose>> /*poses*/) const {}
};

/// One target bank for the team (centralized beliefs): the planner plans on it, the assignment's
/// teams with their backups measure, and the bank fuses every measurement.
class CentralTracking final : public LabelledTracking {
 public:
  CentralTracking(TargetBank bank, Planner& planner) : bank_(std::move(bank)), planner_(planner) {}

  void predict(int step, double time) override {
    bank_.predict_to(time);
    check_estimates(bank_, step, all_targets(bank_), "predicted");
  }
  Plan plan(int step, std::span<const std::optional<Pose>> poses, const SearchMap* search) override {
    return planner_.plan(step, poses, bank_.estimates(), search);
  }

 private:
  std::vector<TeamAssignment> measuring_teams(const Plan& plan) const override { return teams_with_backups(plan); }
  void update(int, std::span<const std::optional<Pose>>, std::span<const TargetObservation> observations) override {
    bank_.fuse(observations);
  }
  std::vector<const TargetBank*> banks() const override { return {&bank_}; }
  const TargetBank& shown(std::span<const std::optional<Pose>>) const override { return bank_; }

  TargetBank bank_;
  Planner& planner_;
};

/// The decentralized closed loop (DESIGN.md §6): one tracker per robot; each robot plans on its
/// own estimates over the step's radio, measures the target its own decision claims, and the
/// measurements travel over the same radio before each robot fuses what reached it.
class DecentralizedTracking final : public LabelledTracking {
 public:
  DecentralizedTracking(const TargetBank& bank, const Planner& planner, const ScenarioCommunication& communication)
      : planner_(planner), communication_(communication) {
    for (std::size_t i = 0; i < planner.fleet().robots.size(); ++i)
      trackers_.emplace_back(static_cast<int>(i), bank, communication.radio.hops);
  }

  void predict(int step, double time) override {
    for (RobotTracker& tracker : trackers_) {
      tracker.bank().predict_to(time);
      check_estimates(tracker.bank(), step, all_targets(tracker.bank()), "predicted");
    }
  }
  Plan plan(int step, std::span<const std::optional<Pose>> poses, const SearchMap*) override {  // validate() refuses a map here
    links_ = links_at(communication_, poses, step);
    graph_ = neighbours_over(links_, static_cast<int>(poses.size()));
    Communication radio = communication_.radio;
    radio.links = links_;
    RadioPlan planned = plan_over_radio(planner_, step, poses, beliefs(), radio);
    planning_ = planned.plan.result.network.value_or(NetworkReport{});
    planning_dropped_ = std::move(planned.dropped_links);
    return std::move(planned.plan);
  }

 private:
  std::vector<TeamAssignment> measuring_teams(const Plan& plan) const override {
    std::vector<int> formed;
    for (const TeamAssignment& team : plan.result.assignment.teams) formed.push_back(team.target);
    return claiming_teams(plan.robots, formed);
  }
  void update(int step, std::span<const std::optional<Pose>> poses,
              std::span<const TargetObservation> observations) override {
    exchange_ = exchange_measurements(trackers_, graph_, poses, communication_.radio, step, observations);
    for (std::size_t i = 0; i < poses.size(); ++i)
      if (poses[i]) trackers_[i].fuse();
  }
  std::vector<const TargetBank*> banks() const override {
    std::vector<const TargetBank*> banks;
    for (const RobotTracker& tracker : trackers_) banks.push_back(&tracker.bank());
    return banks;
  }
  /// The first robot up's.
  const TargetBank& shown(std::span<const std::optional<Pose>> poses) const override {
    return trackers_[first_up(poses)].bank();
  }
  void record(StepRecord& next, std::span<const std::optional<Pose>> poses) const override {
    next.beliefs = beliefs();
    for (std::size_t j = 0; j < next.targets.size(); ++j) next.targets[j].spread = belief_spread(next.beliefs, poses, j);
    next.radio = radio_record(planning_, planning_dropped_, exchange_, links_);
  }

  std::vector<std::vector<Estimate>> beliefs() const {
    std::vector<std::vector<Estimate>> beliefs;
    for (const RobotTracker& tracker : trackers_) beliefs.push_back(tracker.bank().estimates());
    return beliefs;
  }

  const Planner& planner_;
  const ScenarioCommunication& communication_;
  std::vector<RobotTracker> trackers_{};
  // This step's radio, as planned over.
  std::vector<std::array<int, 2>> links_{};
  std::vector<std::vector<int>> graph_{};
  NetworkReport planning_{};
  std::vector<std::array<int, 2>> planning_dropped_{};
  detail::RoundAccount exchange_{};
};

/// A track's filter that has left the representable range stops the run, as a target's does.
void check_track(const Estimate& estimate, int step, int track, const char* stage) {
  const Eigen::Matrix2d& P = estimate.covariance;
  if (estimate.mean.allFinite() && P.allFinite() && P(0, 0) > 0.0 && P(0, 0) * P(1, 1) - P(0, 1) * P(1, 0) > 0.0) return;
  throw SolverError("step " + std::to_string(step) + ", track " + std::to_string(track) + ": the " + stage +
                    " estimate is no longer finite and positive definite (covariance trace " + std::to_string(P.trace()) + ")");
}

/// The record's targets and tracks, paired by GOSPA, from the world and `tracks` as they are.
void record_tracks(const World& world, std::span<const Track> tracks, double cutoff, StepRecord& next,
                   const std::vector<Track>& deleted = {}) {
  std::vector<int> alive_targets;
  std::vector<Eigen::Vector2d> truths, means;
  std::vector<const Track*> confirmed;
  for (std::size_t j = 0; j < world.targets().size(); ++j) {
    next.targets.push_back({world.targets()[j], Estimate{}, {}});
    TargetRecord& target = next.targets.back();
    target.alive = world.alive(static_cast<int>(j));
    target.estimated = false;
    if (target.alive) alive_targets.push_back(static_cast<int>(j)), truths.push_back(target.truth);
  }
  DetectionRecord d;
  for (const Track& track : tracks) {
    d.tracks.push_back({track, -1});
    if (track.status != TrackStatus::confirmed) {
      ++d.tentative;
      continue;
    }
    ++d.confirmed;
    confirmed.push_back(&track);
    means.push_back(track.estimate.mean);
  }
  const Gospa g = gospa(truths, means, cutoff);
  for (std::size_t r = 0; r < truths.size(); ++r) {
    const int k = g.track_of_truth[r];
    if (k < 0) continue;
    const Track& track = *confirmed[static_cast<std::size_t>(k)];
    TargetRecord& target = next.targets[static_cast<std::size_t>(alive_targets[r])];
    target.track = track.id;
    target.estimate = track.estimate;
    target.estimated = true;
    std::ranges::find(d.tracks, track.id, [](const TrackRecord& t) { return t.track.id; })->target = alive_targets[r];
  }
  for (const Track& track : deleted) d.tracks.push_back({track, -1});
  d.gospa = g.distance;
  d.gospa_localisation = g.localisation;
  d.gospa_missed = g.missed;
  d.gospa_false = g.false_tracks;
  next.detection = std::move(d);
}

/// The teams that measure, each with the id of the track it planned on (in its members' tracker),
/// and the true target each finds where its track is predicted (-1: none).
struct MeasuringTeams {
  std::vector<TeamAssignment> teams{};  ///< targets: the world's
  std::vector<int> track_of_team{};
};

/// The world's scans of the step: with `measure: team`, each sensor pointed at its team's track
/// (an idle robot's at none).
WorldDetections detect_aimed(World& world, const MeasuringTeams& measuring, bool aimed) {
  WorldDetections detections = world.detect(measuring.teams);
  if (!aimed) return detections;
  for (Scan& scan : detections.scans) scan.aimed_track = -1;
  for (std::size_t t = 0; t < measuring.teams.size(); ++t)
    for (const int robot : measuring.teams[t].robots)
      for (Scan& scan : detections.scans)
        if (scan.robot == robot) scan.aimed_track = measuring.track_of_team[t];
  return detections;
}

/// Adds to `next` (its tracks recorded) what the step's scans and teams were.
void record_detections(StepRecord& next, const WorldDetections& detections, const TrackerStepReport& report,
                       const MeasuringTeams& measuring) {
  DetectionRecord& d = *next.detection;
  d.detections = report.detections;
  d.clutter = detections.clutter;
  d.gnn_clusters = report.gnn_clusters;
  for (std::size_t k = 0; k < detections.scans.size(); ++k) {
    const Scan& scan = detections.scans[k];
    for (std::size_t n = 0; n < scan.detections.size(); ++n)
      d.reported.push_back({scan.robot, scan.detections[n], detections.sources[k][n]});
  }
  for (const std::vector<int>& sources : detections.sources)
    for (const int target : sources)
      if (target >= 0) next.targets[static_cast<std::size_t>(target)].measured = true;
  const std::vector<TeamAssignment>& teams = measuring.teams;
  for (std::size_t t = 0; t < teams.size(); ++t) {
    for (const int robot : teams[t].robots) {
      next.robots[static_cast<std::size_t>(robot)].target = teams[t].target;
      next.robots[static_cast<std::size_t>(robot)].track = measuring.track_of_team[t];
    }
    if (teams[t].target < 0) continue;
    std::vector<int>& robots = next.targets[static_cast<std::size_t>(teams[t].target)].robots;
    robots.insert(robots.end(), teams[t].robots.begin(), teams[t].robots.end());
    std::ranges::sort(robots);
  }
}

/// Tracking from unlabelled detections (DESIGN.md §9): one Tracker for the team. The planner
/// plans on its confirmed and tentative tracks, a team aims its sensors where its track is (and
/// finds the true target there, if any), every robot up reports a scan with its clutter, and
/// the tracker associates them.
class DetectionTracking final : public Simulator::Tracking {
 public:
  DetectionTracking(const Scenario& scenario, const World& world, Planner& planner)
      : tracker_(association_settings(scenario), known_tracks(scenario, world.initial_estimates())),
        planner_(planner),
        aimed_(scenario.fleet.measure == Measure::team),
        gate_probability_(scenario.tracker.gate_probability),
        cutoff_(scenario.tracker.gospa_cutoff) {}

  void predict(int step, double time) override {
    predicted_ = tracker_.predicted(time);
    for (std::size_t k = 0; k < predicted_.size(); ++k) check_track(predicted_[k], step, tracker_.tracks()[k].id, "predicted");
  }
  /// Over the confirmed tracks, then the tentative ones with the robots left idle (plan_tracks).
  Plan plan(int step, std::span<const std::optional<Pose>> poses, const SearchMap* search) override {
    return plan_tracks(planner_, step, poses, tracker_.tracks(), predicted_, search);
  }
  std::vector<Estimate> planned(std::span<const std::optional<Pose>>) const override { return predicted_; }

  void measure(const Plan& plan, std::span<const std::optional<Pose>>, World& world, StepRecord& next) override {
    // The planner's targets are the tracks; each team finds the true target where its track is.
    MeasuringTeams measuring{teams_with_backups(plan)};
    for (TeamAssignment& team : measuring.teams) {
      measuring.track_of_team.push_back(tracker_.tracks()[static_cast<std::size_t>(team.target)].id);
      team.target = world.target_near(predicted_[static_cast<std::size_t>(team.target)], gate_probability_);
    }
    const WorldDetections detections = detect_aimed(world, measuring, aimed_);
    const TrackerStepReport report = tracker_.step(next.time, detections.scans);
    for (const Track& track : tracker_.tracks()) check_track(track.estimate, next.step, track.id, "updated");
    record_tracks(world, tracker_.tracks(), cutoff_, next, report.deleted);
    record_detections(next, detections, report, measuring);
  }

  /// The record's targets and tracks at the start.
  void record(const World& world, StepRecord& next) const { record_tracks(world, tracker_.tracks(), cutoff_, next); }

 private:
  Tracker tracker_;
  Planner& planner_;
  bool aimed_;  ///< `measure: team`
  double gate_probability_, cutoff_;
  std::vector<Estimate> predicted_{};  ///< the live tracks', at the step's end
};

/// GOSPA between every two robots' confirmed tracks (robots up): mean and max over the pairs.
std::array<double, 2> belief_gospa(const std::vector<std::vector<Track>>& beliefs, std::span<const std::optional<Pose>> poses,
                                   double cutoff) {
  std::vector<std::vector<Eigen::Vector2d>> means(beliefs.size());
  for (std::size_t i = 0; i < beliefs.size(); ++i)
    for (const Track& track : beliefs[i])
      if (track.status == TrackStatus::confirmed) means[i].push_back(track.estimate.mean);
  double sum = 0.0, max = 0.0, pairs = 0.0;
  for (std::size_t a = 0; a < beliefs.size(); ++a)
    for (std::size_t b = a + 1; b < beliefs.size(); ++b)
      if (poses[a] && poses[b]) {
        const double d = gospa(means[a], means[b], cutoff).distance;
        sum += d, max = std::max(max, d), pairs += 1.0;
      }
  return {pairs > 0.0 ? sum / pairs : 0.0, max};
}

/// Tracking from unlabelled detections in the decentralized closed loop (DESIGN.md §6, §9): one
/// tracker of detections per robot. The robots up whose tracks have one digest (track_digest: the
/// same tracks, bit for bit, but with probability 2⁻⁶⁴) plan together over the step's radio, confirmed tracks first (plan_confirmed_first over plan_over_radio), naming a
/// target by its index in their common track list (exactly what RobotScanAgents do); robots that
/// disagree do not take each other's planning messages, so every team is formed among robots of one belief and feasibility holds in
/// robot space whatever they believe (docs/decentralized.md "Detections"). Each robot aims at its
/// own track, every robot up reports a scan, the scans travel over the same radio, and each robot
/// associates the scans it holds.
class DecentralizedDetectionTracking final : public Simulator::Tracking {
 public:
  DecentralizedDetectionTracking(const Scenario& scenario, const World& world, const Planner& planner,
                                 const ScenarioCommunication& communication)
      : planner_(planner),
        communication_(communication),
        aimed_(scenario.fleet.measure == Measure::team),
        gate_probability_(scenario.tracker.gate_probability),
        cutoff_(scenario.tracker.gospa_cutoff) {
    const Tracker tracker(association_settings(scenario), known_tracks(scenario, world.initial_estimates()));
    for (std::size_t i = 0; i < scenario.fleet.robots.size(); ++i)
      robots_.emplace_back(static_cast<int>(i), tracker, communication.radio.hops);
    predicted_.resize(robots_.size());
  }

  void predict(int step, double time) override {
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const Tracker& tracker = robots_[i].tracker();
      predicted_[i] = tracker.predicted(time);
      for (std::size_t k = 0; k < predicted_[i].size(); ++k) check_track(predicted_[i][k], step, tracker.tracks()[k].id, "predicted");
    }
  }

  Plan plan(int step, std::span<const std::optional<Pose>> poses, const SearchMap*) override {  // validate() refuses a map here
    links_ = links_at(communication_, poses, step);
    graph_ = neighbours_over(links_, static_cast<int>(poses.size()));
    Communication radio = communication_.radio;
    radio.links = links_;
    group_.assign(robots_.size(), -1);
    Plan plan;
    plan.robots.assign(robots_.size(), RobotCommand{});
    planning_dropped_.clear();
    for (std::size_t leader = 0; leader < robots_.size(); ++leader) {
      if (!poses[leader] || group_[leader] >= 0) continue;
      // The robots up that hold the leader's tracks plan together; the others are not up to them.
      // A robot knows who shares its belief only by the digest of their tracks in their messages.
      const std::vector<Track>& tracks = robots_[leader].tracker().tracks();
      const std::uint64_t digest = track_digest(tracks);
      std::vector<std::optional<Pose>> members(poses.size());
      for (std::size_t i = leader; i < robots_.size(); ++i)
        if (poses[i] && group_[i] < 0 && track_digest(robots_[i].tracker().tracks()) == digest)
          group_[i] = static_cast<int>(leader), members[i] = poses[i];
      // A robot knows only the teams it heard of: it heads for the confirmed tracks it knows no
      // team for, and plans the tentative ones once it knows every confirmed one has a team (on a
      // connected lossless graph, the whole group's facts; across a partition, its side's).
      std::vector<std::vector<int>> known_covered;  // the first plan's, per fleet robot
      std::size_t confirmed = 0;
      const auto plan_subset = [&](std::span<const std::optional<Pose>> robots, const std::vector<int>& chosen) {
        std::vector<Estimate> targets;
        for (const int k : chosen) targets.push_back(predicted_[leader][static_cast<std::size_t>(k)]);
        const std::vector<std::vector<Estimate>> beliefs(robots_.size(), targets);  // the members' are all the leader's
        RadioPlan over = plan_over_radio(planner_, step, robots, beliefs, radio, IdleTargets::known);
        planning_dropped_.insert(planning_dropped_.end(), over.dropped_links.begin(), over.dropped_links.end());
        if (known_covered.empty()) known_covered = std::move(over.known_covered), confirmed = chosen.size();
        return plan_renamed(std::move(over.plan), chosen);
      };
      const Plan planned = plan_confirmed_first(members, tracks, false, plan_subset, [&](int robot, const Plan&) {
        return known_covered[static_cast<std::size_t>(robot)].size() == confirmed;
      });
      for (std::size_t i = 0; i < robots_.size(); ++i)
        if (members[i]) plan.robots[i] = planned.robots[i];
      Assignment& a = plan.result.assignment;
      const Assignment& b = planned.result.assignment;
      a.teams.insert(a.teams.end(), b.teams.begin(), b.teams.end());  // targets: indices into their members' tracks
      a.idle_robots.insert(a.idle_robots.end(), b.idle_robots.begin(), b.idle_robots.end());
      a.value += b.value;
      a.algorithm = b.algorithm, a.team_size = b.team_size;
      const NetworkReport network = planned.result.network.value_or(NetworkReport{});
      if (!plan.result.network) plan.result.network = network;
      else add_report(*plan.result.network, network, false);
      plan.seconds += planned.seconds;
    }
    std::ranges::sort(plan.result.assignment.idle_robots);
    std::ranges::sort(planning_dropped_);
    planning_dropped_.erase(std::unique(planning_dropped_.begin(), planning_dropped_.end()), planning_dropped_.end());
    planning_ = plan.result.network.value_or(NetworkReport{});
    return plan;
  }
  std::vector<Estimate> planned(std::span<const std::optional<Pose>> poses) const override { return predicted_[first_up(poses)]; }

  void measure(const Plan& plan, std::span<const std::optional<Pose>> poses, World& world, StepRecord& next) override {
    // Each robot's target is its own track; the robots of one belief with one track are a team.
    MeasuringTeams measuring;
    std::vector<std::array<int, 2>> keys;  // (group, track index) per team
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      const RobotCommand& command = plan.robots[i];
      if (!poses[i] || command.status != RobotStatus::assigned || command.target < 0) continue;
      const std::array<int, 2> key{group_[i], command.target};
      auto at = std::ranges::find(keys, key);
      if (at == keys.end()) {
        const auto k = static_cast<std::size_t>(command.target);
        keys.push_back(key);
        measuring.teams.push_back({world.target_near(predicted_[i][k], gate_probability_), {}, {}});
        measuring.track_of_team.push_back(robots_[i].tracker().tracks()[k].id);
        at = keys.end() - 1;
      }
      TeamAssignment& team = measuring.teams[static_cast<std::size_t>(at - keys.begin())];
      team.robots.push_back(static_cast<int>(i));
      team.actions.push_back(command.action);
    }
    const WorldDetections detections = detect_aimed(world, measuring, aimed_);
    for (const Scan& scan : detections.scans) robots_[static_cast<std::size_t>(scan.robot)].begin_exchange(next.time, scan);
    exchange_ = exchange_over<SharedScan>(robots_, graph_, poses, communication_.radio, next.step);
    TrackerStepReport shown;
    const std::size_t first = first_up(poses);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
      if (!poses[i]) continue;
      TrackerStepReport report = robots_[i].step();
      for (const Track& track : robots_[i].tracker().tracks()) check_track(track.estimate, next.step, track.id, "updated");
      if (i == first) shown = std::move(report);
    }
    record_tracks(world, robots_[first].tracker().tracks(), cutoff_, next, shown.deleted);
    record_detections(next, detections, shown, measuring);
    record(next, poses);
    next.radio = radio_record(planning_, planning_dropped_, exchange_, links_);
  }

  /// The robots' tracks and the spread between them.
  void record(StepRecord& next, std::span<const std::optional<Pose>> poses) const {
    DetectionRecord& d = *next.detection;
    for (const RobotScanTracker& robot : robots_) d.robot_tracks.push_back(robot.tracker().tracks());
    const std::array<double, 2> spread = belief_gospa(d.robot_tracks, poses, cutoff_);
    d.belief_gospa_mean = spread[0], d.belief_gospa_max = spread[1];
  }
  /// The record's targets and tracks at the start: every robot's are the scenario's priors.
  void record(const World& world, StepRecord& next) const {
    record_tracks(world, robots_[0].tracker().tracks(), cutoff_, next);
    for (const RobotScanTracker& robot : robots_) next.detection->robot_tracks.push_back(robot.tracker().tracks());
  }

 private:
  const Planner& planner_;
  const ScenarioCommunication& communication_;
  bool aimed_;  ///< `measure: team`
  double gate_probability_, cutoff_;
  std::vector<RobotScanTracker> robots_{};
  std::vector<std::vector<Estimate>> predicted_{};  ///< per robot: its live tracks', at the step's end
  // This step's radio, as planned over, and the belief each robot up planned with (its leader).
  std::vector<std::array<int, 2>> links_{};
  std::vector<std::vector<int>> graph_{};
  std::vector<int> group_{};
  NetworkReport planning_{};
  std::vector<std::array<int, 2>> planning_dropped_{};
  detail::RoundAccount exchange_{};
};

}  // namespace

namespace {

/// The search map's state, updated after each step (DESIGN.md §10), and what a record shows of it.
struct Search {
  SearchMap map;
  std::vector<int> confirmed{};  ///< ids of the tracks confirmed so far, increasing

  SearchRecord record() const { return {map.total(), {map.masses().begin(), map.masses().end()}}; }

  /// The step's births' expected mass (the world's birth process and the map's own birth rate);
  /// every robot up's look from its new pose; and the cells of each track the step confirmed emptied.
  void update(const World& world, const StepRecord& next) {
    const Scenario& scenario = world.scenario();
    if (const std::optional<BirthProcess>& births = scenario.world.births) map.add(births->low, births->high, births->rate * scenario.dt);
    if (const double rate = map.settings().birth_rate; rate > 0.0)
      map.add({0.0, 0.0}, {scenario.world.width, scenario.world.height}, rate * scenario.dt);
    for (int i = 0; i < static_cast<int>(world.robots().size()); ++i)
      if (world.up(i)) map.observe(world.robots()[static_cast<std::size_t>(i)], sensing_region(scenario, i));
    if (next.detection) note_confirmed(*next.detection, true);
  }
  /// Records the confirmed tracks of `detection`; those new to it empty their cells when `remove`.
  void note_confirmed(const DetectionRecord& detection, bool remove) {
    for (const TrackRecord& t : detection.tracks) {
      if (t.track.status != TrackStatus::confirmed) continue;
      const auto at = std::ranges::lower_bound(confirmed, t.track.id);
      if (at != confirmed.end() && *at == t.track.id) continue;
      confirmed.insert(at, t.track.id);
      if (remove) map.remove_found(t.track.estimate);
    }
  }
};

}  // namespace

/// The parts of the loop: the world, the planner (the fleet, its actions and settings), the
/// tracking on them, and the search map, if any.
struct Simulator::Loop {
  World world;
  Planner planner;
  std::unique_ptr<Tracking> tracking{};
  std::optional<Search> search{};
};

Simulator::Simulator(Scenario scenario, SimulationOptions options) : options_(std::move(options)) {
  World world(std::move(scenario));  // validates
  const Scenario& s = world.scenario();
  TargetBank bank(tracker_models(s), world.initial_estimates(), s.fleet.sensor_noise, s.dt);
  PlannerSettings settings = planner_settings(s);
  settings.execution = options_.execution;
  Planner planner(planning_instance(s), settings);
  loop_ = std::make_unique<Loop>(Loop{std::move(world), std::move(planner)});
  const Scenario& kept = loop_->world.scenario();
  const World& w = loop_->world;
  for (const Pose& pose : w.robots()) current_.robots.push_back({pose, RobotStatus::idle, -1, -1});
  if (kept.search) {
    loop_->search = Search{SearchMap(kept.world.width, kept.world.height, *kept.search, kept.world.detection)};
    current_.search = loop_->search->record();
  }
  if (tracks_detections(kept) && kept.fleet.communication) {
    auto tracking = std::make_unique<DecentralizedDetectionTracking>(kept, w, loop_->planner, *kept.fleet.communication);
    tracking->record(w, current_);
    loop_->tracking = std::move(tracking);
    return;
  }
  if (tracks_detections(kept)) {
    auto tracking = std::make_unique<DetectionTracking>(kept, w, loop_->planner);
    tracking->record(w, current_);
    if (loop_->search) loop_->search->note_confirmed(*current_.detection, false);  // the known targets are not in the map
    loop_->tracking = std::move(tracking);
    return;
  }
  if (kept.fleet.communication)
    loop_->tracking = std::make_unique<DecentralizedTracking>(bank, loop_->planner, *kept.fleet.communication);
  else
    loop_->tracking = std::make_unique<CentralTracking>(std::move(bank), loop_->planner);
  for (std::size_t j = 0; j < w.targets().size(); ++j)
    current_.targets.push_back({w.targets()[j], w.initial_estimates()[j], {}});
  if (kept.fleet.communication) current_.beliefs.assign(kept.fleet.robots.size(), w.initial_estimates());
}

const Scenario& Simulator::scenario() const { return loop_->world.scenario(); }

Simulator::~Simulator() = default;
Simulator::Simulator(Simulator&&) noexcept = default;
Simulator& Simulator::operator=(Simulator&&) noexcept = default;

const StepRecord& Simulator::step() {
  if (done()) return current_;
  Loop& loop = *loop_;
  Tracking& tracking = *loop.tracking;
  const Scenario& scenario = loop.world.scenario();  // the failure schedule, with the attacks so far
  StepRecord next;
  next.step = current_.step + 1;
  next.time = next.step * scenario.dt;

  // Predict: every estimate to the step's end, when the measurements are taken.
  tracking.predict(next.step, next.time);
  // Plan, with the robots that are up, at their poses before the step's actions.
  std::vector<std::optional<Pose>> poses(scenario.fleet.robots.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (!is_down(scenario, static_cast<int>(i), next.step)) poses[i] = current_.robots[i].pose;
  Plan plan = tracking.plan(next.step, poses, loop.search ? &loop.search->map : nullptr);
  next.planning_seconds = plan.seconds;
  next.planned_value = plan.result.assignment.value;
  for (const AdversarialFailure& attack : scenario.world.adversarial_failures) {
    if (attack.step != next.step) continue;
    std::vector<std::optional<Pose>> now;
    for (const RobotRecord& robot : current_.robots) now.emplace_back(robot.pose);
    for (const int robot : worst_attack(scenario, now, tracking.planned(poses), plan.result, attack.attacks)) {
      loop.world.add_failure({robot, next.step});
      plan.robots[static_cast<std::size_t>(robot)] = {};
    }
  }
  // Act and move.
  std::vector<Action> actions(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i)
    if (plan.robots[i].action >= 0) actions[i] = loop.planner.action(static_cast<int>(i), plan.robots[i].action);
  loop.world.advance(actions);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const RobotCommand& command = plan.robots[i];
    next.robots.push_back({loop.world.robots()[i], command.status, command.action, command.target});
  }
  // Measure and update: the robots measure (or detect), and the measurements reach the estimates.
  tracking.measure(plan, poses, loop.world, next);
  if (loop.search) {
    loop.search->update(loop.world, next);
    next.search = loop.search->record();
  }
  current_ = std::move(next);
  return current_;
}

std::size_t simulation_bytes(const Scenario& scenario) {
  // Per step: the records, plus the text of the CSV tables and the replay page, all held at
  // once while the files are written: about 400 bytes per robot and per target (calibrated on
  // large.yaml: 8000 steps peak at 281 MB). The decentralized loop also records every robot's
  // own estimates and the step's links (a record, and a list of three in the replay page).
  const double robots = static_cast<double>(scenario.fleet.robots.size()), targets = static_cast<double>(scenario.world.targets.size());
  double per_step = static_cast<double>(sizeof(StepRecord)) + robots * (sizeof(RobotRecord) + 400.0) +
                    targets * (sizeof(TargetRecord) + sizeof(int) * scenario.tracker.team_size + 400.0);
  if (tracks_detections(scenario)) {  // the tracks (about the targets and a step's clutter) and their rows
    const double births = scenario.world.births ? scenario.world.births->rate * scenario.dt * std::max(scenario.steps, 0) : 0.0;
    const double clutter = robots * scenario.world.clutter_rate;
    per_step += (targets + births) * (sizeof(TargetRecord) + 400.0) +
                (targets + births + clutter) * (sizeof(TrackRecord) + 200.0) +
                // the detections, about one per target, and their marks in the replay page
                (targets + births + clutter) * (sizeof(ReportedDetection) + 60.0);
    if (scenario.fleet.communication) per_step += robots * (targets + births + clutter) * sizeof(Track);  // every robot's tracks
  }
  if (const std::optional<SearchSettings>& search = scenario.search; search && search->cell > 0.0) {
    // The map's cells: a record's, and a number in the replay page (validate() refuses a bad cell).
    const double cells = std::ceil(scenario.world.width / search->cell) * std::ceil(scenario.world.height / search->cell);
    per_step += cells * (sizeof(float) + 8.0);
  }
  if (scenario.fleet.communication)
    per_step += robots * (sizeof(std::vector<Estimate>) + targets * sizeof(Estimate)) +
                expected_links(scenario) * (sizeof(LinkRecord) + 120.0);
  const double bytes = (static_cast<double>(std::max(scenario.steps, 0)) + 1.0) * per_step;
  return bytes >= 1.8e19 ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(bytes);
}

SimulationResult simulate(const Scenario& scenario, const SimulationOptions& options, std::exception_ptr* error) {
  check_memory_limit(static_cast<double>(simulation_bytes(scenario)), options.execution.max_memory_bytes,
                     "the records and outputs of " + std::to_string(scenario.steps) + " steps of " +
                         std::to_string(scenario.fleet.robots.size()) + " robots and " + std::to_string(scenario.world.targets.size()) +
                         " targets",
                     "need about");
  Simulator simulator(scenario, options);
  SimulationResult result{simulator.scenario(), {simulator.current()}};
  result.steps.reserve(static_cast<std::size_t>(scenario.steps) + 1);
  while (!simulator.done() && !options.execution.stop.stop_requested()) {
    try {
      result.steps.push_back(simulator.step());
    } catch (const Stopped&) {  // the step under way gave up: the result ends with the last one done
      break;
    } catch (...) {
      if (!error) throw;
      *error = std::current_exception();
      break;
    }
    if (options.progress) options.progress(simulator.current().step, scenario.steps);
  }
  return result;
}

double mean_estimation_error(const StepRecord& step) {
  double sum = 0.0, count = 0.0;
  for (const TargetRecord& t : step.targets)
    if (t.estimated) sum += (t.estimate.mean - t.truth).norm(), ++count;
  return count > 0.0 ? sum / count : 0.0;
}

double mean_covariance_trace(const StepRecord& step) {
  double sum = 0.0, count = 0.0;
  for (const TargetRecord& t : step.targets)
    if (t.estimated) sum += t.estimate.covariance.trace(), ++count;
  return count > 0.0 ? sum / count : 0.0;
}

namespace {

/// A step's GOSPA: as recorded when tracking from detections; else between the targets alive
/// and their estimates.
Gospa step_gospa(const StepRecord& step, double cutoff) {
  if (const std::optional<DetectionRecord>& d = step.detection) {
    Gospa g;
    g.distance = d->gospa;
    g.localisation = d->gospa_localisation;
    g.missed = d->gospa_missed;
    g.false_tracks = d->gospa_false;
    return g;
  }
  std::vector<Eigen::Vector2d> truths, estimates;
  for (const TargetRecord& t : step.targets) {
    if (t.alive) truths.push_back(t.truth);
    if (t.alive && t.estimated) estimates.push_back(t.estimate.mean);
  }
  return gospa(truths, estimates, cutoff);
}

}  // namespace

SimulationSummarizer::SimulationSummarizer(const Scenario& scenario, int steps)
    : steps_(std::max(steps, 0)), gospa_cutoff_(scenario.tracker.gospa_cutoff) {
  for (const ScenarioTarget& target : scenario.world.targets) known_at_start_.push_back(known_at_start(target));
  planning_seconds_.reserve(static_cast<std::size_t>(std::max(steps_, 1)));
}

void SimulationSummarizer::add(const StepRecord& step) {
  // Steps 1..T are averaged; step 0 only when it is the whole run. "final" is the last step given.
  sums_.final_trace = mean_covariance_trace(step);
  sums_.final_error = mean_estimation_error(step);
  if (step.detection) {  // GOSPA partners (switches), when each target appears, is detected and is paired
    last_partner_.resize(step.targets.size(), -1);
    appeared_.resize(step.targets.size(), -1.0);
    confirmed_.resize(step.targets.size(), -1.0);
    discovery_.resize(step.targets.size());
    for (std::size_t j = 0; j < step.targets.size(); ++j) {
      const TargetRecord& t = step.targets[j];
      if (t.alive && appeared_[j] < 0.0) appeared_[j] = step.time;
      Discovery& d = discovery_[j];
      if (t.measured && appeared_[j] >= 0.0 && d.detected < 0.0) d.detected = step.time;
      d.found |= t.track >= 0;
      if (t.track < 0) continue;
      if (confirmed_[j] < 0.0) confirmed_[j] = step.time;
      if (last_partner_[j] >= 0 && last_partner_[j] != t.track) ++sums_.track_switches;
      last_partner_[j] = t.track;
    }
  }
  if (step.step == 0 && steps_ > 0) return;
  const double count = std::max(steps_, 1);
  sums_.mean_trace += mean_covariance_trace(step) / count;
  sums_.mean_error += mean_estimation_error(step) / count;
  const Gospa g = step_gospa(step, gospa_cutoff_);
  sums_.mean_gospa += g.distance / count;
  sums_.mean_gospa_localisation += g.localisation / count;
  sums_.mean_gospa_missed += g.missed / count;
  sums_.mean_gospa_false += g.false_tracks / count;
  planning_seconds_.push_back(step.planning_seconds);
  if (!step.radio) return;
  const auto up = std::ranges::count_if(step.robots, [](const RobotRecord& r) { return r.status != RobotStatus::failed; });
  sums_.mean_rounds += step.radio->planning.rounds / count;
  sums_.max_rounds = std::max(sums_.max_rounds, step.radio->planning.rounds);
  if (up > 0) sums_.mean_bytes_per_robot += static_cast<double>(step.radio->bytes()) / static_cast<double>(up) / count;
  for (const TargetRecord& t : step.targets) sums_.max_spread = std::max(sums_.max_spread, t.spread);
}

SimulationSummary SimulationSummarizer::summary() const {
  SimulationSummary summary = sums_;
  for (std::size_t j = 0; j < appeared_.size(); ++j) {
    if (appeared_[j] < 0.0 || (j < known_at_start_.size() && known_at_start_[j])) continue;  // never alive, or a track from the start
    const Discovery& d = discovery_[j];
    ++summary.undiscovered;
    summary.discovered += d.found ? 1 : 0;
    if (d.detected >= 0.0) summary.detection_delays.push_back(d.detected - appeared_[j]);
    if (confirmed_[j] >= appeared_[j])
      summary.confirmation_delays.push_back(confirmed_[j] - appeared_[j]);
    else
      ++summary.never_confirmed;
  }
  if (planning_seconds_.empty()) return summary;
  std::vector<double> planning = planning_seconds_;
  std::sort(planning.begin(), planning.end());
  const std::size_t n = planning.size();
  summary.median_planning_seconds = n % 2 ? planning[n / 2] : 0.5 * (planning[n / 2 - 1] + planning[n / 2]);
  summary.max_planning_seconds = planning.back();
  return summary;
}

std::optional<double> SimulationSummary::mean_time_to_first_detection() const {
  if (detection_delays.empty()) return std::nullopt;
  double sum = 0.0;
  for (const double delay : detection_delays) sum += delay;
  return sum / static_cast<double>(detection_delays.size());
}

SimulationSummary summarize(const SimulationResult& result) {
  if (result.steps.empty()) return {};
  SimulationSummarizer summarizer(result.scenario, static_cast<int>(result.steps.size()) - 1);
  for (const StepRecord& step : result.steps) summarizer.add(step);
  return summarizer.summary();
}

}  // namespace mrtt
