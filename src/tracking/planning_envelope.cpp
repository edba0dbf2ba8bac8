#include "mrtt/tracking/planning_envelope.hpp"

#include <string>

#include "mrtt/error.hpp"
#include "wire_format.hpp"

namespace mrtt {

namespace {

void check_phase(int phase) {
  if (phase != 1 && phase != 2) throw InvalidInput("envelope.phase", std::to_string(phase) + " is not 1 or 2");
}

}  // namespace

std::uint64_t track_digest(std::span<const Track> tracks) {
  detail::Writer bytes;
  bytes.int32(static_cast<std::int32_t>(tracks.size()));
  for (const Track& track : tracks) {
    for (const int value : {track.id, static_cast<int>(track.status), track.hits, track.misses, track.age}) bytes.int32(value);
    const Estimate& e = track.estimate;
    for (const double value : {e.mean.x(), e.mean.y(), e.covariance(0, 0), e.covariance(0, 1), e.covariance(1, 0), e.covariance(1, 1)})
      bytes.float64(value);
  }
  std::uint64_t hash = 14695981039346656037ull;
  for (const std::uint8_t byte : bytes.take()) hash = (hash ^ byte) * 1099511628211ull;
  return hash;
}

std::vector<std::uint8_t> encode(const PlanningEnvelope& envelope) {
  check_phase(envelope.phase);
  detail::Writer out;
  out.uint64(envelope.digest);
  out.int32(envelope.phase);
  std::vector<std::uint8_t> bytes = out.take();
  const std::vector<std::uint8_t> message = encode(envelope.message);
  bytes.insert(bytes.end(), message.begin(), message.end());
  return bytes;
}

PlanningEnvelope decode_envelope(std::span<const std::uint8_t> bytes) {
  detail::Reader in(bytes);
  PlanningEnvelope envelope;
  envelope.digest = in.uint64("envelope.digest");
  envelope.phase = in.int32("envelope.phase");
  check_phase(envelope.phase);
  envelope.message = decode(bytes.subspan(bytes.size() - in.remaining()));
  return envelope;
}

}  // namespace mrtt
