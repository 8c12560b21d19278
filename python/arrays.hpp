// python/arrays.hpp: numpy arrays in and out of the module: V (n x 3 float64), F (m x 3 int32 or
// int64), per-face labels, distance matrices. An array of another dtype, shape or layout is
// refused with a message that says what was given and what is wanted, never converted silently
// (a float32 V would change every result a little; a Fortran-ordered F would be read wrong by
// code that assumes rows).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "arges/error.hpp"
#include "arges/mesh/eigen_mesh.hpp"

namespace arges::python {

namespace py = pybind11;

/// "float32 array of shape (4, 3)", for messages.
inline std::string describe(const py::array& a) {
  std::string shape;
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    shape += (i ? ", " : "") + std::to_string(a.shape(i));
  if (a.ndim() == 1) shape += ",";
  return py::str(a.dtype()).cast<std::string>() + " array of shape (" + shape + ")";
}

/// Throws `invalid_argument` unless `a` is a C-contiguous array of `ndim` dimensions whose
/// second has `columns` entries (columns < 0: any; ndim 1: ignored).
inline void check_layout(const py::array& a, const char* name, py::ssize_t ndim,
                         py::ssize_t columns, const char* wanted) {
  if (a.ndim() != ndim || (ndim == 2 && columns >= 0 && a.shape(1) != columns))
    throw invalid_argument(std::string(name) + " must be " + wanted + ", not a " + describe(a));
  if (!(a.flags() & py::array::c_style))
    throw invalid_argument(std::string(name) + " must be C-contiguous (numpy.ascontiguousarray(" +
                           name + ")), not a strided view");
}

/// The object `o` as a numpy array, without conversion (a list is an error).
inline py::array as_array(const py::handle& o, const char* name) {
  if (!py::isinstance<py::array>(o))
    throw invalid_argument(std::string(name) + " must be a numpy array, not " +
                           py::str(py::type::of(o).attr("__name__")).cast<std::string>());
  return py::reinterpret_borrow<py::array>(o);
}

/// The index array `a` (int32 or int64) as ints, each in [0, bound) when bound >= 0.
inline std::vector<int> int_values(const py::array& a, const char* name, const char* wanted,
                                   long long bound, const char* bound_what) {
  std::vector<int> out(static_cast<std::size_t>(a.size()));
  const auto take = [&](const auto* p) {
    for (std::size_t i = 0; i < out.size(); ++i) {
      const long long v = static_cast<long long>(p[i]);
      if ((bound >= 0 && (v < 0 || v >= bound)) || v < INT32_MIN || v > INT32_MAX) {
        std::string where = std::string(name) + "[" + std::to_string(i / 3) + ", " +
                            std::to_string(i % 3) + "]";
        if (a.ndim() == 1) where = std::string(name) + "[" + std::to_string(i) + "]";
        const std::string message = where + " = " + std::to_string(v) + " is out of range (" +
                                    std::to_string(bound) + " " + bound_what + ")";
        if (bound >= 0) throw invalid_mesh(mesh_defect::index_out_of_range, message);
        throw invalid_argument(message);
      }
      out[i] = static_cast<int>(v);
    }
  };
  if (a.dtype().is(py::dtype::of<std::int32_t>()))
    take(static_cast<const std::int32_t*>(a.data()));
  else if (a.dtype().is(py::dtype::of<std::int64_t>()))
    take(static_cast<const std::int64_t*>(a.data()));
  else
    throw invalid_argument(std::string(name) + " must be " + wanted + ", not a " + describe(a));
  return out;
}

/// V and F checked (see the header comment) and copied into an `eigen_mesh`. Face indices out
/// of range are an `invalid_mesh` (index_out_of_range); the topology checks the rest.
inline eigen_mesh mesh_from(const py::handle& v_object, const py::handle& f_object) {
  const py::array v = as_array(v_object, "V"), f = as_array(f_object, "F");
  constexpr const char* v_wanted = "a float64 array of shape (n, 3)";
  constexpr const char* f_wanted = "an int32 or int64 array of shape (m, 3)";
  check_layout(v, "V", 2, 3, v_wanted);
  if (!v.dtype().is(py::dtype::of<double>()))
    throw invalid_argument(std::string("V must be ") + v_wanted + " (V.astype(numpy.float64)), not a " +
                           describe(v));
  check_layout(f, "F", 2, 3, f_wanted);
  eigen_mesh m;
  const auto n = static_cast<Eigen::Index>(v.shape(0));
  m.V.resize(n, 3);
  const auto* pv = static_cast<const double*>(v.data());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < 3; ++k) m.V(i, k) = pv[3 * i + k];
  const std::vector<int> idx = int_values(f, "F", f_wanted, n, "vertices");
  const auto faces = static_cast<Eigen::Index>(f.shape(0));
  m.F.resize(faces, 3);
  for (Eigen::Index i = 0; i < faces; ++i)
    for (Eigen::Index k = 0; k < 3; ++k) m.F(i, k) = idx[static_cast<std::size_t>(3 * i + k)];
  return m;
}

/// Per-face labels: a 1-D int32 or int64 array of `faces` entries.
inline std::vector<int> labels_from(const py::handle& o, std::size_t faces, const char* name) {
  const py::array a = as_array(o, name);
  constexpr const char* wanted = "a 1-D int32 or int64 array, one label per face";
  check_layout(a, name, 1, -1, wanted);
  if (static_cast<std::size_t>(a.size()) != faces)
    throw invalid_argument(std::string(name) + " has " + std::to_string(a.size()) +
                           " labels for " + std::to_string(faces) + " faces");
  return int_values(a, name, wanted, -1, "");
}

inline py::array_t<double> to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> out({m.rows(), m.cols()});
  auto w = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return out;
}

inline py::array_t<std::int32_t> to_numpy(const Eigen::MatrixXi& m) {
  py::array_t<std::int32_t> out({m.rows(), m.cols()});
  auto w = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return out;
}

inline py::array_t<std::int32_t> to_numpy(const std::vector<int>& v) {
  py::array_t<std::int32_t> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

/// A distance matrix given to `evaluate_retrieval`: a square float64 array.
inline Eigen::MatrixXd matrix_from(const py::handle& o, const char* name) {
  const py::array a = as_array(o, name);
  constexpr const char* wanted = "a square float64 array";
  check_layout(a, name, 2, -1, wanted);
  if (!a.dtype().is(py::dtype::of<double>()) || a.shape(0) != a.shape(1))
    throw invalid_argument(std::string(name) + " must be " + wanted + ", not a " + describe(a));
  const auto n = static_cast<Eigen::Index>(a.shape(0));
  Eigen::MatrixXd m(n, n);
  const auto* p = static_cast<const double*>(a.data());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = p[i * n + j];
  return m;
}

}  // namespace arges::python
