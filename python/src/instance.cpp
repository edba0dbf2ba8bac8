// mrtt.Instance (one planning step) and mrtt.random_instance.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/problem/random_instance.hpp"
#include "mrtt/format/instance_json.hpp"

namespace mrtt::python {

void bind_instance(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<Instance>(m, "Instance", R"doc(
One planning step: robots with their sensors and actions, and the targets' a priori estimates.

Built from a dict (the JSON object of docs/formats.md; numpy arrays are accepted as lists), from
JSON text, or from the path of a JSON file. It is validated like ``mrtt solve`` reads it: a
ValueError names the offending field, e.g. ``targets[0].covariance: not positive definite``.
)doc")
      .def(py::init(&to_instance), "source"_a)
      .def_readonly("team_size", &Instance::team_size, "Robots per target (n).")
      .def_readonly("dt", &Instance::dt, "Seconds each action is held.")
      .def_property_readonly("metric", [](const Instance& i) { return std::string(to_string(i.metric)); },
                             "The metric f in q = f(P⁻) − f(P⁺): trace, logdet or max_eigenvalue.")
      .def_property_readonly("num_robots", [](const Instance& i) { return i.robots.size(); })
      .def_property_readonly("num_targets", [](const Instance& i) { return i.targets.size(); })
      .def_property_readonly(
          "sensing_regions",
          [](const Instance& i) {
            std::vector<std::pair<double, double>> regions;
            for (int r = 0; r < static_cast<int>(i.robots.size()); ++r) {
              const SensingRegion region = sensing_region(i, r);
              regions.emplace_back(region.max_range, region.fov);
            }
            return regions;
          },
          "Each robot's (max_range, fov): its own limits or the shared \"sensing\" ones; inf and 2π: unlimited.")
      .def_property_readonly("unicycle", [](const Instance& i) { return std::string(to_string(i.unicycle)); },
                             "The unicycle's order of motions: move_then_turn (the paper) or turn_then_move.")
      .def("to_json", [](const Instance& i) { return instance_to_json(i); },
           "The instance as JSON text, every field explicit.")
      .def("to_dict", [](const Instance& i) { return load_json(instance_to_json(i)); },
           "The instance as a dict, every field explicit; Instance(d) reads it back.")
      .def("__repr__", [](const Instance& i) {
        return std::string("mrtt.Instance(") + std::to_string(i.robots.size()) + " robots, " + std::to_string(i.targets.size()) +
               " targets, team_size " + std::to_string(i.team_size) + ")";
      });

  m.def(
      "random_instance",
      [](int robots, int targets, int team_size, py::handle sensor, std::uint64_t seed, double world) {
        return random_instance({.robots = robots, .targets = targets, .team_size = team_size,
                                .sensors = to_sensors(sensor), .seed = seed, .world = world});
      },
      "robots"_a, "targets"_a, "team_size"_a = 1, py::kw_only(), "sensor"_a = "default", "seed"_a = 1,
      "world"_a = 10.0, R"doc(
A random planning step drawn like the paper's comparison (``mrtt random-instance``).

Robots and targets uniform in [0, world]², target estimates 2.1·I with a small error, the paper's
9 actions. ``sensor`` is "default" (range_bearing for team_size 1, else range), "mixed", one of
"range", "bearing", "range_bearing", or a list of kinds drawn uniformly per robot. The same
arguments give the same instance on every platform.
)doc");
}

}  // namespace mrtt::python
