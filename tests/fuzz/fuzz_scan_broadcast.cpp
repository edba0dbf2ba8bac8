// Decode arbitrary bytes as a scan broadcast: either InvalidInput, or a broadcast whose encoding
// is exactly the input (the encoding is canonical), which a robot's tracker of detections then
// either refuses with InvalidInput (a scan of another step, a scan its tracker refuses) or
// tracks, keeping every track finite when the numbers are of plausible magnitudes.
#include <cmath>
#include <vector>

#include "fuzz_target.hpp"
#include "mrtt/error.hpp"
#include "mrtt/tracking/robot_scan_tracker.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using mrtt::fuzz::require;
  const std::vector<std::uint8_t> bytes(data, data + size);
  mrtt::ScanBroadcast broadcast;
  try {
    broadcast = mrtt::decode_scan_broadcast(bytes);
  } catch (const mrtt::InvalidInput&) {
    return 0;
  }
  require(mrtt::encode(broadcast) == bytes, "decode then encode does not give the bytes back");
  std::size_t detections = 0;
  bool plausible = broadcast.scans.size() <= 8;
  const auto within = [](double v) { return std::abs(v) <= 1e6; };
  for (const mrtt::SharedScan& shared : broadcast.scans) {
    const mrtt::Scan& scan = shared.scan;
    detections += scan.detections.size();
    plausible = plausible && within(scan.pose.x) && within(scan.pose.y) && within(scan.pose.theta) &&
                (std::isinf(scan.region.max_range) || within(scan.region.max_range));
    for (const mrtt::Detection& z : scan.detections) plausible = plausible && within(z.cwiseAbs().maxCoeff());
  }
  if (!plausible || detections > 24) return 0;
  for (const mrtt::Association association : {mrtt::Association::gnn, mrtt::Association::jpda}) {
    mrtt::AssociationSettings settings;
    settings.association = association;
    settings.detection.probability = 0.9;
    settings.clutter_rate = 1.0;
    const double stamp = broadcast.scans.empty() ? 1.0 : broadcast.scans.front().stamp;
    mrtt::RobotScanTracker tracker(0, mrtt::Tracker(settings, {}, std::min(stamp, 0.0)), 2);
    tracker.begin_exchange(stamp, mrtt::Scan{.robot = 0});
    try {
      tracker.receive(broadcast.scans);
      for (const mrtt::SharedScan& held : tracker.outbox()) require(held.hops <= 2, "a scan relayed past the hop limit");
      tracker.step();
    } catch (const mrtt::InvalidInput&) {
      continue;
    }
    for (const mrtt::Track& t : tracker.tracker().tracks())
      require(t.estimate.mean.allFinite() && t.estimate.covariance.allFinite(), "a track is not finite");
  }
  return 0;
}
