// python/arges_module.cpp: the Python module `arges` (pybind11): read and repair meshes,
// segment them, build ARGs, compare them, and the retrieval database of the `arges` tool, with
// numpy arrays in and out. Policies are chosen by name from the library's registry
// (arges/cgal/policies.hpp), which the tool asks too, and options by the names their
// declarations give them (options.hpp: `min_area_fraction=0.01` is the tool's
// `--min-area-fraction 0.01`), so a database file built here and one built by `arges index` are
// the same file. Long calls release the GIL and stop on Ctrl-C (interrupt.hpp). Each area's
// bindings are in a header of their own: meshes, segmentation, ARGs, retrieval, spectra
// (docs/python.md).
#include <pybind11/pybind11.h>

#include "arg_bindings.hpp"
#include "database_bindings.hpp"
#include "errors.hpp"
#include "mesh_bindings.hpp"
#include "segmentation_bindings.hpp"
#include "spectral_bindings.hpp"

PYBIND11_MODULE(arges, m) {
  m.doc() =
      "Retrieval of 3D articulated objects by their parts (Agathos et al. 2009): segment a closed\n"
      "triangle mesh into a core and protrusions, describe it by an attributed relational graph\n"
      "(ARG), compare ARGs by the Earth Mover's Distance, index and query collections. Meshes are\n"
      "numpy arrays V (n x 3 real numbers) and F (m x 3 integers), or objects with vertices and\n"
      "faces; policies are named as the arges tool names them, options by their C++ fields'\n"
      "names (the tool's --min-area-fraction 0.01 is min_area_fraction=0.01), and database files\n"
      "are those of `arges index`.";
  m.attr("__version__") = "0.1.0";
  arges::python::bind_errors(m);
  arges::python::bind_meshes(m);
  arges::python::bind_segmentation(m);
  arges::python::bind_args(m);
  arges::python::bind_retrieval(m);
  arges::python::bind_spectral(m);
}
