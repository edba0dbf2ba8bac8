#pragma once
/// What a robot tracking unlabelled detections wraps around each planner message of the
/// decentralized loop (DESIGN.md §6, §9): the digest of the track list it plans on and the phase
/// of the confirmed-first step (1: the confirmed tracks, 2: the tentative ones). A planner
/// message names a target by its index in the sender's confirmed or tentative tracks, so only a
/// robot holding the same tracks, in the same phase, can read it: any other ignores it. The
/// digest is that robot's whole knowledge of who shares its belief. Little-endian:
///
///     uint64 digest, int32 phase (1 or 2), then the planner Message's encoding (message.hpp).
///
/// `decode_envelope` accepts exactly this and nothing else: InvalidInput naming `envelope.digest`
/// or `envelope.phase` (truncated, a phase other than 1 or 2), or the message's first wrong field
/// (`message.sender`, ...).

#include <cstdint>
#include <span>
#include <vector>

#include "mrtt/decentralized/message.hpp"
#include "mrtt/tracking/track.hpp"

namespace mrtt {

/// 64-bit FNV-1a (offset basis 14695981039346656037, prime 1099511628211) over the little-endian
/// bytes of: int32 the number of tracks, then per track in order int32 id, status (0 tentative,
/// 1 confirmed, 2 deleted), hits, misses, age, and the float64 bits of mean x, y and covariance
/// (0,0), (0,1), (1,0), (1,1). Two track lists equal in all of these, bit for bit, have the same
/// digest; two that differ have different ones but with probability about 2⁻⁶⁴. A track's age
/// grows every step, so a message planned on another step's tracks carries another digest.
std::uint64_t track_digest(std::span<const Track> tracks);

struct PlanningEnvelope {
  std::uint64_t digest = 0;
  int phase = 1;  ///< 1: over the confirmed tracks; 2: over the tentative ones
  Message message{};
};

/// Throws InvalidInput (`envelope.phase`) for a phase other than 1 or 2.
std::vector<std::uint8_t> encode(const PlanningEnvelope& envelope);

/// Throws InvalidInput (where: `envelope.digest`, `envelope.phase`, `message...`) for anything
/// but an encoding.
PlanningEnvelope decode_envelope(std::span<const std::uint8_t> bytes);

}  // namespace mrtt
