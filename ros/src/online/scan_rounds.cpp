#include "scan_rounds.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "mrtt/error.hpp"
#include "mrtt/sim/world.hpp"
#include "priors.hpp"

namespace mrtt::online {

int second_phase_round(const RoundTiming& timing) {
  const int planning = static_cast<int>(std::floor(timing.step_deadline / timing.round_period)) - timing.exchange_rounds;
  return std::max(2, planning / 2 + 1);
}

ScanRounds::ScanRounds(Scenario scenario, int robot, RobotAgentSettings settings, RoundTiming timing, Sink& sink)
    : PacedRounds(robot, static_cast<int>(scenario.fleet.robots.size()), scenario.dt, timing, sink),
      scenario_(std::move(scenario)), fleet_(planning_instance(scenario_)), settings_(settings),
      second_phase_round_(second_phase_round(timing)) {
  validate(scenario_);
  if (!tracks_detections(scenario_))
    throw InvalidInput("tracker.association", "known: the robot tracks labelled measurements (RobotRounds), not scans");
}

void ScanRounds::set_priors(std::vector<Estimate> priors) {
  validate_priors(priors, scenario_.world.targets.size());
  priors_ = std::move(priors);
}

void ScanRounds::scanned(double stamp, Scan own, double now) {
  if (own.robot != robot_)
    throw InvalidInput("scan.robot", std::to_string(own.robot) + " is not this robot (" + std::to_string(robot_) + ")");
  if (!std::isfinite(stamp)) throw InvalidInput("scan.stamp", "not finite");
  validate_scans({own});
  if (!has_priors()) return;
  if (!next_step(stamp, own.pose, now)) {
    ++late_scans_;
    return;
  }
  if (!agent_) {  // the tracks' clock starts with the first step this robot sees
    Tracker tracker(association_settings(scenario_), known_tracks(scenario_, priors_), stamp);
    priors_.clear();
    agent_.emplace(fleet_, robot_, std::move(tracker), settings_);
  }
  agent_->begin_exchange(stamp, own);
  planning_rounds_ = 0;
  start_rounds(now);
}

std::vector<Scan> ScanRounds::held_scans() const {
  std::vector<Scan> scans;
  if (agent_)
    for (const SharedScan& shared : agent_->held()) scans.push_back(shared.scan);
  return scans;
}

std::optional<std::vector<std::uint8_t>> ScanRounds::outbox(RadioTraffic traffic) {
  return traffic == RadioTraffic::measurements ? agent_->exchange_outbox() : agent_->planning_outbox();
}

bool ScanRounds::receive(const RadioPacket& packet) {
  if (packet.round.traffic == RadioTraffic::planning) return agent_->receive_planning(packet.data);
  agent_->receive_exchange(packet.data);
  return true;
}

// The tracker's step on the scans held; refused (over a limit), the tracks stay the last step's
// and its scans count as unfused.
void ScanRounds::start_planning() {
  try {
    agent_->track();
  } catch (const Error&) {
    diagnostics_.unfused += static_cast<int>(agent_->held().size());
  }
  agent_->begin_planning(pose(), stamp() + scenario_.dt);
}

void ScanRounds::before_planning_round(int round) {
  planning_rounds_ = round;
  if (round == second_phase_round_) (void)agent_->begin_second_phase();
}

}  // namespace mrtt::online
