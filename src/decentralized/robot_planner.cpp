#include "mrtt/decentralized/robot_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "decentralized/protocol.hpp"
#include "mrtt/assign/assignment.hpp"
#include "mrtt/decentralized/communication.hpp"
#include "mrtt/error.hpp"

namespace mrtt {

namespace detail {

int rounds_per_delivery(double drop_probability) {
  return static_cast<int>(std::ceil(1.0 / (1.0 - std::min(drop_probability, largest_planned_drop))));
}

namespace {

void check_index(int index, int count, const std::string& where) {
  if (index < 0 || index >= count)
    throw InvalidInput(where, std::to_string(index) + " is not in [0, " + std::to_string(count) + ")");
}

/// A hop count the receiver could not add its own delivery to.
constexpr int most_hops = std::numeric_limits<int>::max();

/// "message.<list>[k]": spelled out only for an error (receive checks every state and bid).
std::string element(const char* list, std::size_t k) { return std::string("message.") + list + "[" + std::to_string(k) + "]"; }

}  // namespace

Protocol::Protocol(RobotView view, const RobotPlannerSettings& settings)
    : view_(std::move(view)),
      settings_(settings),
      robots_(view_.num_robots),
      targets_(static_cast<int>(view_.targets.size())),
      team_size_(view_.settings.team_size) {
  if (robots_ < 1) throw InvalidInput("num_robots", std::to_string(robots_) + " is not ≥ 1");
  check_index(view_.robot, robots_, "robot");
  if (view_.self.actions.empty()) throw InvalidInput("self.actions", "a view spells out its robot's action set");
  if (team_size_ < 1 || team_size_ > robots_)
    throw InvalidInput("settings.team_size", std::to_string(team_size_) + " is not in [1, " + std::to_string(robots_) + "]");
  check_hop_or_round_limit(settings_.hops, "hops");
  check_hop_or_round_limit(settings_.max_rounds, "max_rounds");
  if (settings_.patience < 1) throw InvalidInput("patience", std::to_string(settings_.patience) + " is not ≥ 1");
  if (!(settings_.drop_probability >= 0.0 && settings_.drop_probability <= 1.0))
    throw InvalidInput("drop_probability", std::to_string(settings_.drop_probability) + " is not in [0, 1]");
  max_rounds_ = settings_.max_rounds.value_or(default_max_rounds(robots_, targets_, team_size_, settings_.drop_probability));
  const std::int64_t patience = settings_.patience, most = std::numeric_limits<int>::max();
  repeat_wait_ = static_cast<int>(std::min(patience + loss_wait(settings_.drop_probability), most));
  wait_ = static_cast<int>(std::min(patience + 2 * std::int64_t{loss_wait(settings_.drop_probability)}, most));
  hop_rounds_ = lossy() ? rounds_per_delivery(settings_.drop_probability) : 1;
}

void Protocol::receive(const Message& message) {
  check_index(message.sender, robots_, "message.sender");
  if (message.team_size != team_size_)
    throw InvalidInput("message.team_size", std::to_string(message.team_size) + " is not this step's " + std::to_string(team_size_));
  if (!message.heard.empty() && message.heard.size() != static_cast<std::size_t>(robots_))
    throw InvalidInput("message.heard", std::to_string(message.heard.size()) + " bits for " + std::to_string(robots_) + " robots");
  for (std::size_t k = 0; k < message.states.size(); ++k) {
    const RobotState& state = message.states[k];
    const auto where = [&](const char* field) { return element("states", k) + field; };
    if (state.robot < 0 || state.robot >= robots_) check_index(state.robot, robots_, where(".robot"));
    if (state.hops < 0) throw InvalidInput(where(".hops"), std::to_string(state.hops) + " is negative");
    if (state.hops == most_hops) throw InvalidInput(where(".hops"), "cannot travel one more delivery");
    if (state.actions.empty()) throw InvalidInput(where(".actions"), "empty action set");
    if (!valid_sensing(state.region)) validate_sensing(state.region, element("states", k));
  }
  const int own_actions = static_cast<int>(view_.self.actions.size());
  for (std::size_t k = 0; k < message.bids.size(); ++k) {
    const Bid& bid = message.bids[k];
    const auto where = [&](const char* field) { return element("bids", k) + field; };
    const auto check = [&](int index, int count, const char* field) {
      if (index < 0 || index >= count) check_index(index, count, where(field));
    };
    check(bid.target, targets_, ".target");
    check(bid.key, bid.kind == BidKind::target_best || bid.kind == BidKind::taken ? targets_ : robots_, ".key");
    if (bid.hops < 0) throw InvalidInput(where(".hops"), std::to_string(bid.hops) + " is negative");
    if (bid.hops == most_hops) throw InvalidInput(where(".hops"), "cannot travel one more delivery");
    if (bid.team.size() != static_cast<std::size_t>(team_size_) || bid.actions.size() != bid.team.size())
      throw InvalidInput(where(".team"), "not " + std::to_string(team_size_) + " robots with one action each");
    for (std::size_t m = 0; m < bid.team.size(); ++m) {
      check(bid.team[m], robots_, ".team");
      if (m > 0 && bid.team[m] <= bid.team[m - 1]) throw InvalidInput(where(".team"), "robots not increasing");
      if (bid.actions[m] < 0) throw InvalidInput(where(".actions"), std::to_string(bid.actions[m]) + " is negative");
      if (bid.team[m] == view_.robot) check(bid.actions[m], own_actions, ".actions");  // it may become our decision
    }
  }
  if (const std::optional<EpochReport>& epochs = message.epochs) {
    if (epochs->epoch < 1) throw InvalidInput("message.epochs.epoch", std::to_string(epochs->epoch) + " is not ≥ 1");
    if (epochs->content != 0 && epochs->content != epochs->epoch && epochs->content != epochs->epoch - 1)
      throw InvalidInput("message.epochs.content", std::to_string(epochs->content) + " is not 0, the epoch " +
                                                       std::to_string(epochs->epoch) + " or the one before");
    if (epochs->content == 0 && epochs->silent) throw InvalidInput("message.epochs.silent", "set without a content epoch");
    if (epochs->holds.size() != static_cast<std::size_t>(robots_))
      throw InvalidInput("message.epochs.holds", std::to_string(epochs->holds.size()) + " bits for " + std::to_string(robots_) + " robots");
  }
  take(message);
}

void Protocol::decide(Decision decision) {
  if (decided()) return;
  // A team worth nothing is no team: the assignment leaves its target uncovered and its robots
  // idle (assignment_from_teams), and so does the robot's own decision.
  if (!decision.idle() && decision.quality == 0.0) decision = Decision{};
  decision_ = std::move(decision);
  decided_round_ = round_;
}

Message Protocol::blank_message() const {
  Message message;
  message.sender = view_.robot;
  message.team_size = team_size_;
  return message;
}

}  // namespace detail

RobotView robot_view(const Instance& instance, int robot) {
  const int N = static_cast<int>(instance.robots.size());
  if (robot < 0 || robot >= N) throw InvalidInput("robot", std::to_string(robot) + " is not in [0, " + std::to_string(N) + ")");
  RobotView view{robot, N, instance.robots[static_cast<std::size_t>(robot)], instance.targets,
                 {instance.team_size, instance.dt, instance.metric, instance.sensor_noise, instance.sensing, instance.unicycle}};
  const auto actions = robot_actions(instance, robot);
  view.self.actions.assign(actions.begin(), actions.end());
  return view;
}

Instance step_of(const StepSettings& settings, std::vector<RobotSpec> robots, std::vector<Estimate> targets) {
  return {.team_size = settings.team_size,
          .dt = settings.dt,
          .metric = settings.metric,
          .actions = {},
          .sensor_noise = settings.sensor_noise,
          .robots = std::move(robots),
          .targets = std::move(targets),
          .sensing = settings.sensing,
          .unicycle = settings.unicycle};
}

int loss_wait(double drop_probability) {
  if (!(drop_probability > 0.0)) return 0;
  const double p = std::min(drop_probability, largest_planned_drop);
  return static_cast<int>(std::ceil(std::log(1e-6) / std::log(p)));
}

int default_max_rounds(int robots, int targets, int team_size, double drop_probability) {
  constexpr std::int64_t most = std::numeric_limits<int>::max();
  const std::int64_t phases = std::int64_t{covered_target_count(robots, targets, team_size)} + 2;
  const std::int64_t lossless_phase = 2 * std::max<std::int64_t>(robots, 0) + 4;  // ≥ 4
  std::int64_t rounds_per_phase = lossless_phase;
  if (drop_probability > 0.0) {
    // Each lossless round at most one of the auction's epochs (synchronizer.cpp), the dearest
    // loss any planner pays. loss_wait ≤ 270: no overflow below.
    if (lossless_phase > most / 1024) return static_cast<int>(most);
    rounds_per_phase = lossless_phase * (2 * std::int64_t{loss_wait(drop_probability)} + 1);
  }
  return phases > most / rounds_per_phase ? static_cast<int>(most) : static_cast<int>(phases * rounds_per_phase);
}

RobotPlanner::RobotPlanner(Algorithm algorithm, RobotView view, RobotPlannerSettings settings) {
  if (algorithm == Algorithm::gather) protocol_ = detail::make_gather(std::move(view), settings);
  else if (algorithm == Algorithm::distributed_greedy) protocol_ = detail::make_distributed_greedy(std::move(view), settings);
  else if (algorithm == Algorithm::auction) protocol_ = detail::make_auction(std::move(view), settings);
  else throw InvalidInput("algorithm", std::string(to_string(algorithm)) + " is not a decentralized algorithm");
}

RobotPlanner::RobotPlanner(RobotPlanner&&) noexcept = default;
RobotPlanner& RobotPlanner::operator=(RobotPlanner&&) noexcept = default;
RobotPlanner::~RobotPlanner() = default;

std::optional<Message> RobotPlanner::outbox() { return protocol_->outbox(); }
void RobotPlanner::receive(const Message& message) { protocol_->receive(message); }
bool RobotPlanner::decided() const { return protocol_->decided(); }
const Decision& RobotPlanner::decision() const { return protocol_->decision(); }
int RobotPlanner::decided_round() const { return protocol_->decided_round(); }
bool RobotPlanner::timed_out() const { return protocol_->timed_out(); }
std::int64_t RobotPlanner::evaluations() const { return protocol_->evaluations(); }
std::vector<int> RobotPlanner::known_covered() const { return protocol_->known_covered(); }
int RobotPlanner::robot() const { return protocol_->robot(); }

}  // namespace mrtt
