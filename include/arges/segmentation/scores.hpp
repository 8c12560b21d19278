// arges/segmentation/scores.hpp: the segmentation scores of the Princeton Segmentation Benchmark
// (Chen, Golovinskiy and Funkhouser, "A Benchmark for 3D Mesh Segmentation", SIGGRAPH 2009),
// computed as the benchmark's own evaluator does (the benchmark folder's README.md, "How the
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
// With these choices the benchmark's published human-versus-human scores are reproduced
// (tests/test_cgal_segmentation.cpp, run by scripts/test; docs/results.md).
//
// Labels are any integers (they are compacted internally); one per face, in face order.
// Definitions: scores.ipp (compiled.hpp: header-only, or compiled once).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "arges/compiled.hpp"
#include "arges/error.hpp"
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
int compact_labels(std::span<const int> labels, std::vector<int>& out);

// The vertices of the edges whose two faces carry different labels, ascending.
std::vector<index_t> cut_vertices(const topology& t, std::span<const int> labels);

// Mean distance of the surface from its area-weighted centroid, over face centroids.
double average_radius(const topology& t);

// A labelling prepared once for scoring against several others: compact labels, segment
// sizes (faces and area), cut vertices and the edge distance from them (empty without a cut).
struct prepared_labels {
  std::vector<int> label;
  std::vector<std::int64_t> count;
  std::vector<index_t> cut;
  std::vector<double> cut_distance;
};

prepared_labels prepare_labels(const topology& t, std::span<const int> labels, const char* what);

inline double choose2(std::int64_t n) {
  return 0.5 * static_cast<double>(n) * static_cast<double>(n - 1);
}

// Scores of prepared s1 against prepared s2; `radius` = average_radius(t).
segmentation_scores score_prepared(const topology& t, const prepared_labels& s1,
                                   const prepared_labels& s2, double radius);

}  // namespace detail

/// Scores `test` against `reference` on the mesh of `t` (one label per face, in face order, any
/// integer values). Throws `invalid_argument` when a labelling does not have one label per face.
/// Cost: O(F log F) plus two Dijkstra runs over the vertex graph (Cut Discrepancy).
segmentation_scores score_segmentation(const topology& t, std::span<const int> test,
                                       std::span<const int> reference);

/// The mean of each score over `scores`; the Cut Discrepancy is the mean over the scores that
/// have one and empty when none has (an undefined CD is left out, not counted as 0). Used at
/// every level of the benchmark's averaging: over the human segmentations of a mesh, then over
/// the meshes of a class, then over all meshes. Empty input gives all zeros and no CD.
segmentation_scores mean_scores(std::span<const segmentation_scores> scores);

/// Scores `test` against each of `references` (the human segmentations of one mesh) and returns
/// their mean (`mean_scores`): the per-mesh figure of the benchmark. Throws like
/// `score_segmentation`; `references` must not be empty.
segmentation_scores score_against_references(const topology& t, std::span<const int> test,
                                             std::span<const std::vector<int>> references);

/// The benchmark's human-versus-human figure for one mesh: for each labelling K of `labellings`,
/// the mean of its scores (as the test) against every other labelling (as the reference); then
/// the mean over K (`mean_scores` at both levels). Returns the per-K means; their `mean_scores`
/// is the mesh's figure. Each labelling's cut distances are computed once (F Dijkstra runs for F
/// labellings, not F^2). Needs at least two labellings.
std::vector<segmentation_scores> score_against_each_other(
    const topology& t, std::span<const std::vector<int>> labellings);

}  // namespace arges

#ifndef ARGES_COMPILED
#include "arges/segmentation/scores.ipp"
#endif
