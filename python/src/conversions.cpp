#include "conversions.hpp"

#include <cmath>
#include <limits>

#include "mrtt/error.hpp"
#include "mrtt/format/instance_json.hpp"
#include "mrtt/memory_limit.hpp"
#include "mrtt/problem/random_instance.hpp"

namespace mrtt::python {

py::object load_json(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

namespace {

/// JSON text has no NaN or infinity, so the readers would report a syntax error in text the
/// user never wrote: name the field instead, as the readers name a number that overflows.
void require_finite_numbers(py::handle value, const std::string& path) {
  if (py::isinstance<py::dict>(value)) {
    for (const auto [key, member] : value.cast<py::dict>()) {
      const std::string name = py::str(key).cast<std::string>();
      require_finite_numbers(member, path.empty() ? name : path + "." + name);
    }
  } else if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::size_t index = 0;
    for (const py::handle item : value) require_finite_numbers(item, path + "[" + std::to_string(index++) + "]");
  } else if (PyFloat_Check(value.ptr())) {
    if (!std::isfinite(PyFloat_AsDouble(value.ptr()))) throw InvalidInput(path, "not a finite number");
  } else if (!py::isinstance<py::str>(value) && py::hasattr(value, "tolist")) {
    require_finite_numbers(value.attr("tolist")(), path);  // numpy arrays and scalars
  }
}

/// The fields whose unlimited value JSON spells null (docs/formats.md) and Python users math.inf.
bool unlimited_as_null(const std::string& key) {
  return key == "max_range" || key == "comm_range" || key == "max_trace";
}

/// `value` with every math.inf of an unlimited_as_null field replaced by None (copies of the
/// dicts and lists on the way; the caller's are left alone).
py::object with_unlimited_as_null(py::handle value) {
  if (py::isinstance<py::dict>(value)) {
    py::dict copy;
    for (const auto [key, member] : value.cast<py::dict>()) {
      const bool unlimited = py::isinstance<py::str>(key) && unlimited_as_null(key.cast<std::string>()) &&
                             PyFloat_Check(member.ptr()) && PyFloat_AsDouble(member.ptr()) == std::numeric_limits<double>::infinity();
      copy[key] = unlimited ? py::none() : with_unlimited_as_null(member);
    }
    return copy;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    py::list copy;
    for (const py::handle item : value) copy.append(with_unlimited_as_null(item));
    return copy;
  }
  return py::reinterpret_borrow<py::object>(value);
}

}  // namespace

std::string dump_json(py::handle source) {
  const py::object object = with_unlimited_as_null(source);
  require_finite_numbers(object, "");
  const py::cpp_function as_list([](py::handle value) -> py::object {
    if (py::hasattr(value, "tolist")) return value.attr("tolist")();
    throw py::type_error(std::string("not JSON serializable: ") + py::str(py::type::handle_of(value)).cast<std::string>());
  });
  return py::module_::import("json").attr("dumps")(object, py::arg("default") = as_list).cast<std::string>();
}

std::optional<std::string> as_path(py::handle object) {
  if (py::isinstance<py::str>(object) || py::hasattr(object, "__fspath__"))
    return py::module_::import("os").attr("fspath")(object).cast<std::string>();
  return std::nullopt;
}

Instance to_instance(py::handle source) { return to_instance_file(source).instance; }

InstanceFile to_instance_file(py::handle source, const InputLimits& limits) {
  if (py::isinstance<Instance>(source)) return {source.cast<Instance>(), std::nullopt};
  if (py::isinstance<py::dict>(source)) return parse_instance_file(dump_json(source), "", limits);
  if (py::isinstance<py::str>(source)) {
    const std::string text = source.cast<std::string>();
    // JSON text is an object; anything else names a file.
    if (const auto first = text.find_first_not_of(" \t\r\n"); first != std::string::npos && text[first] == '{')
      return parse_instance_file(text, "", limits);
  }
  if (const auto path = as_path(source)) return read_instance_file(*path, limits);
  throw py::type_error(std::string("expected an mrtt.Instance, a dict, JSON text or a path, got ") +
                       py::str(py::type::handle_of(source)).cast<std::string>());
}

Communication to_communication(py::handle communication, const InstanceFile& step) {
  if (communication.is_none()) return step.communication.value_or(Communication{});
  if (!py::isinstance<py::dict>(communication))
    throw py::type_error("communication: expected a dict of the instance JSON's \"communication\" fields, or None");
  return parse_communication_json(dump_json(communication), static_cast<int>(step.instance.robots.size()));
}

Algorithm to_algorithm(const std::string& name, const std::string& where) {
  if (const auto algorithm = parse_algorithm(name)) return *algorithm;
  std::vector<std::string_view> known;
  for (const Algorithm a : all_algorithms()) known.push_back(to_string(a));
  throw InvalidInput(where, std::string("unknown algorithm \"") + name + "\" (one of " + joined(known) + ")");
}

std::vector<SensorKind> to_sensors(py::handle choice) {
  if (py::isinstance<py::str>(choice)) return parse_sensor_choice(choice.cast<std::string>(), "sensor");
  std::vector<SensorKind> kinds;
  for (const py::handle item : choice) {
    const std::string name = item.cast<std::string>();
    const std::optional<SensorKind> kind = parse_sensor_kind(name);
    if (!kind) throw InvalidInput("sensor", "unknown sensor \"" + name + "\" in the list (range, bearing or range_bearing)");
    kinds.push_back(*kind);
  }
  return kinds;
}

int checked_threads(int threads) {
  if (threads < 1) throw InvalidInput("threads", std::string("must be at least 1, got ") + std::to_string(threads));
  return threads;
}

namespace {

/// Bytes or a size such as "4G" given as `keyword`=; 0 for None.
std::size_t to_size(py::handle limit, const std::string& keyword) {
  if (limit.is_none()) return 0;
  if (py::isinstance<py::str>(limit)) return parse_bytes(limit.cast<std::string>(), keyword);
  if (!py::isinstance<py::int_>(limit) || py::isinstance<py::bool_>(limit))
    throw py::type_error(keyword + ": expected a number of bytes, a size such as \"4G\", or None");
  const long long bytes = limit.cast<long long>();
  if (bytes < 1) throw InvalidInput(keyword, "must be at least 1 byte, got " + std::to_string(bytes));
  return static_cast<std::size_t>(bytes);
}

}  // namespace

std::size_t to_max_memory(py::handle limit) { return to_size(limit, "max_memory"); }

InputLimits to_input_limits(py::handle max_input_size, std::size_t max_memory) {
  const std::size_t bytes = to_size(max_input_size, "max_input_size");
  return {bytes ? bytes : default_max_input_bytes, max_memory};
}

std::optional<double> checked_time_limit(std::optional<double> seconds) {
  if (seconds && !(*seconds > 0.0)) throw InvalidInput("time_limit", "must be positive seconds, or None for no limit");
  return seconds;
}

}  // namespace mrtt::python
