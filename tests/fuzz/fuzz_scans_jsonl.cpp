// The scans.jsonl reader and the tracker behind it: any input is scans that round-trip, or
// InvalidInput; small ones of plausible magnitudes (every pose, range and detection within 10⁶)
// are tracked (GNN and JPDA), which must end and keep every track finite. (At 10²⁰⁰ m, r²·σ²
// overflows: such input is read but not held to finite tracks.)
#include <cmath>
#include <string_view>

#include "fuzz_target.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/scan_json.hpp"

namespace {

/// Runs the scans through a default tracker with `association`; a refusal must be InvalidInput.
void track(const std::vector<mrtt::ScanStep>& steps, mrtt::Association association) {
  mrtt::AssociationSettings settings;
  settings.association = association;
  settings.detection.probability = 0.9;
  settings.clutter_rate = 1.0;
  mrtt::Tracker tracker(settings, {}, steps.front().stamp);
  for (const mrtt::ScanStep& step : steps) {
    tracker.step(step.stamp, step.scans);
    for (const mrtt::Track& t : tracker.tracks())
      mrtt::fuzz::require(t.estimate.mean.allFinite() && t.estimate.covariance.allFinite(), "a track is not finite");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<mrtt::ScanStep> steps = mrtt::parse_scans_jsonl(text, "fuzz.jsonl");
    const std::string written = mrtt::scans_to_jsonl(steps);
    mrtt::fuzz::require(mrtt::scans_to_jsonl(mrtt::parse_scans_jsonl(written, "again.jsonl")) == written,
                        "scans.jsonl does not round-trip");
    std::size_t detections = 0;
    bool plausible = true;
    const auto within = [](double v) { return std::abs(v) <= 1e6; };
    for (const mrtt::ScanStep& step : steps)
      for (const mrtt::Scan& scan : step.scans) {
        detections += scan.detections.size();
        plausible = plausible && within(scan.pose.x) && within(scan.pose.y) && within(scan.pose.theta) && within(step.stamp) &&
                    (std::isinf(scan.region.max_range) || within(scan.region.max_range));
        for (const mrtt::Detection& z : scan.detections) plausible = plausible && within(z.cwiseAbs().maxCoeff());
      }
    if (plausible && !steps.empty() && steps.size() <= 6 && detections <= 24)
      for (const mrtt::Association association : {mrtt::Association::gnn, mrtt::Association::jpda}) track(steps, association);
  } catch (const mrtt::InvalidInput&) {
  }
  return 0;
}
