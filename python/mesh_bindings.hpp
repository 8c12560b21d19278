// python/mesh_bindings.hpp: reading meshes (repaired as the tool repairs them), .seg files and
// labels files, and the generated test shapes.
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <system_error>

#include "arges/cgal/generate/creature.hpp"
#include "arges/cgal/io.hpp"
#include "arges/cgal/repair.hpp"
#include "arges/retrieval/labels.hpp"
#include "arges/segmentation/seg_file.hpp"
#include "arrays.hpp"
#include "options.hpp"

namespace arges::python {

inline py::dict report_dict(const repair_report& r) {
  return py::module_::import("json").attr("loads")(r.to_json());
}

inline py::tuple read_mesh(const std::filesystem::path& path, bool repair,
                           const py::kwargs& options) {
  namespace fs = std::filesystem;
  if (!fs::exists(path))
    throw fs::filesystem_error("read_mesh", path,
                               std::make_error_code(std::errc::no_such_file_or_directory));
  repair_options opts;
  const keyword_options given = option_pairs(options);
  refuse_left(set_struct_options(opts, given, "read_mesh"), "read_mesh");
  if (!repair && !given.empty())
    throw invalid_argument("read_mesh: repair=False runs no repair: no repair option");
  if (!repair) {
    eigen_mesh m;
    {
      py::gil_scoped_release release;
      (void)read_topology(path);  // the validation, its message naming the file
      m = arges::read_mesh(path);
    }
    return py::make_tuple(to_numpy(m.V), to_numpy(m.F), py::none());
  }
  repaired_mesh r;
  {
    py::gil_scoped_release release;
    r = read_repaired(path, opts);
  }
  return py::make_tuple(to_numpy(r.mesh.V), to_numpy(r.mesh.F), report_dict(r.report));
}

inline void bind_meshes(py::module_& m) {
  using namespace pybind11::literals;
  m.def("read_mesh", &read_mesh, "path"_a, "repair"_a = true,
        (R"(read_mesh(path, repair=True, **repair_options) -> (V, F, report)

Reads an OFF, OBJ, PLY or STL file. With repair (the default, as the arges tool), a mesh that
is not a closed manifold is repaired (flipped, duplicated and degenerate faces, non-manifold
edges and vertices, small holes, extra components) and `report` is the repair report (a dict,
as `arges segment --json` prints it: "changed", "input_defect", "holes_filled", ...); with
repair=False (the tool's --strict) the mesh is validated as it is and report is None.
V: float64 (n, 3); F: int32 (m, 3).
Raises FileNotFoundError for a missing file, MeshError for a mesh that cannot be read,
validated or repaired (its message names the file and the defect), TypeError or ValueError
for a repair option of the wrong type or out of its range.
repair_options (the fields of arges::repair_options, cgal/repair.hpp):
)" + struct_doc(arges::repair_options{}))
            .c_str());

  m.def(
      "read_seg", [](const std::filesystem::path& p) { return to_numpy(arges::read_seg(p)); },
      "path"_a, "read_seg(path) -> labels: the per-face labels of a .seg file (int32 array).");

  m.def(
      "read_labels",
      [](const std::filesystem::path& p) {
        py::list out;
        for (const auto& item : arges::read_labels(p))
          out.append(py::make_tuple(item.name, item.path.string(), item.label));
        return out;
      },
      "path"_a,
      "read_labels(path) -> [(name, path, class), ...]: a labels file as `arges index` reads it "
      "(a TSV \"path<TAB>class\" or a PSB .cla file; paths resolved against its folder).");

  m.def(
      "creature",
      [](int limbs, double bend, int vertices, double jitter, unsigned seed) {
        arges::creature_options o;
        o.limbs = limbs;
        o.bend = bend;
        o.vertices = vertices;
        o.jitter = jitter;
        o.seed = seed;
        arges::creature c;
        {
          py::gil_scoped_release release;
          c = arges::make_creature(o);
        }
        return py::make_tuple(to_numpy(c.mesh.V), to_numpy(c.mesh.F), to_numpy(c.labels));
      },
      py::kw_only(), "limbs"_a = 4, "bend"_a = 0.0, "vertices"_a = 4000, "jitter"_a = 0.0,
      "seed"_a = 1,
      "creature(*, limbs=4, bend=0.0, vertices=4000, jitter=0.0, seed=1) -> (V, F, labels)\n\n"
      "A generated closed test shape with ground-truth parts (0 the body, 1..limbs the limbs), "
      "as `arges creature`.");
}

}  // namespace arges::python
