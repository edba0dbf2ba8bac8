#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "number_flags.hpp"
#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/format/output_file.hpp"
#include "mrtt/format/scan_json.hpp"
#include "mrtt/report/tracks_csv.hpp"

namespace mrtt::cli {

namespace {

struct TrackArguments {
  std::string scans;
  std::string tracker;
  std::string association;
  std::optional<double> detection_probability, clutter_rate;
  std::string out;
  std::string max_input_size;
  bool force = false;
};

/// The tracker file's setup (or the defaults) with the flags' overrides applied; a refused
/// override is named by its flag.
TrackerSetup tracker_setup(const TrackArguments& args, const InputLimits& limits) {
  TrackerSetup setup = args.tracker.empty() ? TrackerSetup{} : read_tracker_file(args.tracker, limits);
  AssociationSettings& settings = setup.settings;
  if (!args.association.empty()) {
    const auto association = parse_association(args.association);
    if (!association) throw InvalidInput("--association", "unknown association \"" + args.association + "\" (expected gnn or jpda)");
    settings.association = *association;
  }
  if (args.detection_probability) settings.detection.probability = *args.detection_probability;
  if (args.clutter_rate) settings.clutter_rate = *args.clutter_rate;
  try {
    validate(settings);
  } catch (const InvalidInput& e) {
    if (e.where() == "detection_probability" && args.detection_probability) throw InvalidInput("--detection-probability", e.problem());
    if (e.where() == "clutter_rate" && args.clutter_rate) throw InvalidInput("--clutter-rate", e.problem());
    throw;
  }
  return setup;
}

/// read_scans_file, naming an instance file given by mistake as one.
std::vector<ScanStep> read_scans(const std::string& path, const InputLimits& limits) {
  try {
    return read_scans_file(path, limits);
  } catch (const InvalidInput&) {
    if (reads_as(path, [&](const std::string& p) { return read_instance_file(p, limits); }))
      throw InvalidInput(path, "an instance (one planning step), not scans; assign it with `mrtt solve " + path + "`");
    throw;
  }
}

int run_track(const TrackArguments& args) {
  const InputLimits limits = input_limits(args.max_input_size);
  const TrackerSetup setup = tracker_setup(args, limits);
  const std::vector<ScanStep> steps = read_scans(args.scans, limits);
  const std::filesystem::path out =
      args.out.empty() ? std::filesystem::path("out/track") / std::filesystem::path(args.scans).stem() : std::filesystem::path(args.out);

  Tracker tracker(setup.settings, setup.known, setup.start_time);
  std::string csv = tracks_csv_header();
  int detections = 0, scans = 0;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const TrackerStepReport report = [&] {
      try {
        return tracker.step(steps[k].stamp, steps[k].scans);
      } catch (const InvalidInput& e) {  // a stamp before the known targets' start_time
        throw InvalidInput(args.scans + ": step " + std::to_string(k) + ": " + e.where(), e.problem());
      }
    }();
    std::vector<Track> rows = tracker.tracks();
    rows.insert(rows.end(), report.deleted.begin(), report.deleted.end());
    std::sort(rows.begin(), rows.end(), [](const Track& a, const Track& b) { return a.id < b.id; });
    append_tracks_csv(csv, static_cast<int>(k), steps[k].stamp, rows);
    detections += report.detections;
    scans += static_cast<int>(steps[k].scans.size());
  }
  prepare_output_directory(out, {"tracks.csv"}, args.force);
  write_output_file(out / "tracks.csv", csv, args.force);

  const auto confirmed = std::count_if(tracker.tracks().begin(), tracker.tracks().end(),
                                       [](const Track& t) { return t.status == TrackStatus::confirmed; });
  std::cout << args.scans << ": " << scans << " scans in " << steps.size() << " steps, " << detections
            << " detections, " << to_string(setup.settings.association) << "\n"
            << "at the last step: " << confirmed << " confirmed and " << tracker.tracks().size() - confirmed
            << " tentative tracks\n"
            << "outputs in " << out.string() << ": tracks.csv\n";
  return exit_ok;
}

}  // namespace

Subcommand add_track_command(CLI::App& app) {
  auto args = std::make_shared<TrackArguments>();
  CLI::App* command = app.add_subcommand("track", "Track targets from recorded unlabelled detections (scans.jsonl, see docs/formats.md)");
  command->add_option("scans", args->scans, "Scans file: one JSON object per robot and stamp")->required();
  command->add_option("--tracker", args->tracker, "Tracker settings file (JSON, see docs/formats.md; default: every default)");
  command->add_option("--association", args->association, "gnn or jpda; overrides the tracker file's (default gnn)");
  command->add_option("--detection-probability", args->detection_probability, "p_D in (0, 1]; overrides the tracker file's")
      ->check(positive_number);
  command->add_option("--clutter-rate", args->clutter_rate, "False detections per robot and step, >= 0; overrides the tracker file's")
      ->check(real_number);
  command->add_option("--out", args->out, "Output directory (default out/track/<scans file name>)");
  add_max_input_size_option(command, args->max_input_size);
  command->add_flag("--force", args->force, "Replace tracks.csv in the output directory");
  return {command, [args] { return run_track(*args); }};
}

}  // namespace mrtt::cli
