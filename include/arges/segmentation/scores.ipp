// arges/segmentation/scores.ipp: the definitions of scores.hpp. Included by scores.hpp when
// header-only, by src/compiled.cpp otherwise (compiled.hpp).
#pragma once

#include <algorithm>
#include <cmath>

#include "arges/geodesic/dijkstra.hpp"
#include "arges/segmentation/scores.hpp"

namespace arges {

namespace detail {

ARGES_INLINE int compact_labels(std::span<const int> labels, std::vector<int>& out) {
  std::vector<int> values(labels.begin(), labels.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  out.resize(labels.size());
  for (std::size_t f = 0; f < labels.size(); ++f)
    out[f] = static_cast<int>(std::lower_bound(values.begin(), values.end(), labels[f]) -
                              values.begin());
  return static_cast<int>(values.size());
}

ARGES_INLINE std::vector<index_t> cut_vertices(const topology& t, std::span<const int> labels) {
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

ARGES_INLINE double average_radius(const topology& t) {
  const Eigen::Vector3d c = t.centroid();
  double sum = 0;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    const Eigen::Vector3d m =
        (t.positions[static_cast<std::size_t>(q[0])] + t.positions[static_cast<std::size_t>(q[1])] +
         t.positions[static_cast<std::size_t>(q[2])]) /
        3.0;
    sum += t.face_areas[f] * (m - c).norm();
  }
  return sum / t.area;
}

ARGES_INLINE prepared_labels prepare_labels(const topology& t, std::span<const int> labels,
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

ARGES_INLINE segmentation_scores score_prepared(const topology& t, const prepared_labels& s1,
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

ARGES_INLINE segmentation_scores score_segmentation(const topology& t, std::span<const int> test,
                                                    std::span<const int> reference) {
  const auto s1 = detail::prepare_labels(t, test, "test");
  const auto s2 = detail::prepare_labels(t, reference, "reference");
  return detail::score_prepared(t, s1, s2, detail::average_radius(t));
}

ARGES_INLINE segmentation_scores mean_scores(std::span<const segmentation_scores> scores) {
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

ARGES_INLINE segmentation_scores score_against_references(
    const topology& t, std::span<const int> test, std::span<const std::vector<int>> references) {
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

ARGES_INLINE std::vector<segmentation_scores> score_against_each_other(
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
