#pragma once
/// What a robot broadcasts in a round of the closed loop's exchange when it tracks unlabelled
/// detections (DESIGN.md §6 "Closed loop", §9): its own scan and the scans relayed to it, with one
/// binary encoding beside the measurement broadcast's (measurement_broadcast.hpp; little-endian,
/// int32 indices and counts, float64 numbers):
///
///     int32 sender, int32 count, per scan: int32 robot, hops,
///       sensor (0 range, 1 bearing, 2 range_bearing), aimed_track (-2: none, -1: at no track,
///       else the track's id), has_edge (0 or 1), detections; float64 stamp, x, y, theta,
///       max_range (+inf: unlimited), fov, detection_probability, then p_edge if has_edge,
///       then every detection's values: range, bearing or both (float64).
///
/// `decode_scan_broadcast` accepts exactly this and nothing else: it throws InvalidInput naming
/// the first field that is wrong (truncated, a negative count or index, hops of 2³⁰ or more, an
/// unknown sensor or aim, a flag other than 0 or 1, a number that is not finite, a sensing region
/// out of range, bytes left over).

#include <cstdint>
#include <span>
#include <vector>

#include "mrtt/tracking/scan.hpp"

namespace mrtt {

/// A scan as the robots pass it on: taken at `stamp`, and the deliveries it has travelled since.
struct SharedScan {
  Scan scan{};
  double stamp = 0.0;
  int hops = 0;
};

struct ScanBroadcast {
  int sender = 0;
  std::vector<SharedScan> scans{};
};

/// Bytes of the encoding of a broadcast of `scans`.
std::int64_t broadcast_bytes(std::span<const SharedScan> scans);

/// Throws InvalidInput (where: `broadcast.scans[1].detections[0]`, ...) for a detection whose
/// size does not match its sensor, or an aimed track below -1.
std::vector<std::uint8_t> encode(const ScanBroadcast& broadcast);

/// Throws InvalidInput (where: `broadcast`, `broadcast.scans[2].sensor`, ...) for anything but an
/// encoding.
ScanBroadcast decode_scan_broadcast(std::span<const std::uint8_t> bytes);

}  // namespace mrtt
