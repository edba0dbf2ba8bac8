#include "mrtt/tracking/measurement_broadcast.hpp"

#include <string>

#include "mrtt/error.hpp"
#include "wire_format.hpp"

namespace mrtt {

namespace {

constexpr std::size_t fixed_bytes = 4 * 4 + 4 * 8;  // a measurement without its values
constexpr int largest_hops = 1 << 30;                // keeps a relay's hops + 1 from overflowing

auto field_of(std::size_t k, const char* field) {
  return [=] { return "broadcast.observations[" + std::to_string(k) + "]" + field; };
}

}  // namespace

std::int64_t broadcast_bytes(std::span<const SharedObservation> observations) {
  std::int64_t bytes = 2 * 4;  // sender, count
  for (const SharedObservation& shared : observations)
    bytes += static_cast<std::int64_t>(fixed_bytes + 8 * static_cast<std::size_t>(shared.observation.observation.value.size()));
  return bytes;
}

std::vector<std::uint8_t> encode(const MeasurementBroadcast& broadcast) {
  detail::Writer out;
  out.int32(broadcast.sender);
  out.int32(static_cast<std::int32_t>(broadcast.observations.size()));
  for (std::size_t k = 0; k < broadcast.observations.size(); ++k) {
    const SharedObservation& shared = broadcast.observations[k];
    const TargetObservation& o = shared.observation;
    if (o.observation.value.size() != measurement_size(o.observation.sensor))
      throw InvalidInput(field_of(k, ".value")(), std::to_string(o.observation.value.size()) + " values for a " +
                                                      std::string(to_string(o.observation.sensor)) + " sensor");
    out.int32(o.robot), out.int32(o.target), out.int32(shared.hops);
    out.int32(static_cast<std::int32_t>(o.observation.sensor));
    out.float64(o.stamp);
    out.float64(o.observation.pose.x), out.float64(o.observation.pose.y), out.float64(o.observation.pose.theta);
    for (Eigen::Index v = 0; v < o.observation.value.size(); ++v) out.float64(o.observation.value[v]);
  }
  return out.take();
}

MeasurementBroadcast decode_broadcast(std::span<const std::uint8_t> bytes) {
  detail::Reader in(bytes);
  MeasurementBroadcast broadcast;
  broadcast.sender = in.int32("broadcast.sender");
  if (broadcast.sender < 0) throw InvalidInput("broadcast.sender", "negative robot " + std::to_string(broadcast.sender));
  broadcast.observations.resize(static_cast<std::size_t>(in.count("broadcast.count", fixed_bytes + 8)));
  for (std::size_t k = 0; k < broadcast.observations.size(); ++k) {
    SharedObservation& shared = broadcast.observations[k];
    TargetObservation& o = shared.observation;
    for (auto [value, name] : {std::pair{&o.robot, ".robot"}, {&o.target, ".target"}, {&shared.hops, ".hops"}}) {
      *value = in.int32(field_of(k, name));
      if (*value < 0) throw InvalidInput(field_of(k, name)(), "negative " + std::to_string(*value));
    }
    if (shared.hops >= largest_hops)
      throw InvalidInput(field_of(k, ".hops")(), std::to_string(shared.hops) + " deliveries is not below " + std::to_string(largest_hops));
    const std::int32_t sensor = in.int32(field_of(k, ".sensor"));
    if (sensor < 0 || sensor > static_cast<std::int32_t>(SensorKind::range_bearing))
      throw InvalidInput(field_of(k, ".sensor")(), "unknown sensor " + std::to_string(sensor));
    o.observation.sensor = static_cast<SensorKind>(sensor);
    o.stamp = in.float64(field_of(k, ".stamp"));
    o.observation.pose.x = in.float64(field_of(k, ".pose.x"));
    o.observation.pose.y = in.float64(field_of(k, ".pose.y"));
    o.observation.pose.theta = in.float64(field_of(k, ".pose.theta"));
    o.observation.value.resize(measurement_size(o.observation.sensor));
    for (Eigen::Index v = 0; v < o.observation.value.size(); ++v) o.observation.value[v] = in.float64(field_of(k, ".value"));
  }
  if (in.remaining() != 0) throw InvalidInput("broadcast", std::to_string(in.remaining()) + " bytes past the end");
  return broadcast;
}

}  // namespace mrtt
