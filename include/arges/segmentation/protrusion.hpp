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
//     each weighted by the area of its geodesic Voronoi cell; B Dijkstra runs. The default B
//     comes from the error table in the README (sampled against exact on PSB meshes).
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <concepts>
#include <string_view>
#include <vector>

#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/topology.hpp"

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

  std::vector<double> operator()(const topology& t) const {
    const auto n = static_cast<index_t>(t.vertex_count());
    std::vector<double> pf(n, 0.0);
    // pf(v) = sum_p g(v, p) a(p) = sum_p g(p, v) a(p): row v of the symmetric distance matrix,
    // so each task computes its own vertices' values from their own searches.
    tbb::parallel_for(
        tbb::blocked_range<index_t>(0, n, 16), [&](const tbb::blocked_range<index_t>& r) {
          dijkstra_search<> search(t);
          for (index_t v = r.begin(); v != r.end(); ++v) {
            search.run(v);
            double sum = 0;
            for (index_t p = 0; p < n; ++p) sum += search.distance(p) * t.vertex_areas[p];
            pf[v] = sum;
          }
        });
    return pf;
  }
};

/// pf from B farthest-point samples (Hilaga et al. 2001), each weighted by the area of its
/// geodesic Voronoi cell. The first sample is the vertex farthest (Euclidean) from the
/// area-weighted centroid, ties to the smaller index_t, so the samples follow the geometry and
/// not the vertex numbering.
struct sampled {
  static constexpr std::string_view name = "sampled";  // in `segmenter::parameters()`
  struct options {
    int base_vertices = 64;  // B; chosen from the sampled-vs-exact error table (README)
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit("B", o.base_vertices);
    }
  };
  options opt{};

  std::vector<double> operator()(const topology& t) const {
    const auto n = static_cast<index_t>(t.vertex_count());
    const int b_count = std::clamp(opt.base_vertices, 1, static_cast<int>(n));
    const Eigen::Vector3d c = t.centroid();
    index_t base = 0;
    for (index_t v = 1; v < n; ++v)
      if ((t.positions[v] - c).squaredNorm() > (t.positions[base] - c).squaredNorm()) base = v;

    std::vector<double> nearest(n, unreached);  // distance to the closest base so far
    std::vector<int> cell(n, -1);               // which base that is
    std::vector<std::vector<double>> field;     // field[b][v] = g(base b, v)
    field.reserve(b_count);
    dijkstra_search<> search(t);
    for (int b = 0; b < b_count; ++b) {
      search.run(base);
      field.push_back(search.distances());
      const auto& d = field.back();
      index_t next = 0;
      for (index_t v = 0; v < n; ++v) {
        if (d[v] < nearest[v]) {
          nearest[v] = d[v];
          cell[v] = b;
        }
        if (nearest[v] > nearest[next]) next = v;
      }
      base = next;
    }
    std::vector<double> weight(b_count, 0.0);
    for (index_t v = 0; v < n; ++v) weight[cell[v]] += t.vertex_areas[v];
    std::vector<double> pf(n, 0.0);
    for (int b = 0; b < b_count; ++b)
      for (index_t v = 0; v < n; ++v) pf[v] += weight[b] * field[b][v];
    return pf;
  }
};

}  // namespace protrusion

static_assert(protrusion_policy<protrusion::exact>);
static_assert(protrusion_policy<protrusion::sampled>);

}  // namespace arges
