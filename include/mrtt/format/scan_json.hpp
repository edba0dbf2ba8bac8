#pragma once
/// Recorded detections for the tracker (`scans.jsonl`, docs/formats.md) and the tracker's
/// settings file (`tracker.json`): what `mrtt track` and `mrtt.Tracker` read.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "mrtt/format/input_limits.hpp"
#include "mrtt/tracking/tracker.hpp"

namespace mrtt {

/// The scans of one tracker step: every line of a scans.jsonl with this stamp, in file order.
struct ScanStep {
  double stamp = 0.0;
  std::vector<Scan> scans;
};

/// One line of a scans.jsonl: a robot's scan and its stamp.
struct StampedScan {
  double stamp = 0.0;
  Scan scan;
};

/// The scans of a scans.jsonl text, one JSON object a line, consecutive lines of one stamp
/// forming one step; blank lines are skipped. InvalidInput names `source:line` and the field
/// (`scans.jsonl:7: detections[1]`): invalid JSON, an unknown or missing key, a value that is not
/// finite, a detection of the wrong size for its sensor, a sensing region out of range, a stamp
/// before the previous line's. LimitExceeded (Limit::input_bytes) above limits.max_file_bytes.
std::vector<ScanStep> parse_scans_jsonl(std::string_view text, const std::string& source, const InputLimits& limits = {});

/// parse_scans_jsonl of a file, read with its size limit (IoError when it cannot be read).
std::vector<ScanStep> read_scans_file(const std::filesystem::path& path, const InputLimits& limits = {});

/// One line's object as JSON text (without the line's number in errors): the Python bindings'
/// way in, so that they check a scan as the file reader does.
StampedScan parse_scan_json(std::string_view json, const std::string& source);

/// The scans.jsonl text of `steps`, one line per scan; parse_scans_jsonl reads it back exactly.
std::string scans_to_jsonl(const std::vector<ScanStep>& steps);

/// What a tracker is built from: its settings and the targets known before the first scan.
struct TrackerSetup {
  AssociationSettings settings{};
  std::vector<KnownTarget> known;
  double start_time = 0.0;
};

/// A tracker settings object (JSON, docs/formats.md): every field optional, defaults those of
/// AssociationSettings. InvalidInput names `source` and the field (`tracker.json: confirm`).
TrackerSetup parse_tracker_json(std::string_view text, const std::string& source, const InputLimits& limits = {});

/// parse_tracker_json of a file, read with its size limit.
TrackerSetup read_tracker_file(const std::filesystem::path& path, const InputLimits& limits = {});

}  // namespace mrtt
