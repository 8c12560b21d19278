// arges/cgal/sdf_segmentation.hpp: a second segmentation policy, CGAL's Surface_mesh_segmentation
// (Shapira, Shamir, Cohen-Or 2008, "Consistent mesh partitioning and skeletonisation using the
// shape diameter function"), for comparison with the paper's core + protrusions (section 3.1).
//
//   arges::sdf_segmenter sdf;                    // CGAL's defaults
//   arges::segmentation s = sdf(topo);           // labels + parts + timings
//
// The shape diameter function (SDF) of a face is the robust mean length of rays cast inward in
// a cone around its normal (`CGAL::sdf_values`); a Gaussian mixture soft-clusters the
// log-normalised values, and an alpha-expansion graph cut turns the clusters into connected
// segments (`CGAL::segmentation_from_sdf_values`).
//
// Labels: SDF segments are not a core and protrusions. Label 0 is the largest segment by area,
// the others follow by decreasing area (ties: the segment met first in face order), so the
// numbering follows the geometry, not CGAL's internal order. `parts` has one entry per label
// (representative and source stay -1); `timings_ms` has "sdf" and "segmentation"; the paper's
// stage fields (pf, salient, core, boundaries, refined, group_label) stay empty.
//
// Segments are the connected components of each cluster after the graph cut, so their number is
// not bounded by `clusters` (CGAL's documentation says so), and the smoothing can also merge
// everything (docs/performance.md, "Measured choices cited by the code"). `min_area_fraction`
// (off by default) merges the slivers away, for retrieval.
//
// Cost: nearly all of it is sdf_values' ray casting (docs/performance.md, "Segmentation").
//
// Determinism: the rays come from a fixed (Vogel) disk sampling, the mixture is initialised by
// k-means whose centres come from a `CGAL::Random` seeded with CGAL_DEFAULT_SEED, and the mesh
// is built in the topology's vertex and face order, so repeated runs give the same labels.
//
// Licence: CGAL's Surface_mesh_segmentation is GPL-3.0-or-later (or commercial); a program that
// includes this header is bound by it, unlike the rest of arges (MIT).
#pragma once

#include "arges/cgal/component.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <string>
#include <string_view>
#include <vector>

#include "arges/error.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"
#include "arges/segmentation/segmenter.hpp"

namespace arges {

/// Segmentation of a closed triangle mesh by CGAL's shape diameter function. Input: a
/// validated `topology`; output: an `arges::segmentation` with per-face labels 0..k-1
/// (0 = the largest segment by area), each segment connected, k not bounded by `clusters`
/// (see the header comment).
struct sdf_segmenter {
  /// CGAL 5.5's documented defaults (mesh_segmentation.h).
  struct options {
    std::size_t clusters = 5;          // segmentation_from_sdf_values: number_of_clusters
    double smoothing_lambda = 0.26;    // segmentation_from_sdf_values: smoothing_lambda, [0, 1]
    double cone_angle = 2.0 / 3.0 * CGAL_PI;  // sdf_values: opening angle of each ray cone
    std::size_t rays = 25;             // sdf_values: number_of_rays per face
    /// Not CGAL's: segments under this share of the surface area are merged, smallest first,
    /// into the neighbour they share the longest border with. 0 (default) keeps CGAL's output
    /// as it is. CGAL's segments can be dozens of slivers (docs/performance.md, "Measured
    /// choices cited by the code"); with the EMD's uniform node weights such an object is near
    /// every other one (its slivers match the delete nodes almost for free), which ruins
    /// retrieval.
    double min_area_fraction = 0;
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("clusters", o.clusters,
            option_spec{.range = {1, 64},
                        .help = "CGAL's number of clusters of the shape diameter function"});
      visit("smoothing_lambda", o.smoothing_lambda,
            option_spec{
                .range = {0, 1},
                .help = "CGAL's smoothing of the segmentation (segmentation_from_sdf_values)"});
      visit("cone_angle", o.cone_angle,
            option_spec{.range = {0.01, CGAL_PI},
                        .unit = "radians",
                        .help = "the opening angle of each ray cone (sdf_values)"});
      visit("rays", o.rays,
            option_spec{.range = {1, 256}, .help = "rays cast per face (sdf_values)"});
      visit("min_area_fraction", o.min_area_fraction,
            option_spec{
                .range = {0, 1},
                .unit = "share of the surface area",
                .help = "merge segments under this into a neighbour, smallest first (0: none)"});
    }
  };
  options opt{};

  /// Its name and options in database files (segmenter.hpp, `segmentation_policy`).
  static constexpr std::string_view name = "sdf";
  std::string parameters() const { return parameters_of(opt); }
  /// The segmenter whose `parameters()` are `text` (keys absent keep their defaults). Throws
  /// `invalid_argument` naming a key that is not an option or a value that does not read.
  static sdf_segmenter from_parameters(std::string_view text) {
    return {options_from<options>(text, "sdf_segmenter")};
  }

  segmentation operator()(const topology& t) const {
    check_options(opt, "sdf_segmenter");
    using mesh_t = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
    using face_t = mesh_t::Face_index;
    segmentation s;
    stage_timer lap(s);

    // Vertex and face indices of a freshly filled Surface_mesh are the insertion order.
    mesh_t m;
    m.reserve(static_cast<mesh_t::size_type>(t.positions.size()),
              static_cast<mesh_t::size_type>(3 * t.faces.size() / 2),
              static_cast<mesh_t::size_type>(t.faces.size()));
    for (const auto& p : t.positions) m.add_vertex({p.x(), p.y(), p.z()});
    for (std::size_t f = 0; f < t.faces.size(); ++f) {
      const auto& tri = t.faces[f];
      const auto added = m.add_face(mesh_t::Vertex_index(static_cast<mesh_t::size_type>(tri[0])),
                                    mesh_t::Vertex_index(static_cast<mesh_t::size_type>(tri[1])),
                                    mesh_t::Vertex_index(static_cast<mesh_t::size_type>(tri[2])));
      if (added == mesh_t::null_face() || static_cast<std::size_t>(added) != f)
        throw invalid_argument("sdf_segmenter: CGAL::Surface_mesh refused face " +
                               std::to_string(f));
    }
    auto sdf = m.add_property_map<face_t, double>("f:arges_sdf", 0.0).first;
    auto segment = m.add_property_map<face_t, std::size_t>("f:arges_segment", 0).first;

    CGAL::sdf_values(m, sdf, opt.cone_angle, opt.rays, true);
    lap("sdf");
    const std::size_t k =
        CGAL::segmentation_from_sdf_values(m, sdf, segment, opt.clusters, opt.smoothing_lambda);

    const std::size_t nf = t.face_count();
    std::vector<std::size_t> id(nf);  // per face, its segment
    for (std::size_t f = 0; f < nf; ++f)
      id[f] = segment[face_t(static_cast<mesh_t::size_type>(f))];
    if (opt.min_area_fraction > 0) merge_small_segments(t, k, id);

    // Renumber by decreasing area; ties by first occurrence in face order.
    std::vector<double> area(k, 0.0);
    std::vector<std::size_t> first(k, nf);
    for (std::size_t f = 0; f < nf; ++f) {
      area[id[f]] += t.face_areas[f];
      first[id[f]] = std::min(first[id[f]], f);
    }
    std::vector<std::size_t> order(k);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return area[a] != area[b] ? area[a] > area[b] : first[a] < first[b];
    });
    std::vector<int> label(k, -1);
    int used = 0;
    for (std::size_t i : order)
      if (first[i] < nf) label[i] = used++;  // CGAL numbers only non-empty segments; be safe

    s.labels.resize(nf);
    s.parts.assign(static_cast<std::size_t>(used), {});
    for (int l = 0; l < used; ++l) {
      s.parts[static_cast<std::size_t>(l)].label = l;
      s.parts[static_cast<std::size_t>(l)].kind = l == 0 ? part_kind::core : part_kind::protrusion;
    }
    for (std::size_t f = 0; f < nf; ++f) {
      const int l = label[id[f]];
      s.labels[f] = l;
      auto& p = s.parts[static_cast<std::size_t>(l)];
      ++p.faces;
      p.area_fraction += t.face_areas[f] / t.area;
    }
    lap("segmentation");
    return s;
  }

 private:
  // Merges the segments (ids < k) under min_area_fraction of the area, smallest first (ties:
  // lower id), each into the neighbour it shares the longest border with (ties: lower id).
  void merge_small_segments(const topology& t, std::size_t k, std::vector<std::size_t>& id) const {
    std::vector<double> area(k, 0.0);
    for (std::size_t f = 0; f < id.size(); ++f) area[id[f]] += t.face_areas[f];
    const double floor = opt.min_area_fraction * t.area;
    std::size_t alive = 0;
    for (double a : area) alive += a > 0;
    while (alive > 1) {
      std::size_t small = k;
      for (std::size_t i = 0; i < k; ++i)
        if (area[i] > 0 && area[i] < floor && (small == k || area[i] < area[small])) small = i;
      if (small == k) return;
      std::vector<double> border(k, 0.0);
      for (std::size_t e = 0; e < t.edge_count(); ++e) {
        const auto a = id[static_cast<std::size_t>(t.edge_faces[e][0])];
        const auto b = id[static_cast<std::size_t>(t.edge_faces[e][1])];
        if (a == small && b != small) border[b] += t.edge_length[e];
        if (b == small && a != small) border[a] += t.edge_length[e];
      }
      const auto into = static_cast<std::size_t>(
          std::max_element(border.begin(), border.end()) - border.begin());
      for (auto& x : id)
        if (x == small) x = into;
      area[into] += area[small];
      area[small] = 0;
      --alive;
    }
  }
};

static_assert(segmentation_policy<sdf_segmenter>);

}  // namespace arges
