// python/errors.hpp: the library's exceptions as Python's: arges::invalid_mesh is
// `arges.MeshError` (a ValueError naming its defect), invalid_argument a ValueError, a keyword
// option of the wrong type a TypeError, format_error an OSError, a missing file
// FileNotFoundError, numerical_error an ArithmeticError.
#pragma once

#include <pybind11/pybind11.h>

#include <exception>
#include <filesystem>
#include <system_error>

#include "arges/error.hpp"
#include "options.hpp"

namespace arges::python {

// The Python type of arges::invalid_mesh, a ValueError with the defect's name as `defect`.
inline PyObject* mesh_error_type = nullptr;

inline void translate_errors(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const invalid_mesh& e) {
    py::object error = py::reinterpret_borrow<py::object>(mesh_error_type)(e.what());
    error.attr("defect") = to_string(e.defect());
    PyErr_SetObject(mesh_error_type, error.ptr());
  } catch (const invalid_argument& e) {
    PyErr_SetString(PyExc_ValueError, e.what());
  } catch (const option_type_error& e) {
    PyErr_SetString(PyExc_TypeError, e.what());
  } catch (const format_error& e) {
    PyErr_SetString(PyExc_OSError, e.what());
  } catch (const std::filesystem::filesystem_error& e) {
    const bool missing = e.code() == std::errc::no_such_file_or_directory;
    PyErr_SetString(missing ? PyExc_FileNotFoundError : PyExc_OSError, e.what());
  } catch (const numerical_error& e) {
    PyErr_SetString(PyExc_ArithmeticError, e.what());
  }
}

/// Declares `arges.MeshError` and the translation of the library's exceptions.
inline void bind_errors(py::module_& m) {
  mesh_error_type = PyErr_NewExceptionWithDoc(
      "arges.MeshError",
      "A mesh arges cannot work on (not a closed, oriented 2-manifold, an index out of range,\n"
      "...); `defect` names the failed check (\"open_boundary\", \"index_out_of_range\", ...).",
      PyExc_ValueError, nullptr);
  m.attr("MeshError") = py::handle(mesh_error_type);
  py::register_exception_translator(&translate_errors);
}

}  // namespace arges::python
