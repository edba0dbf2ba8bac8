// mrtt.quality_table: w(S, j) and the best joint actions as read-only numpy views.
#include <pybind11/numpy.h>

#include "bindings.hpp"
#include "conversions.hpp"
#include "mrtt/quality/quality_table.hpp"

namespace mrtt::python {

namespace {

/// A read-only C-contiguous view of `data`, keeping `owner` (the table) alive.
template <typename T>
py::array_t<T> view(const std::vector<T>& data, std::vector<py::ssize_t> shape, py::handle owner) {
  py::array_t<T> array(std::move(shape), data.data(), owner);
  array.attr("setflags")(py::arg("write") = false);
  return array;
}

}  // namespace

void bind_quality_table(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<QualityTable>(m, "QualityTable", R"doc(
w(S, j) for every team S of n robots and target j, with the joint action attaining it.

With T = C(N, n) teams in lexicographic order and M targets, the arrays are read-only views
of the table (no copies): ``teams`` int32 (T, n), increasing robot indices per row;
``actions`` int32 (T, M, n), each member's action index in the best joint action;
``w`` float64 (T, M). For n = 1, team t is robot t.
)doc")
      .def_readonly("team_size", &QualityTable::team_size)
      .def_readonly("num_robots", &QualityTable::num_robots)
      .def_readonly("num_targets", &QualityTable::num_targets)
      .def_property_readonly("num_teams", &QualityTable::num_teams)
      .def_property_readonly(
          "teams",
          [](py::object self) {
            const auto& t = self.cast<const QualityTable&>();
            return view(t.members, {t.num_teams(), t.team_size}, self);
          },
          "int32 (T, n): the robots of each team, increasing.")
      .def_property_readonly(
          "actions",
          [](py::object self) {
            const auto& t = self.cast<const QualityTable&>();
            return view(t.best_actions, {t.num_teams(), t.num_targets, t.team_size}, self);
          },
          "int32 (T, M, n): each member's action index in the best joint action of (team, target).")
      .def_property_readonly(
          "w",
          [](py::object self) {
            const auto& t = self.cast<const QualityTable&>();
            return view(t.quality, {t.num_teams(), t.num_targets}, self);
          },
          "float64 (T, M): w(team, target), the quality of the best joint action.");

  m.def(
      "quality_table",
      [](py::handle instance, int threads, py::handle max_memory) {
        const Instance step = to_instance(instance);
        const QualityTableOptions options{.threads = checked_threads(threads), .max_bytes = to_max_memory(max_memory)};
        const py::gil_scoped_release release;
        return build_quality_table(step, options);
      },
      "instance"_a, py::kw_only(), "threads"_a = 1, "max_memory"_a = py::none(), R"doc(
The quality table of a planning step (an mrtt.Instance or anything mrtt.Instance() accepts).

``threads`` parallelises it; the table is identical for every count. ``max_memory`` (bytes or a
size such as "4G"; None: half the physical memory) refuses larger tables with
mrtt.LimitExceeded before allocating. The GIL is released while it is built. See mrtt.QualityTable for the arrays' shapes and dtypes.
)doc");
}

}  // namespace mrtt::python
