// The extension module mrtt._mrtt; the package mrtt (mrtt/__init__.py) re-exports it.
#include <cerrno>
#include <new>
#include <string>

#include "bindings.hpp"
#include "mrtt/error.hpp"

namespace {

namespace py = pybind11;

/// mrtt.LimitExceeded and mrtt.SolverError, made once with the module and never freed: the
/// translator may run until the interpreter exits.
PyObject* limit_exceeded = nullptr;
PyObject* solver_error = nullptr;

/// The keyword argument that raises each limit.
const char* keyword(mrtt::Limit limit) {
  switch (limit) {
    case mrtt::Limit::memory_bytes: return "max_memory";
    case mrtt::Limit::assignments: return "max_combinations";
    case mrtt::Limit::evaluations: return "max_evaluations";
    case mrtt::Limit::input_bytes: return "max_input_size";
    case mrtt::Limit::tracks: return "max_tracks";
    case mrtt::Limit::search_cells: return "search.max_cells";  // a field of the scenario
  }
  return "";
}

/// mrtt.LimitExceeded, a ValueError carrying the numbers, with the remedy in keyword arguments.
void raise_limit_exceeded(const mrtt::LimitExceeded& refusal) {
  std::string message = std::string(refusal.what()) + "; raise the limit with " + keyword(refusal.kind()) + "=";
  if (refusal.kind() == mrtt::Limit::assignments) message += ", or use algorithm=\"optimal\"";
  py::object error = py::reinterpret_borrow<py::object>(limit_exceeded)(message);
  error.attr("keyword") = keyword(refusal.kind());
  error.attr("needed") = refusal.needed();
  error.attr("limit") = refusal.limit();
  PyErr_SetObject(limit_exceeded, error.ptr());
}

/// OSError(errno, problem, path), which Python turns into the subclass of that errno:
/// FileNotFoundError, FileExistsError, PermissionError, NotADirectoryError, ...
void raise_os_error(const mrtt::IoError& failure) {
  const bool exists = failure.code() == std::errc::file_exists;
  const py::object error = py::reinterpret_borrow<py::object>(PyExc_OSError)(
      failure.code() ? failure.code().value() : EIO, failure.problem() + (exists ? " (pass force=True to overwrite)" : ""),
      failure.path());
  PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(error.ptr())), error.ptr());
}

/// The library's error family as Python exceptions (docs/python.md): InvalidInput as
/// ValueError with the library's message, LimitExceeded as mrtt.LimitExceeded (a ValueError),
/// IoError as OSError, SolverError as mrtt.SolverError (a RuntimeError), Unsupported as
/// NotImplementedError; any other failure as RuntimeError. Python's own exceptions pass through.
void translate_errors(std::exception_ptr error) {
  try {
    if (error) std::rethrow_exception(error);
  } catch (const mrtt::InvalidInput& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const mrtt::LimitExceeded& e) {
    raise_limit_exceeded(e);
  } catch (const mrtt::IoError& e) {
    raise_os_error(e);
  } catch (const mrtt::SolverError& e) {
    PyErr_SetString(solver_error, e.what());
  } catch (const mrtt::Unsupported& e) {
    PyErr_SetString(PyExc_NotImplementedError, e.what());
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
  limit_exceeded = PyErr_NewExceptionWithDoc(
      "mrtt.LimitExceeded",
      "A request refused because it is larger than a limit allows (a ValueError). Attributes: keyword, the "
      "keyword argument that raises the limit (\"max_memory\", \"max_combinations\", \"max_evaluations\" or "
      "\"max_input_size\"); needed and limit, in bytes, assignments or evaluations.",
      PyExc_ValueError, nullptr);
  solver_error = PyErr_NewExceptionWithDoc(
      "mrtt.SolverError", "The MILP solver failed on valid input (a RuntimeError): not the caller's doing.",
      PyExc_RuntimeError, nullptr);
  if (!limit_exceeded || !solver_error) throw py::error_already_set();
  m.attr("LimitExceeded") = py::reinterpret_borrow<py::object>(limit_exceeded);
  m.attr("SolverError") = py::reinterpret_borrow<py::object>(solver_error);
  py::register_exception_translator(&translate_errors);
  mrtt::python::bind_instance(m);
  mrtt::python::bind_solve(m);
  mrtt::python::bind_quality_table(m);
  mrtt::python::bind_simulate(m);
  mrtt::python::bind_compare(m);
  mrtt::python::bind_decentralized(m);
  mrtt::python::bind_resilient(m);
  mrtt::python::bind_tracker(m);
}
