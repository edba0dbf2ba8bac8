#pragma once
/// The JSON exchange format of `mrtt solve` (DESIGN.md §3): instances in and out (result_json.hpp: assignments out).

#include <filesystem>
#include <string>
#include <string_view>

#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// Parses and validates an instance. Throws InvalidInput whose message starts with `source`
/// (when given) and names the JSON path of the problem, e.g. `a.json: targets[3].covariance:
/// not positive definite`. Unknown keys are errors. Defaults: team_size 1, dt 0.5, metric
/// trace, the paper's 9 actions, noise base 1e-4 and per_meter 0.1, sensor range_bearing.
Instance parse_instance_json(std::string_view text, const std::string& source = "");

/// Reads and parses a file; a missing or unreadable file is an IoError.
Instance read_instance_json(const std::filesystem::path& path);

/// Every field written explicitly, numbers round-trip exactly.
std::string instance_to_json(const Instance& instance);

}  // namespace mrtt
