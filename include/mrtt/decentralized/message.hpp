#pragma once
/// What the robots' planners say to each other (DESIGN.md §6), as plain values, and the one
/// binary encoding every transport carries, so a byte count means the same to every reader.
///
/// Encoding: every index and count an unsigned LEB128 varint (7 bits a byte, low bits first, the
/// high bit set on every byte but the last; the shortest form, at most 2³¹ − 1), every number a
/// little-endian float64:
///
///     version (= 2), sender, phase, team_size,
///     heard_count, ⌈heard_count / 8⌉ bytes of bits (bit k of byte k / 8 is heard[k]; the
///       bits past heard_count are zero),
///     state_count, per state: robot, hops, float64 x, y, theta,
///       sensor (0 range, 1 bearing, 2 range_bearing), float64 max_range (may be +inf),
///       float64 fov, action_count,
///       per action: float64 v, omega,
///     bid_count, per bid: kind (0 target_best, 1 robot_best, 2 accept, 3 claim, 4 release),
///       key, target, hops, stamp, team_size robots, team_size actions, float64 quality.
///
/// Indices below 128 take one byte, below 16 384 two: a bid of a pair is about 20 bytes.
///
/// `decode` accepts exactly this and nothing else: it throws InvalidInput naming the first
/// field that is wrong (truncated, a varint too long or not in its shortest form, an unknown
/// kind, a number that is not finite — but max_range, which may be +inf —, bytes left over).
/// `encode` throws InvalidInput naming a negative index or a bid whose team is not team_size.

#include <cstdint>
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

struct Message {
  int sender = 0;
  int phase = 0;   ///< the protocol's phase this message belongs to
  int team_size = 1;
  std::vector<bool> heard{};  ///< per robot: whose contribution to this phase the sender holds
  std::vector<RobotState> states{};
  std::vector<Bid> bids{};
};

std::vector<std::uint8_t> encode(const Message& message);

/// Throws InvalidInput (where: `message`, `message.bids[3].kind`, ...) for anything but an encoding.
Message decode(std::span<const std::uint8_t> bytes);

}  // namespace mrtt
