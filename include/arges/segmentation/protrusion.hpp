// arges/segmentation/protrusion.hpp: the protrusion function of the paper (section 3.1.1,
// eq. 1), low at the centre of an object and high at the tips of its protrusions:
//
//   pf(v) = integral over the surface S of g(v, p) dS  ~  sum over vertices p of g(v, p) area(p)
//
// g is the Dijkstra geodesic (geodesic/dijkstra.hpp), area(p) the barycentric vertex area.
// pf has units of area x length: divide by area^(3/2) to compare objects of different sizes.
//
// Two policies with the same interface (a `protrusion_policy`):
//   - `exact`: every vertex is a source, O(V) Dijkstra runs, parallel over sources (oneTBB);
//     the reference.
//   - `sampled`: Hilaga et al. (SIGGRAPH 2001): B base vertices by farthest-point sampling,
//     each weighted by the area of its geodesic Voronoi cell; B Dijkstra runs. Why the default
//     B: docs/method.md#9-choices-where-the-paper-is-silent.
// Definitions: protrusion.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <concepts>
#include <string_view>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/topology.hpp"
#include "arges/parameters.hpp"

namespace arges {

/// A stage that computes one protrusion value per vertex.
template <class P>
concept protrusion_policy = requires(const P& p, const topology& t) {
  { p(t) } -> std::convertible_to<std::vector<double>>;
};

namespace protrusion {

/// pf by all-pairs Dijkstra. Cost: V searches, parallel over sources; the sum for each vertex
/// is taken in source order, so the result does not depend on the thread count.
struct exact {
  static constexpr std::string_view name = "exact";  // in `segmenter::parameters()`
  struct options {
    template <class Self, class Visit>
    static void fields(Self&, Visit&&) {}
  };
  options opt{};

  std::vector<double> operator()(const topology& t) const;
};

/// pf from B farthest-point samples (Hilaga et al. 2001), each weighted by the area of its
/// geodesic Voronoi cell. The first sample is the vertex farthest (Euclidean) from the
/// area-weighted centroid, ties to the smaller index_t, so the samples follow the geometry and
/// not the vertex numbering.
struct sampled {
  static constexpr std::string_view name = "sampled";  // in `segmenter::parameters()`
  struct options {
    int base_vertices = 64;  // B (docs/method.md, section 9)
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("base_vertices", o.base_vertices,
            option_spec{.range = {1, 1024},
                        .help = "the protrusion function samples (Hilaga et al.)"});
    }
  };
  options opt{};

  std::vector<double> operator()(const topology& t) const;
};

}  // namespace protrusion

static_assert(protrusion_policy<protrusion::exact>);
static_assert(protrusion_policy<protrusion::sampled>);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/protrusion.ipp"
#endif
