#pragma once
/// The files `mrtt simulate` writes: tables, summary, figures and the replay page.

#include <filesystem>
#include <string>
#include <vector>

#include "mrtt/sim/simulator.hpp"

namespace mrtt {

/// One row per step and target: truth, estimate, covariance entries and trace, error, and the
/// team (robots and their action indices, ';'-separated).
std::string steps_csv(const SimulationResult& result);

/// One row per step and robot: pose, status, executed action (index and [v, omega]), target.
std::string robots_csv(const SimulationResult& result);

/// summarize()'s figures, the planning time per step, and the scenario as resolved.
std::string summary_json(const SimulationResult& result);

/// Writes steps.csv, robots.csv, summary.json, snapshots.svg, tracking.svg and replay.html into
/// `directory` (created if missing) and returns their paths. Refuses (IoError, code
/// std::errc::file_exists) a directory that is not empty unless `overwrite`; then only these six
/// files are replaced. A file that cannot be written is an IoError too.
std::vector<std::filesystem::path> write_simulation_files(const SimulationResult& result,
                                                          const std::filesystem::path& directory, bool overwrite);

}  // namespace mrtt
