// Decode arbitrary bytes as a planner message, and as a planning envelope around one
// (planning_envelope.hpp): either InvalidInput, or a message (an envelope) whose encoding is
// exactly the input (the encodings are canonical), which a robot's planner then either refuses
// with InvalidInput or takes and keeps planning with; past max_rounds it has decided, idle when
// the rounds ran out first.
#include <algorithm>
#include <optional>
#include <vector>

#include "fuzz_target.hpp"
#include "mrtt/decentralized/message.hpp"
#include "mrtt/decentralized/robot_planner.hpp"
#include "mrtt/error.hpp"
#include "mrtt/tracking/planning_envelope.hpp"

namespace {

/// Three robots, teams of two, two targets: every index a fuzzed message can name is small.
mrtt::Instance small_step() {
  mrtt::Instance step;
  step.team_size = 2;
  step.actions = mrtt::paper_actions();
  for (int i = 0; i < 3; ++i) step.robots.push_back({.pose = {1.0 * i, 2.0, 0.5 * i}});
  for (int j = 0; j < 2; ++j) step.targets.push_back({{3.0 * j, 1.0}, Eigen::Matrix2d::Identity()});
  return step;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using mrtt::fuzz::require;
  const std::vector<std::uint8_t> bytes(data, data + size);
  mrtt::Message message;
  try {
    const mrtt::PlanningEnvelope envelope = mrtt::decode_envelope(bytes);
    require(mrtt::encode(envelope) == bytes, "an envelope decoded then encoded does not give the bytes back");
    require(envelope.phase == 1 || envelope.phase == 2, "an envelope of phase other than 1 or 2");
    message = envelope.message;
  } catch (const mrtt::InvalidInput&) {
    try {
      message = mrtt::decode(bytes);
    } catch (const mrtt::InvalidInput&) {
      return 0;
    }
    require(mrtt::encode(message) == bytes, "decode then encode does not give the bytes back");
  }
  static const mrtt::Instance step = small_step();
  // 1 to 12 rounds, so that the rounds often run out before the robot decides (issue 30); a lossy
  // radio's planner repairs and relays (issue 32), and with the default max_rounds the auction
  // runs in epochs (a version-2 message's epoch report).
  const int short_rounds = 1 + static_cast<int>(size % 12);
  struct Radio {
    double drop;
    std::optional<int> max_rounds;
  };
  for (const mrtt::Algorithm algorithm :
       {mrtt::Algorithm::gather, mrtt::Algorithm::distributed_greedy, mrtt::Algorithm::auction})
    for (const Radio radio : {Radio{0.0, short_rounds}, Radio{0.5, short_rounds}, Radio{0.5, std::nullopt}}) {
      if (!radio.max_rounds && algorithm != mrtt::Algorithm::auction) continue;
      const int max_rounds = radio.max_rounds.value_or(mrtt::default_max_rounds(3, 2, 2, radio.drop));
      mrtt::RobotPlanner planner(algorithm, mrtt::robot_view(step, 1),
                                 {.max_rounds = radio.max_rounds, .drop_probability = radio.drop});
      bool refused = false;
      for (int round = 0; round < max_rounds; ++round) {
        (void)planner.outbox();
        if (refused) continue;
        try {
          planner.receive(message);
        } catch (const mrtt::InvalidInput&) {
          refused = true;
        }
      }
      require(!planner.outbox(), "a broadcast after max_rounds");
      require(planner.decided(), "undecided after max_rounds");
      if (planner.timed_out())
        require(planner.decision().idle() && planner.decided_round() == max_rounds, "a timed-out robot not idle at max_rounds");
      if (planner.decision().idle()) continue;
      const mrtt::Decision& decision = planner.decision();
      const auto self = std::find(decision.team.begin(), decision.team.end(), 1);
      require(self != decision.team.end(), "a decision on a team without the robot");
      require(std::is_sorted(decision.team.begin(), decision.team.end()), "a team not in increasing order");
      require(decision.target >= 0 && decision.target < static_cast<int>(step.targets.size()), "a target out of range");
      const int own_action = decision.actions[static_cast<std::size_t>(self - decision.team.begin())];
      require(own_action >= 0 && own_action < static_cast<int>(mrtt::robot_actions(step, 1).size()),
              "an action the robot does not have");
    }
  return 0;
}
