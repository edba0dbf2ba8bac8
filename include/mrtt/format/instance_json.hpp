#pragma once
/// The JSON exchange format of `mrtt solve` (DESIGN.md §3): instances in and out (result_json.hpp: assignments out).

#include <filesystem>
#include <string>
#include <string_view>

#include <optional>

#include "mrtt/decentralized/communication.hpp"
#include "mrtt/format/input_limits.hpp"
#include "mrtt/problem/instance.hpp"

namespace mrtt {

/// What an instance file holds: the planning step and, when the file has a `"communication"`
/// object, the radio of the decentralized algorithms (DESIGN.md §6).
struct InstanceFile {
  Instance instance;
  std::optional<Communication> communication;
};

/// Parses and validates an instance. Throws InvalidInput whose message starts with `source`
/// (when given) and names the JSON path of the problem, e.g. `a.json: targets[3].covariance:
/// not positive definite`. Unknown keys are errors. Defaults: team_size 1, dt 0.5, metric
/// trace, the paper's 9 actions, noise base 1e-4 and per_meter 0.1, sensor range_bearing.
/// The communication object's fields are all optional; `null` is an unlimited `comm_range`,
/// `hops` or `max_rounds`. A negative range, a drop probability outside [0, 1], hops or
/// max_rounds < 1, and links naming no robot (or one robot twice) are InvalidInput. A text above
/// limits.max_file_bytes is refused (LimitExceeded, Limit::input_bytes), and one nested deeper
/// than max_input_nesting (InvalidInput), before it is parsed.
InstanceFile parse_instance_file(std::string_view text, const std::string& source = "", const InputLimits& limits = {});

/// Reads and parses a file; a missing or unreadable file is an IoError, one above
/// limits.max_file_bytes is refused before it is read.
InstanceFile read_instance_file(const std::filesystem::path& path, const InputLimits& limits = {});

/// An instance file's communication object on its own, for an instance of `robots` robots;
/// errors name `communication.<field>`.
Communication parse_communication_json(std::string_view text, int robots, const std::string& source = "");

/// read_instance_file without the communication object (it is still checked).
Instance read_instance_json(const std::filesystem::path& path);

/// Every field written explicitly (the communication object when given), numbers round-trip exactly.
std::string instance_to_json(const Instance& instance, const std::optional<Communication>& communication = {});

}  // namespace mrtt
