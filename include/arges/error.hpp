// arges/error.hpp: the exceptions arges throws where bad input enters.
//
// Inner loops trust validated input; these are thrown at the edges: reading a file, building a
// topology, checking a signature or an options struct. Each message names the defect and where.
// Every type derives from `arges::error`, itself a std::runtime_error:
//   error
//   |- invalid_argument      an argument outside its domain
//   |  `- invalid_mesh       a mesh arges cannot work on, with its `mesh_defect`
//   |- format_error          a file that is not what it claims to be
//   `- numerical_error       a solver that did not converge
#pragma once

#include <stdexcept>
#include <string>

namespace arges {

/// The base of every exception arges throws: `catch (const arges::error&)` catches them all.
struct error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// An argument outside its documented domain (a negative weight, a NaN cost, an empty range).
struct invalid_argument : error {
  using error::error;
};

/// A file that is not what it claims to be: truncated, corrupt, an unknown format or version.
struct format_error : error {
  using error::error;
};

/// A computation that failed on valid input through rounding (a solver that did not converge).
struct numerical_error : error {
  using error::error;
};

/// What is wrong with a mesh; one value per check of `validate` (mesh/validate.hpp).
enum class mesh_defect {
  empty,                     // no vertex or no face
  unreadable,                // the file is truncated, malformed or of an unknown format
  index_out_of_range,        // a face names a vertex that does not exist
  non_finite_coordinate,     // NaN or infinite coordinate
  degenerate_face,           // a repeated vertex, or zero area
  duplicated_face,           // two faces on the same three vertices
  open_boundary,             // an edge with a single face
  non_manifold_edge,         // an edge with more than two faces
  non_manifold_vertex,       // the faces around a vertex form more than one fan
  inconsistent_orientation,  // two faces traverse their shared edge in the same direction
  inside_out,                // consistently oriented, but the faces point inwards
  unreferenced_vertex,       // a vertex that no face uses
  several_components,        // more than one connected component
};

/// The name of a defect as it appears in messages and in --json output ("open_boundary").
inline const char* to_string(mesh_defect d) {
  switch (d) {
    case mesh_defect::empty: return "empty";
    case mesh_defect::unreadable: return "unreadable";
    case mesh_defect::index_out_of_range: return "index_out_of_range";
    case mesh_defect::non_finite_coordinate: return "non_finite_coordinate";
    case mesh_defect::degenerate_face: return "degenerate_face";
    case mesh_defect::duplicated_face: return "duplicated_face";
    case mesh_defect::open_boundary: return "open_boundary";
    case mesh_defect::non_manifold_edge: return "non_manifold_edge";
    case mesh_defect::non_manifold_vertex: return "non_manifold_vertex";
    case mesh_defect::inconsistent_orientation: return "inconsistent_orientation";
    case mesh_defect::inside_out: return "inside_out";
    case mesh_defect::unreferenced_vertex: return "unreferenced_vertex";
    case mesh_defect::several_components: return "several_components";
  }
  return "unknown";
}

/// A mesh that arges cannot work on: not a single closed, consistently oriented 2-manifold
/// with finite coordinates and non-degenerate faces. `what()` names the defect and where
/// ("open boundary: edge (12, 40) has one face (77)"); `defect()` says which check failed.
class invalid_mesh : public invalid_argument {
 public:
  invalid_mesh(mesh_defect d, const std::string& message) : invalid_argument(message), defect_(d) {}
  mesh_defect defect() const noexcept { return defect_; }

 private:
  mesh_defect defect_;
};

}  // namespace arges
