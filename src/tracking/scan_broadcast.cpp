#include "mrtt/tracking/scan_broadcast.hpp"

#include <cmath>
#include <string>

#include "mrtt/error.hpp"
#include "mrtt/problem/instance.hpp"
#include "wire_format.hpp"

namespace mrtt {

namespace {

constexpr std::size_t fixed_bytes = 6 * 4 + 7 * 8;  // a scan without its edge and detections
constexpr int largest_hops = 1 << 30;               // keeps a relay's hops + 1 from overflowing
constexpr int no_aim = -2;                          // aimed_track's encoding of none

auto field_of(std::size_t k, const char* field) {
  return [=] { return "broadcast.scans[" + std::to_string(k) + "]" + field; };
}

}  // namespace

std::int64_t broadcast_bytes(std::span<const SharedScan> scans) {
  std::int64_t bytes = 2 * 4;  // sender, count
  for (const SharedScan& shared : scans) {
    const Scan& scan = shared.scan;
    bytes += static_cast<std::int64_t>(fixed_bytes + (std::isnan(scan.region.detection.edge_probability) ? 0 : 8) +
                                       8 * static_cast<std::size_t>(measurement_size(scan.sensor)) * scan.detections.size());
  }
  return bytes;
}

std::vector<std::uint8_t> encode(const ScanBroadcast& broadcast) {
  detail::Writer out;
  out.int32(broadcast.sender);
  out.int32(static_cast<std::int32_t>(broadcast.scans.size()));
  for (std::size_t k = 0; k < broadcast.scans.size(); ++k) {
    const SharedScan& shared = broadcast.scans[k];
    const Scan& scan = shared.scan;
    const int size = measurement_size(scan.sensor);
    for (std::size_t n = 0; n < scan.detections.size(); ++n)
      if (scan.detections[n].size() != size)
        throw InvalidInput(field_of(k, ".detections[")() + std::to_string(n) + "]",
                           std::to_string(scan.detections[n].size()) + " values for a " + std::string(to_string(scan.sensor)) +
                               " sensor");
    if (scan.aimed_track && *scan.aimed_track < -1)
      throw InvalidInput(field_of(k, ".aimed_track")(), "a track id below -1: " + std::to_string(*scan.aimed_track));
    const DetectionModel& detection = scan.region.detection;
    const bool edge = !std::isnan(detection.edge_probability);
    out.int32(scan.robot), out.int32(shared.hops), out.int32(static_cast<std::int32_t>(scan.sensor));
    out.int32(scan.aimed_track.value_or(no_aim)), out.int32(edge ? 1 : 0);
    out.int32(static_cast<std::int32_t>(scan.detections.size()));
    out.float64(shared.stamp);
    out.float64(scan.pose.x), out.float64(scan.pose.y), out.float64(scan.pose.theta);
    out.float64(scan.region.max_range), out.float64(scan.region.fov), out.float64(detection.probability);
    if (edge) out.float64(detection.edge_probability);
    for (const Detection& z : scan.detections)
      for (Eigen::Index v = 0; v < z.size(); ++v) out.float64(z[v]);
  }
  return out.take();
}

ScanBroadcast decode_scan_broadcast(std::span<const std::uint8_t> bytes) {
  detail::Reader in(bytes);
  ScanBroadcast broadcast;
  broadcast.sender = in.int32("broadcast.sender");
  if (broadcast.sender < 0) throw InvalidInput("broadcast.sender", "negative robot " + std::to_string(broadcast.sender));
  broadcast.scans.resize(static_cast<std::size_t>(in.count("broadcast.count", fixed_bytes)));
  for (std::size_t k = 0; k < broadcast.scans.size(); ++k) {
    SharedScan& shared = broadcast.scans[k];
    Scan& scan = shared.scan;
    for (auto [value, name] : {std::pair{&scan.robot, ".robot"}, {&shared.hops, ".hops"}}) {
      *value = in.int32(field_of(k, name));
      if (*value < 0) throw InvalidInput(field_of(k, name)(), "negative " + std::to_string(*value));
    }
    if (shared.hops >= largest_hops)
      throw InvalidInput(field_of(k, ".hops")(), std::to_string(shared.hops) + " deliveries is not below " + std::to_string(largest_hops));
    const std::int32_t sensor = in.int32(field_of(k, ".sensor"));
    if (sensor < 0 || sensor > static_cast<std::int32_t>(SensorKind::range_bearing))
      throw InvalidInput(field_of(k, ".sensor")(), "unknown sensor " + std::to_string(sensor));
    scan.sensor = static_cast<SensorKind>(sensor);
    const std::int32_t aimed = in.int32(field_of(k, ".aimed_track"));
    if (aimed < no_aim) throw InvalidInput(field_of(k, ".aimed_track")(), "unknown aim " + std::to_string(aimed));
    if (aimed != no_aim) scan.aimed_track = aimed;
    const std::int32_t edge = in.int32(field_of(k, ".has_edge"));
    if (edge != 0 && edge != 1) throw InvalidInput(field_of(k, ".has_edge")(), "a flag of " + std::to_string(edge) + ", not 0 or 1");
    const int size = measurement_size(scan.sensor);
    scan.detections.resize(static_cast<std::size_t>(in.count(field_of(k, ".detections"), 8 * static_cast<std::size_t>(size))));
    shared.stamp = in.float64(field_of(k, ".stamp"));
    scan.pose.x = in.float64(field_of(k, ".pose.x"));
    scan.pose.y = in.float64(field_of(k, ".pose.y"));
    scan.pose.theta = in.float64(field_of(k, ".pose.theta"));
    scan.region.max_range = in.float64(field_of(k, ".max_range"), true);
    scan.region.fov = in.float64(field_of(k, ".fov"));
    scan.region.detection.probability = in.float64(field_of(k, ".detection_probability"));
    if (edge) scan.region.detection.edge_probability = in.float64(field_of(k, ".p_edge"));
    validate_sensing(scan.region, field_of(k, "")());
    for (std::size_t n = 0; n < scan.detections.size(); ++n) {
      Detection& z = scan.detections[n];
      z.resize(size);
      for (Eigen::Index v = 0; v < size; ++v) z[v] = in.float64([&] { return field_of(k, ".detections[")() + std::to_string(n) + "]"; });
    }
  }
  if (in.remaining() != 0) throw InvalidInput("broadcast", std::to_string(in.remaining()) + " bytes past the end");
  return broadcast;
}

}  // namespace mrtt
