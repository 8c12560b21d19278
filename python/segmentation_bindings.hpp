// python/segmentation_bindings.hpp: `segment` and what it returns, as data. A `Segmentation`
// holds the mesh and the library's `segmentation`: its labels, the protrusion function and the
// salient vertices are read-only numpy views of them (no copy), its `Part`s give their face
// indices, kind, area share, representative vertex and submesh, `to_svg` draws it as
// `arges segment --svg` does, and it pickles (to other processes and Dask workers).
// `score_segmentation` scores labels as the benchmark does.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "arges/draw/segmentation_svg.hpp"
#include "arges/segmentation/scores.hpp"
#include "arrays.hpp"
#include "interrupt.hpp"
#include "policies.hpp"

namespace arges::python {

/// A mesh and its segmentation, shared by a Python `Segmentation` and its `Part`s, never changed
/// once made.
struct segmented_mesh {
  topology mesh;
  segmentation result;
};
using segmented_handle = std::shared_ptr<segmented_mesh>;

/// A read-only numpy array of the `n` values at `data`, which `owner` keeps alive.
template <class T>
py::array_t<T> read_only_view(const T* data, std::size_t n, const segmented_handle& owner) {
  const py::capsule keep(new segmented_handle(owner),
                         [](void* p) { delete static_cast<segmented_handle*>(p); });
  py::array_t<T> a({static_cast<py::ssize_t>(n)}, {static_cast<py::ssize_t>(sizeof(T))}, data,
                   keep);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

/// One part of a `Segmentation`.
struct part_handle {
  segmented_handle of;
  std::size_t index = 0;  // into of->result.parts
  const segment_part& part() const { return of->result.parts[index]; }
};

inline py::object vertex_or_none(index_t v) {
  return v < 0 ? py::object(py::none()) : py::object(py::int_(v));
}

/// The faces of part `p`, in increasing order (int64, as numpy's index arrays).
inline py::array_t<std::int64_t> part_faces(const part_handle& p) {
  const std::vector<int>& labels = p.of->result.labels;
  std::vector<std::int64_t> faces;
  for (std::size_t f = 0; f < labels.size(); ++f)
    if (labels[f] == p.part().label) faces.push_back(static_cast<std::int64_t>(f));
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(faces.size()));
  std::copy(faces.begin(), faces.end(), out.mutable_data());
  return out;
}

/// The mesh of part `p`'s faces: its vertices numbered in the order of the whole mesh's, and,
/// with `return_index`, the whole mesh's index of each (as numpy.unique's return_index).
inline py::tuple part_submesh(const part_handle& p, bool return_index) {
  const topology& t = p.of->mesh;
  const std::vector<int>& labels = p.of->result.labels;
  std::vector<index_t> to(t.positions.size(), -1);
  for (std::size_t f = 0; f < labels.size(); ++f)
    if (labels[f] == p.part().label)
      for (const index_t v : t.faces[f]) to[static_cast<std::size_t>(v)] = 0;
  std::vector<std::int64_t> kept;
  for (std::size_t v = 0; v < to.size(); ++v)
    if (to[v] == 0) {
      to[v] = static_cast<index_t>(kept.size());
      kept.push_back(static_cast<std::int64_t>(v));
    }
  Eigen::MatrixXd V(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t i = 0; i < kept.size(); ++i)
    V.row(static_cast<Eigen::Index>(i)) = t.positions[static_cast<std::size_t>(kept[i])];
  std::vector<std::array<index_t, 3>> faces;
  for (std::size_t f = 0; f < labels.size(); ++f)
    if (labels[f] == p.part().label) {
      const auto& q = t.faces[f];
      faces.push_back({to[q[0]], to[q[1]], to[q[2]]});
    }
  Eigen::MatrixXi F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) F(static_cast<Eigen::Index>(i), k) = faces[i][k];
  if (!return_index) return py::make_tuple(to_numpy(V), to_numpy(F));
  py::array_t<std::int64_t> index(static_cast<py::ssize_t>(kept.size()));
  std::copy(kept.begin(), kept.end(), index.mutable_data());
  return py::make_tuple(to_numpy(V), to_numpy(F), index);
}

inline py::array_t<double> vertices_of(const topology& t) {
  py::array_t<double> out({static_cast<py::ssize_t>(t.positions.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.positions.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = t.positions[i][k];
  return out;
}

inline py::array_t<std::int32_t> faces_of(const topology& t) {
  py::array_t<std::int32_t> out({static_cast<py::ssize_t>(t.faces.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < t.faces.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = t.faces[i][k];
  return out;
}

inline py::array_t<double> points_of(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) w(static_cast<py::ssize_t>(i), k) = points[i][k];
  return out;
}

inline std::string segmentation_svg(const segmented_mesh& m, int view_size, bool salient,
                                    bool boundaries, const std::string& title) {
  if (view_size < 16 || view_size > 8192)
    throw invalid_argument("to_svg: view_size must be in [16, 8192] pixels, not " +
                           std::to_string(view_size));
  std::ostringstream out;
  write_segmentation_svg(out, m.mesh, m.result,
                         {.view_size = view_size, .draw_salient = salient,
                          .draw_boundaries = boundaries, .title = title});
  return out.str();
}

// ---- pickling: what a Segmentation shows (the stages' inner data is not kept) ----

inline constexpr int segmentation_state_format = 1;

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

inline py::tuple segmentation_state(const segmented_mesh& m) {
  const segmentation& s = m.result;
  py::list parts, boundaries, body_limbs, timings;
  for (const auto& p : s.parts)
    parts.append(py::make_tuple(p.label, p.faces, p.area_fraction, p.representative, p.source,
                                to_string(p.kind)));
  for (const auto& b : s.boundaries)
    boundaries.append(py::make_tuple(b.group, b.representative, b.source, b.valid, b.level,
                                     points_of(b.contour.points)));
  for (const auto& limb : s.body_limbs) body_limbs.append(array_of(limb));
  for (const auto& [stage, ms] : s.timings_ms) timings.append(py::make_tuple(stage, ms));
  return py::make_tuple(segmentation_state_format, vertices_of(m.mesh), faces_of(m.mesh),
                        array_of(s.labels), parts, array_of(s.pf), array_of(s.salient.points),
                        array_of(s.salient.group), array_of(s.salient.representatives),
                        s.salient.radius, s.salient.group_distance, boundaries, body_limbs,
                        timings);
}

inline part_kind part_kind_named(const std::string& name) {
  for (const part_kind k :
       {part_kind::core, part_kind::protrusion, part_kind::body, part_kind::handle})
    if (name == to_string(k)) return k;
  throw invalid_argument("a pickled Segmentation: no part kind \"" + name + "\"");
}

// Indices of `o` (integers), each in [0, bound).
inline std::vector<index_t> indices_of(const py::handle& o, long long bound, const char* name) {
  const py::array a = numbers(o, name, number_kind::integer, 1, -1, "a 1-D array of indices");
  const std::vector<int> v = int_values(a, name, -1, "");
  for (const int x : v)
    if (x >= bound || x < 0)
      throw invalid_argument(std::string("a pickled Segmentation: ") + name + " holds " +
                             std::to_string(x) + ", out of [0, " + std::to_string(bound) + ")");
  return {v.begin(), v.end()};
}

inline segmented_handle segmentation_from_state(const py::tuple& state) {
  if (state.size() != 14 || state[0].cast<int>() != segmentation_state_format)
    throw invalid_argument("a pickled Segmentation of another format (" +
                           std::to_string(state.size()) + " fields)");
  auto m = std::make_shared<segmented_mesh>();
  m->mesh = topology_of(state[1], state[2]);
  const auto nv = static_cast<long long>(m->mesh.positions.size());
  const auto nf = static_cast<long long>(m->mesh.faces.size());
  segmentation& s = m->result;
  const py::list parts = state[4].cast<py::list>();
  for (const auto& p : parts) {
    const auto t = p.cast<py::tuple>();
    segment_part part{.label = t[0].cast<int>(), .faces = t[1].cast<std::size_t>(),
                      .area_fraction = t[2].cast<double>(),
                      .representative = t[3].cast<index_t>(), .source = t[4].cast<index_t>(),
                      .kind = part_kind_named(t[5].cast<std::string>())};
    if (part.label != static_cast<int>(s.parts.size()) || part.representative >= nv ||
        part.source >= nv || part.representative < -1 || part.source < -1)
      throw invalid_argument("a pickled Segmentation: part " + std::to_string(s.parts.size()) +
                             " is out of range");
    s.parts.push_back(part);
  }
  const auto labels = indices_of(state[3], static_cast<long long>(s.parts.size()), "labels");
  if (static_cast<long long>(labels.size()) != nf)
    throw invalid_argument("a pickled Segmentation: " + std::to_string(labels.size()) +
                           " labels for " + std::to_string(nf) + " faces");
  s.labels.assign(labels.begin(), labels.end());
  s.pf = numbers(state[5], "pf", number_kind::real, 1, -1, "a 1-D array")
             .cast<std::vector<double>>();
  if (!s.pf.empty() && static_cast<long long>(s.pf.size()) != nv)
    throw invalid_argument("a pickled Segmentation: pf of another size than the vertices");
  s.salient.points = indices_of(state[6], nv, "salient");
  const auto group = indices_of(state[7], static_cast<long long>(s.salient.points.size()) + 1,
                                "salient groups");
  s.salient.group.assign(group.begin(), group.end());
  s.salient.representatives = indices_of(state[8], nv, "representatives");
  s.salient.radius = state[9].cast<double>();
  s.salient.group_distance = state[10].cast<double>();
  for (const auto& b : state[11].cast<py::list>()) {
    const auto t = b.cast<py::tuple>();
    partition_boundary d;
    d.group = t[0].cast<int>();
    d.representative = t[1].cast<index_t>();
    d.source = t[2].cast<index_t>();
    d.valid = t[3].cast<bool>();
    d.level = t[4].cast<double>();
    const py::array points = numbers(t[5], "a boundary", number_kind::real, 2, 3, "(k, 3)");
    const auto* x = static_cast<const double*>(points.data());
    for (py::ssize_t i = 0; i < points.shape(0); ++i)
      d.contour.points.emplace_back(x[3 * i], x[3 * i + 1], x[3 * i + 2]);
    s.boundaries.push_back(std::move(d));
  }
  for (const auto& limb : state[12].cast<py::list>())
    s.body_limbs.push_back(indices_of(limb, nf, "body limbs"));
  for (const auto& t : state[13].cast<py::list>()) {
    const auto pair = t.cast<py::tuple>();
    s.timings_ms.emplace_back(pair[0].cast<std::string>(), pair[1].cast<double>());
  }
  return m;
}

inline std::string part_repr(const part_handle& p) {
  const segment_part& s = p.part();
  char share[32];
  std::snprintf(share, sizeof share, "%.1f%%", 100 * s.area_fraction);
  return "<arges.Part " + std::to_string(s.label) + ": " + to_string(s.kind) + ", " +
         std::to_string(s.faces) + " faces, " + share + " of the area>";
}

inline segmented_handle segment_mesh(const py::handle& v, const py::handle& f,
                                const std::string& method, const py::kwargs& options) {
  const auto pipeline = pipeline_from(method, option_pairs(options), "segment");
  auto m = std::make_shared<segmented_mesh>();
  m->mesh = topology_of(v, f);
  m->result = run_interruptible([&] { return pipeline(m->mesh); });
  return m;
}

inline py::dict scores_dict(const segmentation_scores& s) {
  using namespace pybind11::literals;
  return py::dict("rand_index"_a = s.rand_index, "hamming"_a = s.hamming,
                  "hamming_rm"_a = s.hamming_rm, "hamming_rf"_a = s.hamming_rf, "gce"_a = s.gce,
                  "lce"_a = s.lce,
                  "cut_discrepancy"_a = s.cut_discrepancy
                                            ? py::object(py::float_(*s.cut_discrepancy))
                                            : py::object(py::none()));
}

inline py::dict score_segmentation(const py::handle& v, const py::handle& f,
                                   const py::handle& test, const py::handle& reference) {
  const topology t = topology_of(v, f);
  const std::vector<int> tl = labels_from(test, t.face_count(), "test");
  std::vector<std::vector<int>> refs;
  if (py::isinstance<py::array>(reference)) {
    refs.push_back(labels_from(reference, t.face_count(), "reference"));
  } else {
    for (const auto& r : reference.cast<py::sequence>())
      refs.push_back(labels_from(r, t.face_count(), "reference"));
    if (refs.empty()) throw invalid_argument("score_segmentation: no reference");
  }
  segmentation_scores s;
  {
    py::gil_scoped_release release;
    s = score_against_references(t, tl, refs);
  }
  return scores_dict(s);
}

// The options of every segmentation, from their declarations, for segment()'s docstring.
inline std::string segmentation_options_doc() {
  std::string out;
  std::apply(
      [&](const auto&... s) {
        ((out +=
          options_doc(s).empty() ? std::string() : std::string(s.name) + ":\n" + options_doc(s)),
         ...);
      },
      offered_segmentations{});
  return out;
}

inline void bind_segmentation(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<part_handle>(m, "Part", "One part of a Segmentation: the core (label 0) or a limb.")
      .def_property_readonly("label", [](const part_handle& p) { return p.part().label; },
                             "Its label in Segmentation.labels (0: the core)")
      .def_property_readonly(
          "kind", [](const part_handle& p) { return std::string(to_string(p.part().kind)); },
          "\"core\", \"protrusion\", \"body\" (a second body cut at a neck) or \"handle\"")
      .def_property_readonly("face_indices", &part_faces,
                             "Its faces' indices in the mesh, increasing (int64)")
      .def_property_readonly("face_count", [](const part_handle& p) { return p.part().faces; },
                             "The number of its faces")
      .def_property_readonly(
          "area_fraction", [](const part_handle& p) { return p.part().area_fraction; },
          "Its share of the surface area")
      .def_property_readonly(
          "representative",
          [](const part_handle& p) { return vertex_or_none(p.part().representative); },
          "A protrusion's representative salient vertex (None for the core and a body)")
      .def_property_readonly(
          "source", [](const part_handle& p) { return vertex_or_none(p.part().source); },
          "A protrusion's refined source vertex (None for the core and a body)")
      .def("submesh", &part_submesh, "return_index"_a = false,
           "submesh(return_index=False) -> (V, F) or (V, F, index): the mesh of its faces, its "
           "vertices in the whole mesh's order; index, the whole mesh's index of each vertex.")
      .def("__repr__", &part_repr);

  py::class_<segmented_mesh, segmented_handle>(
      m, "Segmentation",
      "A segmentation of a mesh: per-face labels (0 the core), its parts, the protrusion "
      "function and the salient vertices. Arrays are read-only views (.copy() to change one).")
      .def_property_readonly(
          "labels",
          [](const segmented_handle& s) {
            return read_only_view(s->result.labels.data(), s->result.labels.size(), s);
          },
          "int32, one label per face: 0 the core, 1..k the other parts (Segmentation.parts)")
      .def_property_readonly(
          "parts",
          [](const segmented_handle& s) {
            py::list out;
            for (std::size_t i = 0; i < s->result.parts.size(); ++i)
              out.append(part_handle{s, i});
            return out;
          },
          "The parts, by label (Part: face_indices, kind, area_fraction, representative, ...)")
      .def_property_readonly(
          "pf",
          [](const segmented_handle& s) {
            return read_only_view(s->result.pf.data(), s->result.pf.size(), s);
          },
          "float64, the protrusion function at each vertex (eq. 1; empty for sdf and whole)")
      .def_property_readonly(
          "salient",
          [](const segmented_handle& s) {
            const auto& p = s->result.salient.points;
            return read_only_view(p.data(), p.size(), s);
          },
          "int32, the salient vertices (local maxima of pf that pass the tests of 3.1.1)")
      .def_property_readonly(
          "salient_groups",
          [](const segmented_handle& s) {
            const auto& g = s->result.salient.group;
            return read_only_view(g.data(), g.size(), s);
          },
          "int32, the group of each salient vertex")
      .def_property_readonly(
          "representatives",
          [](const segmented_handle& s) {
            const auto& r = s->result.salient.representatives;
            return read_only_view(r.data(), r.size(), s);
          },
          "int32, each group's representative vertex")
      .def_property_readonly(
          "groups", [](const segmented_handle& s) { return s->result.salient.group_count(); },
          "The number of salient point groups")
      .def_property_readonly(
          "arg_labels",
          [](const segmented_handle& s) { return to_numpy(arg_labels(s->result)); },
          "int32, the labels an object's ARG is built from (a body cut at a neck and a handle "
          "joined to the core): arg(V, F, s.arg_labels) is the database's graph of the mesh")
      .def_property_readonly(
          "timings_ms",
          [](const segmented_handle& s) {
            py::dict out;
            for (const auto& [stage, ms] : s->result.timings_ms) out[py::str(stage)] = ms;
            return out;
          },
          "Milliseconds per stage of the segmentation")
      .def_property_readonly("part_count",
                             [](const segmented_handle& s) { return s->result.parts.size(); },
                             "The number of parts, the core included")
      .def_property_readonly(
          "protrusion_count",
          [](const segmented_handle& s) { return s->result.protrusion_count(); },
          "The number of protrusions (the parts but the core, the bodies and the handles)")
      .def_property_readonly(
          "vertices", [](const segmented_handle& s) { return vertices_of(s->mesh); },
          "float64 (n, 3): the mesh segmented")
      .def_property_readonly(
          "faces", [](const segmented_handle& s) { return faces_of(s->mesh); },
          "int32 (m, 3): the mesh segmented")
      .def(
          "to_svg",
          [](const segmented_handle& s, int view_size, bool salient, bool boundaries,
             const std::string& title) {
            return segmentation_svg(*s, view_size, salient, boundaries, title);
          },
          py::kw_only(), "view_size"_a = 480, "salient"_a = true, "boundaries"_a = true,
          "title"_a = "",
          "to_svg(*, view_size=480, salient=True, boundaries=True, title=\"\") -> str: the "
          "picture `arges segment --svg` draws, two orthographic views coloured by part, with "
          "the salient points and the partitioning contours.")
      .def("_repr_svg_",
           [](const segmented_handle& s) { return segmentation_svg(*s, 320, true, true, ""); })
      .def(py::pickle([](const segmented_handle& s) { return segmentation_state(*s); },
                      [](const py::tuple& state) { return segmentation_from_state(state); }))
      .def("__repr__", [](const segmented_handle& s) {
        return "<arges.Segmentation: " + std::to_string(s->result.parts.size()) + " parts, " +
               std::to_string(s->result.labels.size()) + " faces>";
      });

  m.def(
      "segment",
      [](const py::handle& v, const py::handle& f, const std::string& method,
         const py::kwargs& options) {
        return segment_mesh(v, f, method, options);
      },
      "V"_a, "F"_a = py::none(), py::kw_only(), "method"_a = "merge_tree",
      (R"(segment(V, F, *, method="merge_tree", **options) -> Segmentation

Segments a closed manifold into a core and protrusions, as `arges segment MESH --method M`.
V: (n, 3) real numbers, F: (m, 3) integers (arrays of any such dtype, lists, views), or V a
mesh object with `vertices` and `faces` (trimesh, Open3D) and F omitted.
method: "merge_tree" (default: one part per persistent maximum of the protrusion function),
"paper" (the paper's section 3.1), "sdf" (CGAL's shape diameter function) or "whole".
options: the options of that method, by the names of their C++ fields (the tool's flags are
these names with '-' for '_': base_vertices=64 is --base-vertices 64), each of its field's
type (an int for an integer, an int or a float for a number, a bool, a str for a choice):
a TypeError otherwise, a ValueError out of its range. An option of another method is a
ValueError, as in the tool. The GIL is released; Ctrl-C raises KeyboardInterrupt when the
segmentation returns. Raises MeshError when V, F is not a valid closed manifold (read_mesh
repairs files), ValueError on a bad array or option.
)" + segmentation_options_doc())
          .c_str());

  m.def("score_segmentation", &score_segmentation, "V"_a, "F"_a, "test"_a, "reference"_a,
        R"(score_segmentation(V, F, test, reference) -> dict

The Princeton Segmentation Benchmark's scores of the per-face labels `test` against
`reference` (one labelling, or a list of them: the mean over them, the benchmark's per-mesh
figure): rand_index (the error 1 - RI), hamming, hamming_rm, hamming_rf, gce, lce,
cut_discrepancy (None when a labelling has no cut). Lower is better.)");
}

}  // namespace arges::python
