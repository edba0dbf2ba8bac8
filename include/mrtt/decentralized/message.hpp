#pragma once
/// What the robots' planners say to each other (DESIGN.md §6), as plain values, and the one
/// binary encoding every transport carries, so a byte count means the same to every reader.
///
/// Encoding, little-endian, int32 for every index and count, float64 for every number:
///
///     int32 version (1 + 1 with an epoch report + 2 when some state's p_D is below 1: 1 to 4),
///       int32 sender, int32 phase, int32 team_size,
///     int32 heard_count, ⌈heard_count / 8⌉ bytes of bits (bit k of byte k / 8 is heard[k]; the
///       bits past heard_count are zero),
///     int32 state_count, per state: int32 robot, int32 hops, float64 x, y, theta,
///       int32 sensor (0 range, 1 bearing, 2 range_bearing), float64 max_range (may be +inf),
///       float64 fov, in versions 3 and 4 float64 detection_probability, float64 p_edge (0: none),
///       int32 action_count,
///       per action: float64 v, omega,
///     int32 bid_count, per bid: int32 kind (0 target_best, 1 robot_best, 2 accept, 3 claim,
///       4 release, 5 taken),
///       int32 key, int32 target, int32 hops, int32 stamp, team_size × int32 robots,
///       team_size × int32 actions, float64 quality,
///     and, in versions 2 and 4 only (a message of the lossy radio's auction, which runs its lossless
///     protocol in epochs: `epochs` below), int32 epoch, int32 content, int32 silent (0 or 1),
///       int32 holds_count, ⌈holds_count / 8⌉ bytes of bits (as heard's).
///
/// `decode` accepts exactly this and nothing else: it throws InvalidInput naming the first
/// field that is wrong (truncated, a negative count, an unknown kind, a number that is not
/// finite — but max_range, which may be +inf —, bytes left over).

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mrtt/model/robot.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt {

/// One robot's part of the instance (pose before the step's actions, sensor and its sensing
/// region, action set), as flooded by the planners that need other robots' states. `hops`:
/// deliveries it has travelled.
struct RobotState {
  int robot = 0;
  int hops = 0;
  Pose pose{};
  SensorKind sensor = SensorKind::range_bearing;
  SensingRegion region{};
  std::vector<Action> actions{};
};

enum class BidKind : std::int32_t {
  target_best,  ///< the best (team, target) known for target `key`
  robot_best,   ///< the best (team, target) known with robot `key` in the team
  accept,       ///< robot `key` accepts this team and target
  claim,        ///< the auction: robot `key`'s newest word, a claim of this team and target
  release,      ///< the auction: robot `key`'s newest word, the release of its last claim
  taken,        ///< distributed-greedy on a lossy radio: phase `stamp` took this pair, for target `key`
};

/// A (team, target) with the team's best joint action and its quality w, and what it says.
struct Bid {
  BidKind kind = BidKind::target_best;
  int key = 0;     ///< a target or a robot, by kind
  int target = 0;
  int hops = 0;    ///< deliveries since the robot that computed it
  int stamp = 0;   ///< the auction: the owner's sequence number of this word; distributed-greedy's accept: its phase
  std::vector<int> team{};     ///< increasing robot indices, team_size of them
  std::vector<int> actions{};  ///< each member's action index
  double quality = 0.0;
};

/// The lossy radio's auction runs its lossless protocol in epochs, one lossless round each
/// (docs/decentralized.md "Losses"); what a message says of them. The message's other fields are
/// then the sender's lossless message of epoch `content`.
struct EpochReport {
  int epoch = 1;     ///< the sender's epoch (≥ 1)
  int content = 0;   ///< the epoch whose lossless message this one carries, `epoch` or the one before; 0: none
  bool silent = false;  ///< the sender's lossless protocol sent nothing in epoch `content`
  std::vector<bool> holds{};  ///< per robot: the sender holds that robot's message of epoch `epoch`
};

struct Message {
  int sender = 0;
  int phase = 0;   ///< the protocol's phase this message belongs to
  int team_size = 1;
  std::vector<bool> heard{};  ///< per robot: whose contribution to this phase the sender holds
  std::vector<RobotState> states{};
  std::vector<Bid> bids{};
  std::optional<EpochReport> epochs{};  ///< none: a lossless protocol's message (encoding version 1)
};

std::vector<std::uint8_t> encode(const Message& message);

/// Throws InvalidInput (where: `message`, `message.bids[3].kind`, ...) for anything but an encoding.
Message decode(std::span<const std::uint8_t> bytes);

}  // namespace mrtt
