#pragma once
/// What a robot broadcasts in a round of the closed loop's measurement exchange (DESIGN.md §6
/// "Closed loop"), and its one binary encoding, in the conventions of the planners' messages
/// (message.hpp: little-endian, int32 indices and counts, float64 numbers):
///
///     int32 sender, int32 count, per measurement: int32 robot, target, hops,
///       sensor (0 range, 1 bearing, 2 range_bearing), float64 stamp, x, y, theta,
///       then its values: range, bearing or both (float64).
///
/// `decode_broadcast` accepts exactly this and nothing else: it throws InvalidInput naming the
/// first field that is wrong (truncated, a negative count or index, hops of 2³⁰ or more, an
/// unknown sensor, a number that is not finite, bytes left over).

#include <cstdint>
#include <span>
#include <vector>

#include "mrtt/tracking/target_bank.hpp"

namespace mrtt {

/// A measurement as the robots pass it on: the observation (the robot that took it, its pose and
/// sensor, the value) and the deliveries it has travelled since.
struct SharedObservation {
  TargetObservation observation{};
  int hops = 0;
};

struct MeasurementBroadcast {
  int sender = 0;
  std::vector<SharedObservation> observations{};
};

/// Bytes of the encoding of a broadcast of `observations`.
std::int64_t broadcast_bytes(std::span<const SharedObservation> observations);

/// Throws InvalidInput for a value whose size does not match its sensor.
std::vector<std::uint8_t> encode(const MeasurementBroadcast& broadcast);

/// Throws InvalidInput (where: `broadcast`, `broadcast.observations[2].sensor`, ...) for anything
/// but an encoding.
MeasurementBroadcast decode_broadcast(std::span<const std::uint8_t> bytes);

}  // namespace mrtt
