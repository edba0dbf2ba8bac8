#pragma once
/// The parts of the extension module mrtt._mrtt, one per concept; module.cpp assembles them.

#include <pybind11/pybind11.h>

namespace mrtt::python {

namespace py = pybind11;

void bind_instance(py::module_& m);
void bind_solve(py::module_& m);
void bind_quality_table(py::module_& m);
void bind_simulate(py::module_& m);
void bind_compare(py::module_& m);
void bind_decentralized(py::module_& m);
void bind_resilient(py::module_& m);
void bind_tracker(py::module_& m);

}  // namespace mrtt::python
