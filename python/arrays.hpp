// python/arrays.hpp: numpy arrays in and out of the module: V (n x 3 vertices), F (m x 3 face
// indices), per-face labels, distance matrices.
//
// Inputs are taken as numpy users expect: V of any real dtype, F and labels of any integer
// dtype, lists, strided or Fortran-ordered views, and a mesh object with `vertices` and `faces`
// (trimesh, Open3D's arrays) in place of V and F. Each is read once into the library's own
// Eigen matrices, converting while it copies: a float64 C-ordered array is read as it is, any
// other layout or dtype through one numpy conversion. What cannot stand for the values
// (complex or bool numbers, float face indices, text, ragged lists, the wrong shape) is refused
// with a message that says what was given and what is wanted; float V other than float64 is
// widened exactly, never narrowed.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "arges/error.hpp"
#include "arges/mesh/eigen_mesh.hpp"
#include "arges/mesh/topology.hpp"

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

/// Which numbers an input stands for.
enum class number_kind { real, integer };

/// `o` (an array, a list, anything numpy reads) as a C-contiguous array of `ndim` dimensions
/// (the second of `columns` entries, when >= 0) of float64 (real) or int64 (integer), copied
/// only when its dtype or layout is not that already. Throws `invalid_argument` naming `name`
/// for what cannot stand for such numbers.
inline py::array numbers(const py::handle& o, const char* name, number_kind kind, py::ssize_t ndim,
                         py::ssize_t columns, const std::string& wanted) {
  const py::module_ np = py::module_::import("numpy");
  const auto refuse = [&](const std::string& given) {
    throw invalid_argument(std::string(name) + " must be " + wanted + ", not " + given);
  };
  py::array a;
  try {
    a = py::reinterpret_borrow<py::array>(np.attr("asarray")(o));
  } catch (const py::error_already_set&) {  // a ragged list, an object numpy cannot read
    refuse("a " + py::str(py::type::of(o).attr("__name__")).cast<std::string>() +
           " numpy cannot read as numbers of one shape");
  }
  const char k = a.dtype().kind();
  const bool ok = kind == number_kind::real ? (k == 'f' || k == 'i' || k == 'u')
                                            : (k == 'i' || k == 'u');
  if (!ok || a.ndim() != ndim || (ndim == 2 && columns >= 0 && a.shape(1) != columns)) {
    std::string given = "a " + describe(a);
    if (k == 'O' && !py::isinstance<py::array>(o))
      given = "a " + py::str(py::type::of(o).attr("__name__")).cast<std::string>() +
              " numpy cannot read as numbers of one shape";
    if (kind == number_kind::integer && k == 'f')
      given += " (" + std::string(name) + ".astype(numpy.int64) if its values are whole)";
    refuse(given);
  }
  if (k == 'u' && a.size() > 0 && a.dtype().itemsize() == 8 &&
      np.attr("max")(a).cast<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
    refuse("a " + describe(a) + " holding values of 2^63 or more");
  if (kind == number_kind::real)
    return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
  return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
}

/// The index array `a` (int64, C-contiguous: `numbers`) as ints, each in [0, bound) when
/// bound >= 0.
inline std::vector<int> int_values(const py::array& a, const char* name, long long bound,
                                   const char* bound_what) {
  std::vector<int> out(static_cast<std::size_t>(a.size()));
  const auto* p = static_cast<const std::int64_t*>(a.data());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const long long v = p[i];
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
  return out;
}

/// V and F as the module's functions take them: two arrays, or a mesh object with `vertices`
/// and `faces` as V and F omitted (None). Throws `invalid_argument` when F is missing without
/// a mesh object, or given beside one.
inline std::pair<py::object, py::object> mesh_arguments(const py::handle& v, const py::handle& f) {
  const bool is_mesh = py::hasattr(v, "vertices") && py::hasattr(v, "faces");
  if (is_mesh && !f.is_none())
    throw invalid_argument("F must be omitted when V is a mesh object (its faces are F)");
  if (is_mesh) return {v.attr("vertices"), v.attr("faces")};
  if (f.is_none())
    throw invalid_argument("F is missing: give V and F, or a mesh object with vertices and faces, not a " +
                           py::str(py::type::of(v).attr("__name__")).cast<std::string>());
  return {py::reinterpret_borrow<py::object>(v), py::reinterpret_borrow<py::object>(f)};
}

/// V and F (or a mesh object, `mesh_arguments`) read into an `eigen_mesh`. Face indices out
/// of range are an `invalid_mesh` (index_out_of_range); the topology checks the rest.
inline eigen_mesh mesh_from(const py::handle& v_object, const py::handle& f_object) {
  const auto [vo, fo] = mesh_arguments(v_object, f_object);
  const py::array v = numbers(vo, "V", number_kind::real, 2, 3,
                              "an array of shape (n, 3) of real numbers");
  const py::array f = numbers(fo, "F", number_kind::integer, 2, 3,
                              "an array of shape (m, 3) of integers (vertex indices)");
  eigen_mesh m;
  const auto n = static_cast<Eigen::Index>(v.shape(0));
  m.V.resize(n, 3);
  const auto* pv = static_cast<const double*>(v.data());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index k = 0; k < 3; ++k) m.V(i, k) = pv[3 * i + k];
  const std::vector<int> idx = int_values(f, "F", n, "vertices");
  const auto faces = static_cast<Eigen::Index>(f.shape(0));
  m.F.resize(faces, 3);
  for (Eigen::Index i = 0; i < faces; ++i)
    for (Eigen::Index k = 0; k < 3; ++k) m.F(i, k) = idx[static_cast<std::size_t>(3 * i + k)];
  return m;
}

/// The validated topology of V and F (`mesh_from`), built with the GIL released.
inline topology topology_of(const py::handle& v, const py::handle& f) {
  const eigen_mesh m = mesh_from(v, f);
  py::gil_scoped_release release;
  return make_topology(m);
}

/// True for a str or an os.PathLike: a file's path where a mesh may be given.
inline bool is_path(const py::handle& o) {
  return py::isinstance<py::str>(o) ||
         py::isinstance(o, py::module_::import("os").attr("PathLike"));
}

/// Per-face labels: integers, one per face.
inline std::vector<int> labels_from(const py::handle& o, std::size_t faces, const char* name) {
  const py::array a = numbers(o, name, number_kind::integer, 1, -1,
                              "a 1-D array of integers, one label per face");
  if (static_cast<std::size_t>(a.size()) != faces)
    throw invalid_argument(std::string(name) + " has " + std::to_string(a.size()) +
                           " labels for " + std::to_string(faces) + " faces");
  return int_values(a, name, -1, "");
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

/// A distance matrix given to `evaluate_retrieval`: a square array of real numbers.
inline Eigen::MatrixXd matrix_from(const py::handle& o, const char* name) {
  const py::array a = numbers(o, name, number_kind::real, 2, -1, "a square array of real numbers");
  if (a.shape(0) != a.shape(1))
    throw invalid_argument(std::string(name) + " must be a square array of real numbers, not a " +
                           describe(a));
  const auto n = static_cast<Eigen::Index>(a.shape(0));
  Eigen::MatrixXd m(n, n);
  const auto* p = static_cast<const double*>(a.data());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) m(i, j) = p[i * n + j];
  return m;
}

}  // namespace arges::python
