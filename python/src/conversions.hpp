#pragma once
/// Conversions the bindings share: Python objects to the library's inputs, JSON text to Python.

#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "mrtt/format/instance_json.hpp"
#include "mrtt/problem/instance.hpp"
#include "mrtt/solve/solve.hpp"
#include "mrtt/model/sensor.hpp"

namespace mrtt::python {

namespace py = pybind11;

/// json.loads: the library's JSON writers become dicts and lists.
py::object load_json(const std::string& text);

/// json.dumps, with numpy arrays and scalars written as lists and numbers, so that dicts reach the
/// library's JSON and YAML readers and fail with their messages. A NaN or infinity, which JSON
/// cannot hold, is InvalidInput naming its field: `robots[0].pose[0]: not a finite number`; but
/// `max_range`, `comm_range` and `max_trace` may be math.inf, written as null (the formats' "unlimited").
std::string dump_json(py::handle object);

/// The path of a str or os.PathLike; none for anything else.
std::optional<std::string> as_path(py::handle object);

/// An mrtt.Instance itself, or what mrtt.Instance(source) builds from a dict, JSON text or a path.
Instance to_instance(py::handle source);

/// to_instance, with the "communication" object of a dict, JSON text or file that has one.
InstanceFile to_instance_file(py::handle source, const InputLimits& limits = {});

/// communication=: None (the instance's own, or the defaults) or a dict of the instance JSON's
/// "communication" fields, checked as that object is; errors name `communication.<field>`.
Communication to_communication(py::handle communication, const InstanceFile& step);

/// "greedy", "optimal", ... (the CLI's spellings); InvalidInput naming `where` otherwise.
Algorithm to_algorithm(const std::string& name, const std::string& where);

/// What parse_sensor_choice reads ("default", "mixed", one sensor kind), or a list of kinds.
std::vector<SensorKind> to_sensors(py::handle choice);

/// max_memory=: None (0, the default limit), a byte count ≥ 1, or a size such as "4G".
std::size_t to_max_memory(py::handle limit);

/// The limits of reading an input: max_input_size= (None: default_max_input_bytes, else as
/// max_memory=) and the memory limit a scenario's expansion is held to.
InputLimits to_input_limits(py::handle max_input_size, std::size_t max_memory = 0);

/// "a, b, c": the valid choices, for error messages.
template <typename Names>
std::string joined(const Names& names) {
  std::string text;
  for (const auto& name : names) text.append(text.empty() ? "" : ", ").append(name);
  return text;
}

/// Throws InvalidInput("threads", ...) unless threads ≥ 1.
int checked_threads(int threads);

/// Throws InvalidInput("time_limit", ...) unless none or positive.
std::optional<double> checked_time_limit(std::optional<double> seconds);

}  // namespace mrtt::python
