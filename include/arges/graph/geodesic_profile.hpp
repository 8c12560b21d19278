// arges/graph/geodesic_profile.hpp: part attributes that do not change with pose: a part's
// size, its length and its area profile along the geodesic distance from its base.
//
// MPEG-7 and CRSP describe a part by its extrinsic shape: a bent knee, an arm held up, a tail
// curled change them as much as another shape would. The values here are intrinsic, functions
// of lengths measured on the surface, which bending a limb without stretching it leaves alone:
//   u[0]     = w_area * a / A                  relative area (a the part's own faces, caps
//                                              excluded; A the object's)
//   u[1]     = w_length * L / sqrt(A)          length: the largest geodesic distance from the
//                                              part's base (its boundary loops) to its vertices
//   u[2 + k] = a_k / a, k < K                  the area profile: a_k the area whose distance
//                                              to the base lies in [k L / K, (k + 1) L / K)
// A cylinder has an even profile, a cone a falling one, a limb ending in a hand or a head on a
// neck a rising one. The core's base is every loop it has. A part without a loop (a core with
// no protrusion) has no base: its length is 0 and its profile all in band 0.
// Geodesic distance: Dijkstra along the part's edges from every vertex of its loops (exact on
// the edge graph, an overestimate of at most about 8% on the surface of a regular mesh, the
// same for every part). A vertex carries a third of the area of each of its faces.
// Compared with the L1 norm (`norm_type`); delete nodes are the zero vector, no binary
// attributes. w_area = w_length = 1 by default: each is then worth, at most, what a whole
// profile is (the profile sums to 1); both are options.
// Not from the paper: the paper's attributes are MPEG-7 and CRSP.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "arges/error.hpp"
#include "arges/graph/arg.hpp"
#include "arges/graph/part_geometry.hpp"
#include "arges/math/norms.hpp"
#include "arges/parameters.hpp"

namespace arges::attributes {

namespace detail {

// Geodesic distances along the edges of the surface triangles tris[0 .. surface) of a part
// with `n` vertices, from every vertex of the cap triangles tris[surface ..) that is not a
// cap centroid (index >= first_centroid): the base. Unreached vertices keep +infinity.
inline std::vector<double> distances_from_base(const std::vector<Eigen::Vector3d>& p,
                                               const std::vector<std::array<index_t, 3>>& tris,
                                               std::size_t surface, std::size_t first_centroid) {
  const std::size_t n = first_centroid;
  // The edge graph in CSR form, each undirected edge in both directions.
  std::vector<std::pair<index_t, index_t>> arcs;
  arcs.reserve(6 * surface);
  for (std::size_t f = 0; f < surface; ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = tris[f][static_cast<std::size_t>(k)];
      const index_t b = tris[f][static_cast<std::size_t>((k + 1) % 3)];
      arcs.emplace_back(a, b);
      arcs.emplace_back(b, a);
    }
  std::sort(arcs.begin(), arcs.end());
  arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
  std::vector<std::size_t> start(n + 1, 0);
  for (const auto& [a, b] : arcs) ++start[a + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];

  constexpr double unreached = std::numeric_limits<double>::infinity();
  std::vector<double> d(n, unreached);
  using entry = std::pair<double, index_t>;  // ties broken by index: deterministic
  std::priority_queue<entry, std::vector<entry>, std::greater<>> heap;
  for (std::size_t f = surface; f < tris.size(); ++f)
    for (const index_t v : tris[f])
      if (static_cast<std::size_t>(v) < first_centroid && d[v] != 0) {
        d[v] = 0;
        heap.emplace(0.0, v);
      }
  while (!heap.empty()) {
    const auto [dv, v] = heap.top();
    heap.pop();
    if (dv > d[v]) continue;
    for (std::size_t e = start[v]; e < start[v + 1]; ++e) {
      const index_t w = arcs[e].second;
      const double dw = dv + (p[w] - p[v]).norm();
      if (dw < d[w]) {
        d[w] = dw;
        heap.emplace(dw, w);
      }
    }
  }
  return d;
}

}  // namespace detail

/// The geodesic profile attribute policy (an `attribute_policy`, graph/build_arg.hpp): unary a
/// `std::vector<double>` of 2 + `bands` values, no binary attributes, the L1 norm.
struct geodesic_profile {
  using unary_type = std::vector<double>;
  using binary_type = no_binary;
  using norm_type = norm::l1;
  static constexpr std::string_view name = "profile";

  struct options {
    int bands = 8;               // K, the profile's bands along the length
    double area_weight = 1.0;    // w_area
    double length_weight = 1.0;  // w_length
    /// The fields by name (parameters.hpp).
    template <class Self, class Visit>
    static void fields(Self& o, Visit&& visit) {
      visit(
          "bands", o.bands,
          option_spec{.range = {1, 256}, .help = "K, the profile's bands along the part's length"});
      visit("area_weight", o.area_weight,
            option_spec{.range = {0, 1e6}, .help = "w_area, the weight of the part's area"});
      visit("length_weight", o.length_weight,
            option_spec{.range = {0, 1e6}, .help = "w_length, the weight of the part's length"});
    }
  };
  options opt{};

  std::string parameters() const { return parameters_of(opt); }
  /// The policy whose `parameters()` are `text` (keys absent keep their defaults). Throws
  /// `invalid_argument` naming a key that is not an option or a value that does not read.
  static geodesic_profile from_parameters(std::string_view text) {
    return {options_from<options>(text, "profile")};
  }

  std::size_t descriptor_size() const { return 2 + static_cast<std::size_t>(opt.bands); }
  unary_type delete_unary() const { return unary_type(descriptor_size(), 0.0); }

  unary_type unary(const part_geometry& part, const object_geometry& object) const {
    check_options(opt, "profile");
    unary_type u(descriptor_size(), 0.0);
    if (!(object.area > 0) || !(part.area > 0)) return u;
    const std::size_t n = part.positions.size() - part.loop_count;
    const auto d =
        detail::distances_from_base(part.positions, part.triangles, part.surface_triangles, n);
    double length = 0;
    for (const double x : d)
      if (std::isfinite(x)) length = std::max(length, x);
    u[0] = opt.area_weight * part.area / object.area;
    u[1] = opt.length_weight * length / std::sqrt(object.area);
    const auto bands = static_cast<std::size_t>(opt.bands);
    for (std::size_t f = 0; f < part.surface_triangles; ++f) {
      const auto& t = part.triangles[f];
      const auto& p = part.positions;
      const double third = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]).norm() / 6.0;
      for (const index_t v : t) {
        // A vertex no base reaches (a part without loops, or a piece cut off from its base)
        // counts in band 0, as the whole of a part without a base does.
        const double x = length > 0 && std::isfinite(d[v]) ? d[v] / length : 0.0;
        const std::size_t k = std::min(bands - 1, static_cast<std::size_t>(x * double(bands)));
        u[2 + k] += third / part.area;
      }
    }
    return u;
  }

  binary_type binary(const part_geometry&, const part_geometry&, const object_geometry&) const {
    return {};
  }
};

}  // namespace arges::attributes
