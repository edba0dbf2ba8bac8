#pragma once
/// The files `mrtt simulate` writes: tables, summary, figures and the replay page.

#include <filesystem>
#include <string>
#include <vector>

#include "mrtt/format/figure_settings.hpp"
#include "mrtt/sim/simulator.hpp"

namespace mrtt {

/// One row per step and target: truth, estimate, covariance entries and trace, error, and the
/// team (robots and their action indices, ';'-separated). Tracking from detections: a row per
/// target alive, its estimate that of the confirmed track GOSPA pairs it with (empty: none), and
/// the columns track, gospa, its three parts, detections, clutter, tracks_confirmed and
/// tracks_tentative of the step.
std::string steps_csv(const SimulationResult& result);

/// Tracking from detections: tracks.csv (tracks_csv.hpp) of every step, the tracks with the true
/// target GOSPA paired each with; the header alone otherwise.
std::string tracks_csv(const SimulationResult& result);

/// One row per step and robot: pose, status, executed action (index and [v, omega]), target.
std::string robots_csv(const SimulationResult& result);

/// summarize()'s figures, the planning time per step, and the scenario as resolved, with the
/// figure settings the files were drawn with.
std::string summary_json(const SimulationResult& result, const FigureSettings& figures = {});

/// Throws the IoError write_simulation_files would throw before writing anything: `directory`
/// is not a directory (std::errc::not_a_directory, whatever `overwrite` says), is not empty and
/// not `overwrite` (file_exists), or one of the outputs (tracks.csv too) is a directory (is_a_directory).
/// Called before a long run, so that it is not lost to its output directory.
void check_simulation_directory(const std::filesystem::path& directory, bool overwrite);

/// Writes steps.csv, robots.csv, summary.json, snapshots.svg, tracking.svg and replay.html into
/// `directory` (created if missing), and tracks.csv when the scenario tracks from detections,
/// and returns their paths: all of them, or on a write error none changed. Refuses what check_simulation_directory refuses; with `overwrite` only these
/// files are replaced. A file that cannot be written is an IoError too. The figures are drawn
/// with `figures` (the scenario file's `outputs` section).
std::vector<std::filesystem::path> write_simulation_files(const SimulationResult& result,
                                                          const std::filesystem::path& directory, bool overwrite,
                                                          const FigureSettings& figures = {});

}  // namespace mrtt
