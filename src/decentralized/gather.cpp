// gather: flood every robot's state, then each robot runs the centralized greedy on the robots
// it holds and keeps its own part. Exact once a robot holds all N states (diameter + 1 rounds
// on a connected lossless graph); otherwise it decides on what it holds after `patience`
// rounds without news. On a lossy radio an undecided robot that lacks states says so every
// round (its heard bits), which makes its neighbours resend them, and it waits loss_wait more.

#include <algorithm>

#include "decentralized/local_step.hpp"
#include "decentralized/protocol.hpp"
#include "decentralized/state_flood.hpp"
#include "mrtt/assign/greedy.hpp"

namespace mrtt::detail {

namespace {

class Gather final : public Protocol {
 public:
  Gather(RobotView view, const RobotPlannerSettings& settings)
      : Protocol(std::move(view), settings), flood_(own_state(view_), robots_, settings_.hops, lossy()) {}

 private:
  std::optional<Message> next_message() override {
    if (!decided() && (flood_.complete() || round_ - 1 - flood_.last_news() >= wait_)) decide_on_holdings();
    Message message = blank_message();
    flood_.put(message, round_, true);
    const bool asks = lossy() && !decided() && !flood_.complete();
    if (message.states.empty() && !asks && round_ > 1) return std::nullopt;
    return message;
  }

  void take(const Message& message) override { flood_.take(message, true); }
  std::vector<int> known_covered() const override { return covered_; }

  void decide_on_holdings() {
    const LocalStep step = local_step(view_, flood_.states());
    if (static_cast<int>(step.fleet_index.size()) < team_size_) return decide({});
    const QualityTable table = build_quality_table(step.instance);
    evaluations_ += count_evaluations(step.instance, table);
    const int self = step.local_index(view_.robot);
    const std::vector<TeamAssignment> teams = greedy(table).teams;
    for (const TeamAssignment& team : teams)
      if (team.quality > 0.0) covered_.push_back(team.target);
    std::ranges::sort(covered_);
    for (const TeamAssignment& team : teams)
      if (std::ranges::find(team.robots, self) != team.robots.end()) return decide(fleet_decision(step, team));
    decide({});
  }

  StateFlood flood_;
  std::vector<int> covered_{};  ///< the targets of the greedy's teams worth something
};

}  // namespace

std::unique_ptr<Protocol> make_gather(RobotView view, const RobotPlannerSettings& settings) {
  return std::make_unique<Gather>(std::move(view), settings);
}

}  // namespace mrtt::detail
