// arges/segmentation/scores.hpp: the segmentation scores of the Princeton Segmentation Benchmark
// (Chen, Golovinskiy and Funkhouser, "A Benchmark for 3D Mesh Segmentation", SIGGRAPH 2009),
// computed as the benchmark's own evaluator does (../shared/data/psb/README.md, "How the
// benchmark's own evaluator computes its measures"), quirks included. Lower is better for all.
//
// s1 = `test` (the labels under test), s2 = `reference` (one human segmentation), N faces:
//   - Rand Index error 1 - RI from the contingency table n_ij of face counts (not areas):
//     (sum_i C(a_i, 2) + sum_j C(b_j, 2) - 2 sum_ij C(n_ij, 2)) / C(N, 2). We divide by the exact
//     C(N, 2) = N (N - 1) / 2 in floating point, not by the original's N * ((N - 1) / 2) with
//     integer division, which is smaller by a factor (N - 2) / (N - 1) for even N: the original's
//     error is larger by 1 / (N - 2), under 4e-4 relative on the PSB (2,682 faces or more).
//   - Hamming distance, area-weighted: Rm = (A - sum over s2's segments of the largest area it
//     shares with one segment of s1) / A (missing rate), Rf = the same from s1's side (false
//     alarm rate), HD = (Rm + Rf) / 2.
//   - Consistency errors by face counts: E12(f) = 1 - |R1 n R2| / |R1|, E21(f) likewise over
//     |R2|; GCE = min(sum E12, sum E21) / N, LCE = sum min(E12, E21) / N.
//   - Cut Discrepancy: cut edges join two faces of different labels, their endpoints are the cut
//     vertices; multi-source Dijkstra along edges (edge length) from each labelling's cut
//     vertices, read at the other's; CD = the mean of all these distances pooled over both
//     directions, divided by the average radius. The average radius is discretised over faces:
//     sum_f area_f |centroid_f - c| / area, c the area-weighted centroid of the surface, not
//     over vertices. No value when either labelling has no cut (a single segment).
// With these choices the README's human-versus-human row over all 380 meshes is reproduced to
// its three decimals (tests/test_cgal_psb_scores.cpp, run by scripts/test).
//
// Labels are any integers (they are compacted internally); one per face, in face order.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "arges/error.hpp"
#include "arges/geodesic/dijkstra.hpp"
#include "arges/mesh/topology.hpp"

namespace arges {

/// The scores of one labelling against one reference; all lower is better, all but
/// `cut_discrepancy` in [0, 1]. `cut_discrepancy` is in units of the mesh's average radius and
/// empty when either labelling has no cut.
struct segmentation_scores {
  double rand_index = 0;  // the error 1 - RI
  double hamming = 0;     // (hamming_rm + hamming_rf) / 2
  double hamming_rm = 0;  // missing rate
  double hamming_rf = 0;  // false alarm rate
  double gce = 0;
  double lce = 0;
  std::optional<double> cut_discrepancy;
};

namespace detail {

// Labels renumbered 0..k-1 in increasing order of value; returns k.
inline int compact_labels(std::span<const int> labels, std::vector<int>& out) {
  std::vector<int> values(labels.begin(), labels.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  out.resize(labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f)
    out[f] = static_cast<int>(std::lower_bound(values.begin(), values.end(), labels[f]) -
                              values.begin());
  return static_cast<int>(values.size());
}

// The vertices of the edges whose two faces carry different labels, ascending.
inline std::vector<index_t> cut_vertices(const topology& t, std::span<const int> labels) {
  std::vector<char> on_cut(t.vertex_count(), 0);
  for (std::size_t e = 0; e < t.edge_count(); ++e) {
    const auto [f0, f1] = t.edge_faces[e];
    if (labels[static_cast<std::size_t>(f0)] != labels[static_cast<std::size_t>(f1)])
      for (index_t v : t.edge_vertices[e]) on_cut[static_cast<std::size_t>(v)] = 1;
  }
  std::vector<index_t> cut;
  for (std::size_t v = 0; v < on_cut.size(); ++v)
    if (on_cut[v]) cut.push_back(static_cast<index_t>(v));
  return cut;
}

// Mean distance of the surface from its area-weighted centroid, over face centroids.
inline double average_radius(const topology& t) {
  const Eigen::Vector3d c = t.centroid();
  double sum = 0;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    const Eigen::Vector3d m = (t.positions[static_cast<std::size_t>(q[0])] +
                               t.positions[static_cast<std::size_t>(q[1])] +
                               t.positions[static_cast<std::size_t>(q[2])]) / 3.0;
    sum += t.face_areas[f] * (m - c).norm();
  }
  return sum / t.area;
}

// A labelling prepared once for scoring against several others: compact labels, segment
// sizes (faces and area), cut vertices and the edge distance from them (empty without a cut).
struct prepared_labels {
  std::vector<int> label;
  std::vector<std::int64_t> count;
  std::vector<index_t> cut;
  std::vector<double> cut_distance;
};

inline prepared_labels prepare_labels(const topology& t, std::span<const int> labels,
                                      const char* what) {
  if (labels.size() != t.face_count())
    throw invalid_argument(std::string("score_segmentation: ") + what + " has " +
                           std::to_string(labels.size()) + " labels for " +
                           std::to_string(t.face_count()) + " faces");
  prepared_labels p;
  const int k = compact_labels(labels, p.label);
  p.count.assign(static_cast<std::size_t>(k), 0);
  for (int l : p.label) ++p.count[static_cast<std::size_t>(l)];
  p.cut = cut_vertices(t, p.label);
  if (!p.cut.empty()) p.cut_distance = geodesic_distances(t, p.cut);
  return p;
}

inline double choose2(std::int64_t n) {
  return 0.5 * static_cast<double>(n) * static_cast<double>(n - 1);
}

// Scores of prepared s1 against prepared s2; `radius` = average_radius(t).
inline segmentation_scores score_prepared(const topology& t, const prepared_labels& s1,
                                          const prepared_labels& s2, double radius) {
  const std::size_t n = t.face_count();
  const auto k2 = static_cast<std::int64_t>(s2.count.size());
  // Sparse contingency table: the cells (i, j) that occur, keyed i * k2 + j, sorted.
  std::vector<std::int64_t> key(n);
  for (std::size_t f = 0; f < n; ++f) key[f] = s1.label[f] * k2 + s2.label[f];
  std::vector<std::int64_t> cells = key;
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  std::vector<std::int64_t> cell_count(cells.size(), 0);
  std::vector<double> cell_area(cells.size(), 0.0);
  for (std::size_t f = 0; f < n; ++f) {
    const auto c = static_cast<std::size_t>(std::lower_bound(cells.begin(), cells.end(), key[f]) -
                                            cells.begin());
    ++cell_count[c];
    cell_area[c] += t.face_areas[f];
  }

  segmentation_scores s;
  const double pairs = choose2(static_cast<std::int64_t>(n));
  double disagree = 0;
  for (auto a : s1.count) disagree += choose2(a);
  for (auto b : s2.count) disagree += choose2(b);
  for (auto c : cell_count) disagree -= 2 * choose2(c);
  s.rand_index = pairs > 0 ? disagree / pairs : 0.0;

  // Largest shared area of each segment of s1 (rows) and of s2 (columns).
  std::vector<double> best1(s1.count.size(), 0.0), best2(s2.count.size(), 0.0);
  double e12 = 0, e21 = 0, local = 0;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto i = static_cast<std::size_t>(cells[c] / k2);
    const auto j = static_cast<std::size_t>(cells[c] % k2);
    best1[i] = std::max(best1[i], cell_area[c]);
    best2[j] = std::max(best2[j], cell_area[c]);
    const auto m = static_cast<double>(cell_count[c]);
    const double a12 = 1 - m / static_cast<double>(s1.count[i]);
    const double a21 = 1 - m / static_cast<double>(s2.count[j]);
    e12 += m * a12;
    e21 += m * a21;
    local += m * std::min(a12, a21);
  }
  double matched1 = 0, matched2 = 0;
  for (double a : best1) matched1 += a;
  for (double a : best2) matched2 += a;
  s.hamming_rm = std::max(0.0, (t.area - matched2) / t.area);
  s.hamming_rf = std::max(0.0, (t.area - matched1) / t.area);
  s.hamming = (s.hamming_rm + s.hamming_rf) / 2;
  s.gce = std::min(e12, e21) / static_cast<double>(n);
  s.lce = local / static_cast<double>(n);

  if (!s1.cut.empty() && !s2.cut.empty()) {
    double sum = 0;
    for (index_t v : s1.cut) sum += s2.cut_distance[static_cast<std::size_t>(v)];
    for (index_t v : s2.cut) sum += s1.cut_distance[static_cast<std::size_t>(v)];
    s.cut_discrepancy = sum / static_cast<double>(s1.cut.size() + s2.cut.size()) / radius;
  }
  return s;
}

}  // namespace detail

/// Scores `test` against `reference` on the mesh of `t` (one label per face, in face order, any
/// integer values). Throws `invalid_argument` when a labelling does not have one label per face.
/// Cost: O(F log F) plus two Dijkstra runs over the vertex graph (Cut Discrepancy).
inline segmentation_scores score_segmentation(const topology& t, std::span<const int> test,
                                              std::span<const int> reference) {
  const auto s1 = detail::prepare_labels(t, test, "test");
  const auto s2 = detail::prepare_labels(t, reference, "reference");
  return detail::score_prepared(t, s1, s2, detail::average_radius(t));
}

/// The mean of each score over `scores`; the Cut Discrepancy is the mean over the scores that
/// have one and empty when none has (an undefined CD is left out, not counted as 0). Used at
/// every level of the benchmark's averaging: over the human segmentations of a mesh, then over
/// the meshes of a class, then over all meshes. Empty input gives all zeros and no CD.
inline segmentation_scores mean_scores(std::span<const segmentation_scores> scores) {
  segmentation_scores m;
  if (scores.empty()) return m;
  double cd = 0;
  std::size_t with_cd = 0;
  for (const auto& s : scores) {
    m.rand_index += s.rand_index;
    m.hamming += s.hamming;
    m.hamming_rm += s.hamming_rm;
    m.hamming_rf += s.hamming_rf;
    m.gce += s.gce;
    m.lce += s.lce;
    if (s.cut_discrepancy) {
      cd += *s.cut_discrepancy;
      ++with_cd;
    }
  }
  const auto k = static_cast<double>(scores.size());
  m.rand_index /= k;
  m.hamming /= k;
  m.hamming_rm /= k;
  m.hamming_rf /= k;
  m.gce /= k;
  m.lce /= k;
  if (with_cd > 0) m.cut_discrepancy = cd / static_cast<double>(with_cd);
  return m;
}

/// Scores `test` against each of `references` (the human segmentations of one mesh) and returns
/// their mean (`mean_scores`): the per-mesh figure of the benchmark. Throws like
/// `score_segmentation`; `references` must not be empty.
inline segmentation_scores score_against_references(const topology& t, std::span<const int> test,
                                                    std::span<const std::vector<int>> references) {
  if (references.empty()) throw invalid_argument("score_against_references: no reference");
  const double radius = detail::average_radius(t);
  const auto s1 = detail::prepare_labels(t, test, "test");
  std::vector<segmentation_scores> each;
  for (const auto& r : references) {
    const auto s2 = detail::prepare_labels(t, r, "reference");
    each.push_back(detail::score_prepared(t, s1, s2, radius));
  }
  return mean_scores(each);
}

/// The benchmark's human-versus-human figure for one mesh: for each labelling K of `labellings`,
/// the mean of its scores (as the test) against every other labelling (as the reference); then
/// the mean over K (`mean_scores` at both levels). Returns the per-K means; their `mean_scores`
/// is the mesh's figure. Each labelling's cut distances are computed once (F Dijkstra runs for F
/// labellings, not F^2). Needs at least two labellings.
inline std::vector<segmentation_scores> score_against_each_other(
    const topology& t, std::span<const std::vector<int>> labellings) {
  if (labellings.size() < 2)
    throw invalid_argument("score_against_each_other: needs two labellings or more, got " +
                           std::to_string(labellings.size()));
  const double radius = detail::average_radius(t);
  std::vector<detail::prepared_labels> prepared;
  for (std::size_t k = 0; k < labellings.size(); ++k)
    prepared.push_back(detail::prepare_labels(t, labellings[k], "labelling"));
  std::vector<segmentation_scores> result;
  std::vector<segmentation_scores> each;
  for (std::size_t k = 0; k < prepared.size(); ++k) {
    each.clear();
    for (std::size_t l = 0; l < prepared.size(); ++l)
      if (l != k) each.push_back(detail::score_prepared(t, prepared[k], prepared[l], radius));
    result.push_back(mean_scores(each));
  }
  return result;
}

}  // namespace arges
