// arges/draw/ply.hpp: the mesh with per-face part colours as ASCII PLY, which MeshLab and
// Blender show (face properties red, green, blue as uchar).
#pragma once

#include <ostream>
#include <span>

#include "arges/draw/orthographic_svg.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// Writes `t` with face f coloured by `part_colour(labels[f])`.
inline void write_segmentation_ply(std::ostream& out, const topology& t,
                                   std::span<const int> labels) {
  out << "ply\nformat ascii 1.0\ncomment arges segmentation: colour = part\n"
      << "element vertex " << t.vertex_count()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << t.face_count() << "\nproperty list uchar int vertex_indices\n"
      << "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for (const auto& p : t.positions) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto c = part_colour(labels[f]);
    const auto& q = t.faces[f];
    out << "3 " << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << c[0] << ' ' << c[1] << ' '
        << c[2] << '\n';
  }
}

}  // namespace arges
