// The extension module mrtt._mrtt; the package mrtt (mrtt/__init__.py) re-exports it.
#include <new>

#include "bindings.hpp"
#include "mrtt/error.hpp"

namespace {

namespace py = pybind11;

/// Errors arrive as the CLI reports them: bad input (exit code 2 there) as ValueError, any other
/// failure as RuntimeError, each with the CLI's message. Python's own exceptions pass through.
void translate_errors(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const mrtt::InvalidInput& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const py::builtin_exception&) {
    throw;
  } catch (const py::error_already_set&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw;  // MemoryError
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
}

}  // namespace

PYBIND11_MODULE(_mrtt, m) {
  m.doc() = "Assigning robots with actions to track targets: the C++ library mrtt.";
  m.attr("__version__") = MRTT_VERSION;
  py::register_exception_translator(&translate_errors);
  mrtt::python::bind_instance(m);
  mrtt::python::bind_solve(m);
  mrtt::python::bind_quality_table(m);
  mrtt::python::bind_simulate(m);
  mrtt::python::bind_compare(m);
}
