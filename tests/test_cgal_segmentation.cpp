// Tests of the segmentation (include/arges/segmentation; paper, section 3.1, and the merge tree
// of merge_tree.hpp) on generated creatures with known parts, and of its scores on the
// Princeton Segmentation Benchmark itself: each human segmentation scored against the other
// humans of its mesh must reproduce the human row of the benchmark folder's README.md. The PSB
// cases skip when ARGES_PSB_DIR is empty; the run over all 380 meshes reads and scores (it does
// not segment): about a minute on one core, so it runs with the others.
#include <doctest/doctest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <tbb/global_control.h>

#include <arges/arges.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/cgal/surface_mesh.hpp>
#include <arges/geodesic/dijkstra.hpp>
#include <arges/geodesic/iso_contour.hpp>
#include <arges/mesh/eigen_mesh.hpp>
#include <arges/segmentation/merge_tree.hpp>
#include <arges/segmentation/merge_tree/core_handles.hpp>
#include <arges/segmentation/merge_tree/cut_crease.hpp>
#include <arges/segmentation/merge_tree/thin_wall.hpp>
#include <arges/segmentation/refine.hpp>
#include <arges/segmentation/scores.hpp>
#include <arges/segmentation/seg_file.hpp>
#include <arges/segmentation/segment.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <numbers>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "creature_cases.hpp"
#include "shapes.hpp"
#include "skip.hpp"

using namespace arges;

namespace {

// Share of the faces whose label matches the ground truth after mapping each found part to
// the ground-truth part it overlaps most (best overlap, as a person would compare them).
double agreement(std::span<const int> found, std::span<const int> truth) {
  std::map<std::pair<int, int>, std::size_t> overlap;
  for (std::size_t f = 0; f < found.size(); ++f) ++overlap[{found[f], truth[f]}];
  std::map<int, std::pair<std::size_t, int>> best;  // found label -> (count, truth label)
  for (const auto& [key, count] : overlap)
    if (count > best[key.first].first) best[key.first] = {count, key.second};
  std::size_t right = 0;
  for (std::size_t f = 0; f < found.size(); ++f) right += best[found[f]].second == truth[f];
  return static_cast<double>(right) / static_cast<double>(found.size());
}

creature_options pose(int limbs, double bend, unsigned seed) {
  creature_options o;
  o.limbs = limbs;
  o.bend = bend;
  o.jitter = 0.15;
  o.seed = seed;
  o.vertices = 3000;
  return o;
}

// A capsule of radius 1 along z, tip pole (vertex 0) at z = 1, with a circumferential groove
// (a Gaussian dip of the radius, `depth` deep and `width` wide) centred at z = groove_z. Rings of
// `around` vertices every `step` along the profile, quads split the same way in every ring, so
// the mesh maps onto itself under a turn of 2 pi / around: Dijkstra distances from the tip are
// constant on each ring and every iso-contour of them is one ring of crossed edges.
eigen_mesh grooved_capsule(double groove_z, double depth, double width, double length = 12,
                           double step = 0.05, int around = 48) {
  std::vector<std::pair<double, double>> rings;  // (radius, z)
  const int cap = static_cast<int>(std::lround(std::numbers::pi / 2 / step));
  for (int i = 1; i <= cap; ++i) {
    const double a = i * std::numbers::pi / 2 / cap;
    rings.emplace_back(std::sin(a), std::cos(a));
  }
  for (double z = -step; z > -length + step / 2; z -= step)
    rings.emplace_back(1 - depth * std::exp(-std::pow((z - groove_z) / width, 2)), z);
  for (int i = 0; i < cap; ++i) {
    const double a = i * std::numbers::pi / 2 / cap;
    rings.emplace_back(std::cos(a), -length - std::sin(a));
  }
  const auto n = static_cast<int>(rings.size());
  eigen_mesh m;
  m.V.resize(n * around + 2, 3);
  m.V.row(0) << 0, 0, 1;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < around; ++j) {
      const double phi = 2 * std::numbers::pi * j / around;
      m.V.row(1 + i * around + j) << rings[static_cast<std::size_t>(i)].first * std::cos(phi),
          rings[static_cast<std::size_t>(i)].first * std::sin(phi),
          rings[static_cast<std::size_t>(i)].second;
    }
  const int bottom = n * around + 1;
  m.V.row(bottom) << 0, 0, -length - 1;
  const auto at = [&](int i, int j) { return 1 + i * around + (j % around); };
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j < around; ++j) {
    f.push_back({0, at(0, j), at(0, j + 1)});
    for (int i = 0; i + 1 < n; ++i) {
      f.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      f.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
    f.push_back({at(n - 1, j), bottom, at(n - 1, j + 1)});
  }
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i)
    m.F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  return m;
}

}  // namespace

TEST_CASE("Katz-Tal refinement moves the cut from the iso-contour onto a concave groove") {
  // The contour is an iso-contour of D = 2 g (g: edge-length geodesic distance from the tip) at
  // the level where AvgGeodDist = L; the groove lies inside the fuzzy band [0.9, 1.1] L but
  // 4% of L (about 0.37) from the contour, once beyond it and once before it. The minimum cut
  // must leave the contour for the groove's bottom: every cut edge concave, and on the groove.
  const double groove_z = -8, depth = 0.12, width = 0.3;
  const topology t = make_topology(grooved_capsule(groove_z, depth, width));
  const index_t tip = 0;
  REQUIRE(t.positions[tip].z() == 1);
  dijkstra_search<> search(t);
  search.run(tip);
  const std::vector<double> g = search.distances();
  // The vertex of the groove's bottom ring (the least radius away from the caps).
  index_t groove = -1;
  for (index_t v = 0; v < static_cast<index_t>(t.vertex_count()); ++v)
    if (std::abs(t.positions[v].z() - groove_z) < 0.5 &&
        (groove < 0 || t.positions[v].head<2>().norm() < t.positions[groove].head<2>().norm()))
      groove = v;
  REQUIRE(std::abs(t.positions[groove].z() - groove_z) < 0.05);
  const double groove_dist = g[groove];
  for (double where : {1.04, 0.96}) {  // groove beyond the contour, then before it
    CAPTURE(where);
    const double L = groove_dist / where;
    partition_boundary b;
    b.valid = true;
    b.source = tip;
    b.level = 2 * L;
    b.distance.resize(g.size());
    for (std::size_t v = 0; v < g.size(); ++v) b.distance[v] = 2 * g[v];
    auto loops = iso_contours(t, b.distance, b.level);
    REQUIRE(loops.size() == 1);
    b.contour = std::move(loops[0]);
    double contour_off = 0;  // the unrefined contour's mean distance (along z) to the groove
    for (const auto& p : b.contour.points) contour_off += std::abs(p.z() - groove_z);
    contour_off /= static_cast<double>(b.contour.points.size());
    REQUIRE(contour_off > 0.3);

    const refined_part r = refine::katz_tal{}(t, b);
    REQUIRE(r.valid);
    // AvgGeodDist is read from g, not from D: L, not 2 L.
    CHECK(r.avg_geod_dist == doctest::Approx(L).epsilon(1e-9));
    CHECK(r.fuzzy_faces > 0);
    // The cut: the edges between a refined face and one that is not.
    std::vector<char> in(t.face_count(), 0);
    for (index_t f : r.faces) in[static_cast<std::size_t>(f)] = 1;
    std::vector<index_t> cut;
    for (std::size_t e = 0; e < t.edge_count(); ++e)
      if (in[static_cast<std::size_t>(t.edge_faces[e][0])] !=
          in[static_cast<std::size_t>(t.edge_faces[e][1])])
        cut.push_back(static_cast<index_t>(e));
    REQUIRE(!cut.empty());
    double dihedral = 0, cut_off = 0;
    std::size_t convex = 0;
    for (index_t e : cut) {
      dihedral += t.edge_dihedral[e];
      convex += t.edge_dihedral[e] >= 0;
      const auto [u, v] = t.edge_vertices[e];
      cut_off += std::abs((t.positions[u].z() + t.positions[v].z()) / 2 - groove_z);
    }
    dihedral /= static_cast<double>(cut.size());
    cut_off /= static_cast<double>(cut.size());
    MESSAGE("groove at ", where, " L: contour ", contour_off, " from the groove, cut ", cut_off,
            " (", cut.size(), " edges, mean dihedral ", dihedral, ")");
    CHECK(dihedral < 0);  // concave on average ...
    CHECK(convex == 0);   // ... and every one of them
    CHECK(cut_off < 0.25 * contour_off);
    CHECK(cut_off < 0.051);  // within one ring of the groove's bottom
    // One closed ring around the limb: as many cut edges as vertices on a ring, and the part
    // holds the tip's side of it.
    CHECK(cut.size() == 48);
    std::size_t beyond = 0;  // refined faces with a vertex past the groove's bottom ring
    for (index_t f : r.faces)
      for (index_t v : t.faces[static_cast<std::size_t>(f)]) beyond += t.positions[v].z() < groove_z - 0.06;
    CHECK(beyond == 0);
  }
}

// On a scan's noise every edge is a little concave or convex at random, and the minimum cut
// follows the noise; on the angles of the surface smoothed a few steps it finds the groove.
TEST_CASE("Katz-Tal refinement on a noisy surface finds the groove on smoothed angles") {
  const double groove_z = -8;
  const topology t = make_topology(test::noisy(grooved_capsule(groove_z, 0.12, 0.3), 0.3));
  dijkstra_search<> search(t);
  search.run(0);
  const std::vector<double> g = search.distances();
  // The band [0.9, 1.1] L around the groove's distance from the tip (the mean over the
  // vertices within 0.05 of its bottom), as the refinement of a contour there would take it.
  double groove_dist = 0;
  int count = 0;
  for (index_t v = 0; v < static_cast<index_t>(t.vertex_count()); ++v)
    if (std::abs(t.positions[v].z() - groove_z) < 0.05) {
      groove_dist += g[v];
      ++count;
    }
  REQUIRE(count > 0);
  groove_dist /= count;
  double off[2] = {0, 0};  // the cut's mean distance (along z) to the groove: raw, smoothed
  for (int smoothing : {0, 5}) {
    refine::katz_tal katz;
    katz.opt.smoothing = smoothing;
    const refined_part r =
        katz.cut(t, 0, g, 0.9 * groove_dist, 1.1 * groove_dist, katz.edge_angles(t));
    REQUIRE(r.valid);
    std::vector<char> in(t.face_count(), 0);
    for (index_t f : r.faces) in[static_cast<std::size_t>(f)] = 1;
    std::size_t cut = 0;
    double sum = 0;
    for (std::size_t e = 0; e < t.edge_count(); ++e)
      if (in[static_cast<std::size_t>(t.edge_faces[e][0])] !=
          in[static_cast<std::size_t>(t.edge_faces[e][1])]) {
        const auto [u, v] = t.edge_vertices[e];
        sum += std::abs((t.positions[u].z() + t.positions[v].z()) / 2 - groove_z);
        ++cut;
      }
    REQUIRE(cut > 0);
    off[smoothing > 0] = sum / static_cast<double>(cut);
  }
  MESSAGE("the cut's distance to the groove: ", off[0], " on the mesh's angles, ", off[1],
          " smoothed (the band is ", 0.2 * groove_dist, " wide)");
  CHECK(off[1] < 0.1);  // two rings of the groove's bottom (rings 0.05 apart)
  CHECK(off[0] > off[1]);       // the noise leads the cut on the mesh's own angles astray
  CHECK_THROWS_AS(refine::katz_tal{}.cut(t, 0, g, 1, 2, {}), arges::invalid_argument);
}

TEST_CASE("creatures: every limb found, and 95% of the faces right") {
  for (int limbs = 2; limbs <= 8; ++limbs)
    for (double bend : {0.0, 0.6}) {
      const creature c = make_creature(pose(limbs, bend, static_cast<unsigned>(limbs)));
      const topology t = make_topology(c.mesh);
      const segmentation s = segment_paper(t);
      CAPTURE(limbs);
      CAPTURE(bend);
      CHECK(s.protrusion_count() == static_cast<std::size_t>(limbs));
      CHECK(agreement(s.labels, c.labels) >= 0.95);
    }
}

TEST_CASE("segmentation is invariant under rotation, scale and renumbering") {
  // The same criteria as for the original: every limb, and 95% of the faces right. Labels are
  // not identical bit for bit: renumbering changes which of two equal-cost paths Dijkstra
  // keeps, and rounding differs after a rotation.
  const creature c = make_creature(pose(5, 0.4, 3));
  const segmentation s = segment_paper(make_topology(c.mesh));
  REQUIRE(s.protrusion_count() == 5);
  const segmentation moved = segment_paper(make_topology(test::transformed(c.mesh, 3.0)));
  CHECK(moved.protrusion_count() == 5);
  CHECK(agreement(moved.labels, c.labels) >= 0.95);
  CHECK(agreement(moved.labels, s.labels) >= 0.95);
  std::vector<int> vmap, fmap;
  const segmentation renum = segment_paper(make_topology(test::renumbered(c.mesh, &vmap, &fmap)));
  std::vector<int> back(s.labels.size());
  for (std::size_t f = 0; f < back.size(); ++f) back[f] = renum.labels[fmap[f]];
  CHECK(renum.protrusion_count() == 5);
  CHECK(agreement(back, c.labels) >= 0.95);
  CHECK(agreement(back, s.labels) >= 0.95);
}

TEST_CASE("segmentation is identical on repeated runs and at any thread count") {
  const creature c = make_creature(pose(6, 0.3, 9));
  const topology t = make_topology(c.mesh);
  std::vector<int> first;
  for (int threads : {1, 2, 1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
    const segmentation s = segmenter<protrusion::exact>{}(t);
    if (first.empty()) first = s.labels;
    CHECK(s.labels == first);
  }
}

TEST_CASE("the paper's segmenter is rebuilt from its recorded parameters") {
  segmenter<> a;
  a.protrusion.opt.base_vertices = 96;
  a.salient.opt.group_factor = 0.3;
  a.salient.opt.linkage = salient::grouping::representative;
  a.core.opt.path_fraction = 0.2;
  a.boundary.opt.delta = 1.0 / 3.0;
  a.boundary.opt.steps = 7;
  a.boundary.opt.keep_without_jump = true;
  a.refine.opt.band_high = 1.2;
  a.refine.opt.length_weighted = true;
  const std::string text = a.parameters();
  CHECK(text.rfind("pf=sampled base_vertices=96 ", 0) == 0);
  const segmenter<> b = segmenter<>::from_parameters(text);
  CHECK(b.parameters() == text);
  CHECK(b.boundary.opt.delta == a.boundary.opt.delta);
  CHECK(b.salient.opt.linkage == salient::grouping::representative);
  CHECK(b.refine.opt.length_weighted);
  // Absent keys keep the paper's values; foreign keys, bad values and another pf are errors.
  CHECK(segmenter<>::from_parameters("").parameters() == segmenter<>{}.parameters());
  CHECK_THROWS_AS(segmenter<>::from_parameters(text + " clusters=5"), arges::invalid_argument);
  CHECK_THROWS_AS(segmenter<>::from_parameters("linkage=nearest"), arges::invalid_argument);
  CHECK_THROWS_AS(segmenter<>::from_parameters("steps=1.5"), arges::invalid_argument);
  CHECK_THROWS_AS(segmenter<>::from_parameters("pf=exact"), arges::invalid_argument);
  CHECK(segmenter<protrusion::exact>::from_parameters("pf=exact").parameters().rfind(
            "pf=exact radius_area_factor=", 0) == 0);
}

TEST_CASE("a sphere and an ellipsoid give a core only") {
  eigen_mesh ellipsoid = test::icosphere(4);
  ellipsoid.V.col(0) *= 2.0;
  ellipsoid.V.col(2) *= 0.7;
  for (const eigen_mesh& m : {test::icosphere(4), ellipsoid}) {
    const topology t = make_topology(m);
    const segmentation s = segment_paper(t);
    CHECK(s.protrusion_count() == 0);
    CHECK(s.parts.size() == 1);
    for (int l : s.labels) CHECK(l == 0);
  }
}

TEST_CASE("every face is labelled and parts add up") {
  const creature c = make_creature(pose(4, 0.5, 2));
  const topology t = make_topology(c.mesh);
  const auto before = std::chrono::steady_clock::now();
  const segmentation s = segment_paper(t);
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count();
  REQUIRE(s.labels.size() == t.face_count());
  // The stages in order, each timed from the end of the one before: together no more than the
  // call's wall time (a lap that kept its start would count the earlier stages again), and
  // most of it.
  std::vector<std::string> stages;
  double staged_ms = 0;
  for (const auto& [stage, ms] : s.timings_ms) {
    stages.push_back(stage);
    staged_ms += ms;
  }
  CHECK(stages == std::vector<std::string>{"protrusion", "salient", "core", "boundary", "refine",
                                           "labels"});
  CHECK(staged_ms <= wall_ms);
  CHECK(staged_ms > 0.5 * wall_ms);
  double area = 0;
  std::size_t faces = 0;
  for (const auto& p : s.parts) {
    area += p.area_fraction;
    faces += p.faces;
  }
  CHECK(area == doctest::Approx(1.0));
  CHECK(faces == t.face_count());
  for (int l : s.labels) CHECK((l >= 0 && l < static_cast<int>(s.parts.size())));
}

TEST_CASE("repaired defects segment as the clean mesh does") {
  // Issue 7: a mesh with the defects of real collections, repaired, gives the parts the clean
  // mesh gives (same count, each part's area within 1% of the surface).
  const creature c = make_creature(pose(4, 0.5, 5));
  const segmentation clean = segment_paper(make_topology(c.mesh));
  REQUIRE(clean.protrusion_count() == 4);
  const auto areas = [](const segmentation& s) {
    std::vector<double> a;
    for (const auto& p : s.parts) a.push_back(p.area_fraction);
    std::sort(a.begin() + 1, a.end());
    return a;
  };
  const auto flip = [](eigen_mesh m, Eigen::Index from, Eigen::Index to) {
    for (Eigen::Index f = from; f < to; ++f) std::swap(m.F(f, 1), m.F(f, 2));
    return m;
  };
  eigen_mesh duplicated = c.mesh;
  duplicated.F.conservativeResize(duplicated.F.rows() + 1, 3);
  duplicated.F.row(duplicated.F.rows() - 1) = c.mesh.F.row(7);
  const std::vector<std::pair<const char*, eigen_mesh>> broken = {
      {"one face flipped", flip(c.mesh, 3, 4)},
      {"a third of the faces flipped", flip(c.mesh, 0, c.mesh.F.rows() / 3)},
      {"a duplicated face", duplicated}};
  for (const auto& entry : broken) {
    const char* const defect = entry.first;  // not a structured binding: Clang 14 cannot
    const eigen_mesh& m = entry.second;      // capture one (CAPTURE makes a lambda)
    CAPTURE(defect);
    REQUIRE_THROWS_AS((void)make_topology(m), invalid_mesh);
    const repaired_mesh r = repair(m);
    CHECK(r.report.changed);
    const segmentation s = segment_paper(r.topo);
    CHECK(s.protrusion_count() == clean.protrusion_count());
    const auto a = areas(s), b = areas(clean);
    if (a.size() == b.size())
      for (std::size_t i = 0; i < a.size(); ++i) CHECK(std::abs(a[i] - b[i]) < 0.01);
  }
}

// The merge-tree segmentation (segmentation/merge_tree.hpp): one part per limb, cut at the body.

namespace {

// The merge tree's default segmentation of a creature finds its `limbs` limbs, with at least
// `faces_right` of its faces labelled as the creature's (the callers CAPTURE their case).
void check_merge_tree(const creature& c, std::size_t limbs, double faces_right) {
  const segmentation s = merge_tree_segmenter{}(make_topology(c.mesh));
  CHECK(s.protrusion_count() == limbs);
  CHECK(agreement(s.labels, c.labels) >= faces_right);
}

// A quadruped: a long body, four legs below it, a thick head in front and a thin tail behind.
creature_options quadruped(unsigned seed) {
  creature_options o;
  o.body_axes = {1.8, 0.8, 0.8};
  o.vertices = 4000;
  o.jitter = 0.05;
  o.seed = seed;
  for (double x : {1.0, -1.0})
    for (double y : {0.5, -0.5})
      o.placed.push_back({.direction = {0.45 * x, y, -1.0}, .length = 1.4, .radius = 0.22});
  o.placed.push_back({.direction = {1.0, 0.0, 0.45}, .length = 0.8, .radius = 0.4});  // head
  o.placed.push_back({.direction = {-1.0, 0.0, 0.3}, .length = 1.3, .radius = 0.1});  // tail
  return o;
}

}  // namespace

TEST_CASE("merge tree: a quadruped's legs, head and tail, each one part cut at the body") {
  for (unsigned seed : {1u, 2u, 3u}) {
    const creature c = make_creature(quadruped(seed));
    CAPTURE(seed);
    check_merge_tree(c, 6, 0.9);
  }
}

// A bird: two long wings, a short head and a short tail. Against the range of pf, which the
// wings make large, the head and the tail are short (the old rule, persistence 0.25 of the
// range, found the wings only); against the body's own size they are limbs.
TEST_CASE("merge tree: a short head and tail beside long wings are limbs") {
  for (unsigned seed : {1u, 2u}) {
    creature_options o;
    o.body_axes = {1.3, 0.7, 0.7};
    o.vertices = 5000;
    o.jitter = 0.05;
    o.seed = seed;
    for (double y : {1.0, -1.0})
      o.placed.push_back({.direction = {0.0, y, 0.1}, .length = 5.0, .radius = 0.18});  // wings
    o.placed.push_back({.direction = {1.0, 0.0, 0.2}, .length = 0.4, .radius = 0.3});   // head
    o.placed.push_back({.direction = {-1.0, 0.0, 0.0}, .length = 0.4, .radius = 0.2});  // tail
    const creature c = make_creature(o);
    CAPTURE(seed);
    check_merge_tree(c, 4, 0.9);
  }
}

// A limb forked at its end (two limbs that share their thigh and part at the knee, as a
// fluke's lobes part above a tail's stalk), beside three plain limbs. Prongs shorter than the
// stem below them are digits of one limb (`stem`): one part holding both tips. Prongs longer
// than their stem are limbs of their own, as two legs that meet at a crotch.
TEST_CASE("merge tree: a limb forked at its end is one part, long prongs are two") {
  const auto fork = [](double length) {
    creature_options o;
    o.vertices = 6000;
    for (double bend : {0.6, -0.6})
      o.placed.push_back({.direction = {1.0, 0.0, 0.0}, .length = length, .radius = 0.18,
                          .bend = bend});
    o.placed.push_back({.direction = {-1.0, 0.0, 0.5}, .length = 1.5, .radius = 0.22});
    o.placed.push_back({.direction = {-1.0, 0.0, -0.5}, .length = 1.5, .radius = 0.22});
    o.placed.push_back({.direction = {0.0, 1.0, 0.0}, .length = 1.5, .radius = 0.22});
    return make_creature(o);
  };
  // The label of the face at the vertex nearest to a point.
  const auto label_at = [](const creature& c, const segmentation& s, const Eigen::Vector3d& p) {
    Eigen::Index v = 0;
    (c.mesh.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&v);
    for (Eigen::Index f = 0; f < c.mesh.F.rows(); ++f)
      if ((c.mesh.F.row(f).array() == static_cast<int>(v)).any())
        return s.labels[static_cast<std::size_t>(f)];
    return -1;
  };
  const creature short_prongs = fork(2.5);
  const segmentation s = merge_tree_segmenter{}(make_topology(short_prongs.mesh));
  CHECK(s.protrusion_count() == 4);
  const int prong = label_at(short_prongs, s, short_prongs.tips[0]);
  CHECK(prong > 0);
  CHECK(label_at(short_prongs, s, short_prongs.tips[1]) == prong);
  merge_tree_segmenter without_stems;
  without_stems.opt.stem = 0;
  CHECK(without_stems(make_topology(short_prongs.mesh)).protrusion_count() == 5);

  const creature long_prongs = fork(3.5);
  const segmentation l = merge_tree_segmenter{}(make_topology(long_prongs.mesh));
  CHECK(l.protrusion_count() == 5);
  CHECK(label_at(long_prongs, l, long_prongs.tips[0]) !=
        label_at(long_prongs, l, long_prongs.tips[1]));
}

// A core that is two bodies joined by a neck (core_neck.hpp, `neck`, on by default): a pair of
// glasses, whose lenses the humans cut apart at the bridge (PSB 41), against a quadruped's
// body, which has no neck, and a table's long top, whose middle is as wide as the top
// (PSB 152: cut in two without the narrowing test). The lens is a body: a part of the labels,
// part of the core in the object's ARG.
TEST_CASE("merge tree: a neck cuts the lenses of glasses apart, not a quadruped or a table") {
  merge_tree_segmenter plain, any_width;
  plain.opt.neck = 0;
  any_width.opt.neck_narrowing = 0;
  const segmentation animal =
      merge_tree_segmenter{}(make_topology(make_creature(quadruped(1)).mesh));
  CHECK(animal.protrusion_count() == 6);
  CHECK(animal.body_count() == 0);
  if (test::psb_folder().empty()) ARGES_SKIP(test::psb_missing);
  const topology t = read_topology(test::psb_folder() / "off" / "41.off");
  const segmentation before = plain(t), cut = merge_tree_segmenter{}(t);
  REQUIRE(cut.body_count() == 1);
  CHECK(cut.protrusion_count() == before.protrusion_count());
  REQUIRE(cut.parts.size() == before.parts.size() + 1);
  const segment_part& lens = cut.parts.back();
  CHECK(lens.kind == part_kind::body);
  CHECK(std::string(to_string(lens.kind)) == "body");
  const double core = cut.parts[0].area_fraction;
  CAPTURE(core);
  CAPTURE(lens.area_fraction);
  CHECK(std::abs(core + lens.area_fraction - before.parts[0].area_fraction) < 1e-9);
  CHECK(lens.area_fraction >= 0.25 * before.parts[0].area_fraction);
  CHECK(lens.area_fraction <= core);
  // The ARG's labels: the lens back in the core, the protrusions as before.
  CHECK(arg_labels(cut) == before.labels);
  CHECK(arg_labels(before) == before.labels);

  const topology table = read_topology(test::psb_folder() / "off" / "152.off");
  CHECK(merge_tree_segmenter{}(table).body_count() == 0);
  CHECK(any_width(table).body_count() == 1);
}

// A vessel's inside and outside are two maxima of pf, the bottoms, and the merge tree sees
// two limbs, each a third of the cup (PSB's cups: Cup 0.455 RI error); they are the two sides
// of a thin wall (thin_wall.hpp, `wall`, on by default) and part of the core. A quadruped's
// limbs face the air: the same parts with and without the rule.
TEST_CASE("merge tree: a vessel's inside and outside are its core, not limbs") {
  merge_tree_segmenter no_wall;
  no_wall.opt.wall = 0;
  no_wall.opt.crease = 0;  // the rim, a convex cut, is no limb's base by the crease rule either
  for (double wall : {0.03, 0.1}) {
    CAPTURE(wall);
    const topology t = make_topology(test::vessel(1.6, wall));
    const segmentation before = no_wall(t);
    CHECK(before.protrusion_count() >= 1);
    const segmentation s = merge_tree_segmenter{}(t);
    CHECK(s.protrusion_count() == 0);
    CHECK(s.parts.size() == 1);
    // The inner wall lies against the outer within the wall's thickness, not within half.
    std::vector<int> inner(t.vertex_count(), -1);
    for (std::size_t v = 0; v < t.vertex_count(); ++v) {
      const Eigen::Vector3d& p = t.positions[v];
      if (p.z() > 0.5 && p.z() < 1.4 && p.head<2>().norm() < 1 - wall + 1e-9) inner[v] = 0;
    }
    CHECK(thin_wall_sides(t, inner, 1, {.thickness = 1.5 * wall, .share = 0.95})[0]);
    CHECK(!thin_wall_sides(t, inner, 1, {.thickness = 0.5 * wall, .share = 0.01})[0]);
    CHECK(!thin_wall_sides(t, inner, 1, {.thickness = 1.5 * wall, .min_area = 0.5})[0]);
  }
  const topology animal = make_topology(make_creature(quadruped(1)).mesh);
  CHECK(merge_tree_segmenter{}(animal).labels == no_wall(animal).labels);
  if (test::psb_folder().empty()) ARGES_SKIP(test::psb_missing);
  const topology cup = read_topology(test::psb_folder() / "off" / "26.off");
  CHECK(no_wall(cup).protrusion_count() == 2);
  CHECK(merge_tree_segmenter{}(cup).protrusion_count() == 0);
}

// A handle is a loop of the surface, no branch of the merge tree (core_handles.hpp). A sphere
// with a handle (the union of a unit sphere and a torus whose ring passes through it, CGAL's
// corefinement) has one: the faces outside the sphere but its foot. A ring alone (a bearing)
// and the sphere have none. PSB 21's handle is a part of the default segmentation, of kind
// "handle", and part of the core in its ARG.
TEST_CASE("merge tree: a handle is a part, a ring and a sphere have none") {
  auto sphere = to_surface_mesh(test::icosphere(4));
  auto ring = to_surface_mesh(test::torus(0.7, 0.12, {1.1, 0, 0}, Eigen::Vector3d::UnitY()));
  CGAL::Surface_mesh<cgal_point> union_mesh;
  REQUIRE(CGAL::Polygon_mesh_processing::corefine_and_compute_union(sphere, ring, union_mesh));
  union_mesh.collect_garbage();
  polygon_soup soup;  // repaired: the corefinement leaves slivers of zero area
  for (auto v : union_mesh.vertices()) soup.points.push_back(union_mesh.point(v));
  for (auto f : union_mesh.faces()) {
    std::vector<std::size_t> polygon;
    for (auto h : CGAL::halfedges_around_face(union_mesh.halfedge(f), union_mesh))
      polygon.push_back(static_cast<std::size_t>(union_mesh.target(h)));
    soup.polygons.push_back(std::move(polygon));
  }
  const topology t = repair(soup).topo;
  const std::vector<double> pf = protrusion::sampled{}(t);
  const std::vector<char> none(t.face_count(), 0);
  const auto found = core_handles(t, pf, none);
  REQUIRE(found.size() == 1);
  std::vector<char> in_handle(t.face_count(), 0);
  for (index_t f : found[0].faces) in_handle[f] = 1;
  double outside = 0, part = 0, both = 0;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    const Eigen::Vector3d c = (t.positions[q[0]] + t.positions[q[1]] + t.positions[q[2]]) / 3;
    const bool out = c.norm() > 1.02;
    outside += out * t.face_areas[f];
    part += in_handle[f] * t.face_areas[f];
    both += (out && in_handle[f]) * t.face_areas[f];
  }
  CAPTURE(part / outside);
  CHECK(both > 0.95 * part);
  CHECK(both > 0.7 * outside);

  const topology torus = make_topology(test::torus(1.0, 0.3));
  CHECK(core_handles(torus, protrusion::sampled{}(torus),
                     std::vector<char>(torus.face_count(), 0)).empty());
  const topology ball = make_topology(test::icosphere(4));
  CHECK(core_handles(ball, protrusion::sampled{}(ball),
                     std::vector<char>(ball.face_count(), 0)).empty());
  if (test::psb_folder().empty()) ARGES_SKIP(test::psb_missing);
  const topology mug = read_topology(test::psb_folder() / "off" / "21.off");
  const segmentation s = merge_tree_segmenter{}(mug);
  REQUIRE(s.parts.size() == 2);
  CHECK(s.handle_count() == 1);
  CHECK(s.protrusion_count() == 0);
  CHECK(s.parts[1].kind == part_kind::handle);
  CHECK(std::string(to_string(s.parts[1].kind)) == "handle");
  CHECK(s.parts[1].area_fraction > 0.03);
  CHECK(s.parts[1].area_fraction < 0.08);
  // Without the handles the cup is one part; in the ARG the handle is part of the core.
  merge_tree_segmenter no_handles;
  no_handles.opt.handles = 0;
  const segmentation plain = no_handles(mug);
  CHECK(plain.parts.size() == 1);
  CHECK(arg_labels(s) == plain.labels);
}

namespace {

// A creature of `limbs` straight limbs, each `length` long and `radius` thick, blended wide.
creature stubby(int limbs, double length, double radius) {
  creature_options o = pose(limbs, 0.0, static_cast<unsigned>(limbs));
  o.limb_length = length;
  o.limb_radius = radius;
  o.blend = 0.15;
  return make_creature(o);
}

}  // namespace

TEST_CASE("merge tree: short thick limbs are found") {
  for (int limbs : {4, 5, 6}) {
    const creature c = stubby(limbs, 0.55, 0.42);
    CAPTURE(limbs);
    check_merge_tree(c, static_cast<std::size_t>(limbs), 0.9);
  }
}

TEST_CASE("merge tree: a limb with a knee is one part, not two") {
  for (double bend : {0.8, 1.2}) {
    creature_options o = pose(3, bend, 4);
    o.limb_length = 2.2;
    const creature c = make_creature(o);
    CAPTURE(bend);
    check_merge_tree(c, 3, 0.94);
  }
}

namespace {

// A fish: a body 2.2 long (x from -2.2 to 2.2) narrowing into a stalk and a fluke `fin` long
// and 0.05 thick.
creature make_fish(double fin) {
  creature_options o;
  o.body_axes = {2.2, 0.5, 0.6};
  o.blend = 0.3;
  o.vertices = 8000;
  o.placed.push_back({.direction = {-1.0, 0.0, 0.0}, .length = 0.5, .radius = 0.08,
                      .fin = fin, .fin_thickness = 0.05});
  return make_creature(o);
}

}  // namespace

// A fish: an elongated body (2.2 long) that narrows into a short thin stalk and a flat fluke
// (a fin 0.05 thick). Its sweep from the body narrows smoothly, without a jump, and the tail
// was cut at its saddle, far into the body (PSB fish). The humans cut a fluke at its neck: with
// `blade` the tail's part is the fluke and the stalk. (A round end is no blade: its section's
// aspect is near 1, test_geodesic's "loop aspect".)
TEST_CASE("merge tree: a tail ending in a blade is cut at the blade's neck") {
  const double body_end = -2.2;
  const creature fish = make_fish(0.8);
  // The part of the fin's outer half (most of its faces), the share of those faces it holds
  // and the largest x of its faces: how far into the body (x > body_end) it reaches.
  struct tail_part {
    int label = 0;
    double fin_share = 0, reach = 0;
  };
  const auto tail_of = [](const creature& c, const segmentation& s) {
    const auto x_of = [&](Eigen::Index f) {
      return (c.mesh.V(c.mesh.F(f, 0), 0) + c.mesh.V(c.mesh.F(f, 1), 0) +
              c.mesh.V(c.mesh.F(f, 2), 0)) / 3.0;
    };
    std::map<int, int> fin;
    int fin_faces = 0;
    for (Eigen::Index f = 0; f < c.mesh.F.rows(); ++f)
      if (c.labels[static_cast<std::size_t>(f)] == 1 && x_of(f) < c.tips[0].x() + 0.8) {
        ++fin[s.labels[static_cast<std::size_t>(f)]];
        ++fin_faces;
      }
    REQUIRE(fin_faces >= 100);
    tail_part p;
    const auto most = std::max_element(fin.begin(), fin.end(), [](const auto& a, const auto& b) {
      return a.second < b.second;
    });
    p.label = most->first;
    p.fin_share = static_cast<double>(most->second) / fin_faces;
    p.reach = -1e9;
    for (Eigen::Index f = 0; f < c.mesh.F.rows(); ++f)
      if (s.labels[static_cast<std::size_t>(f)] == p.label) p.reach = std::max(p.reach, x_of(f));
    return p;
  };
  merge_tree_segmenter without;
  without.opt.blade = 0;

  const topology t = make_topology(fish.mesh);
  const tail_part with_blades = tail_of(fish, merge_tree_segmenter{}(t));
  CHECK(with_blades.label > 0);
  CHECK(with_blades.fin_share >= 0.95);
  CHECK(with_blades.reach < body_end);  // the fluke and its stalk, not the body
  const tail_part plain = tail_of(fish, without(t));
  CHECK(plain.label > 0);
  CHECK(plain.fin_share >= 0.95);
  CHECK(plain.reach > body_end + 0.3);  // cut at the saddle, in the body

}

// A cut around a limb where it meets the body crosses the crease of the junction (about a
// right angle for a capsule on a sphere); a cut round a sphere's equator crosses no concave
// edge at all.
TEST_CASE("cut crease: a limb's junction turns concave across its cut, a sphere's equator not") {
  creature_options o;
  o.limbs = 1;
  o.vertices = 6000;
  const creature c = make_creature(o);
  const topology t = make_topology(c.mesh);
  const std::vector<double> angles(t.edge_dihedral.begin(), t.edge_dihedral.end());
  std::vector<int> owner(t.face_count(), -1);
  for (std::size_t f = 0; f < t.face_count(); ++f) owner[f] = c.labels[f] == 1 ? 0 : -1;
  const double radius = 0.08 * std::sqrt(t.area);
  const auto limb = cut_crease(t, owner, 0, angles, radius);
  CAPTURE(limb.length);
  CAPTURE(limb.concavity);
  // The cut runs round the capsule (radius 0.25; the blend widens it) and turns the surface
  // by most of a right angle.
  CHECK(limb.length > 2 * std::numbers::pi * 0.25);
  CHECK(limb.length < 2 * std::numbers::pi * 0.5);
  CHECK(limb.concavity > 0.25 * std::numbers::pi);
  CHECK(limb.concavity < 0.6 * std::numbers::pi);

  const topology sphere = make_topology(test::icosphere(4));
  std::vector<int> north(sphere.face_count(), -1);
  for (std::size_t f = 0; f < sphere.face_count(); ++f) {
    double z = 0;
    for (index_t v : sphere.faces[f]) z += sphere.positions[v].z();
    if (z > 0) north[f] = 0;
  }
  const std::vector<double> round(sphere.edge_dihedral.begin(), sphere.edge_dihedral.end());
  const auto equator = cut_crease(sphere, north, 0, round, 0.3);
  CHECK(equator.length == doctest::Approx(2 * std::numbers::pi).epsilon(0.1));
  CHECK(equator.concavity == 0);
  // No part, no cut; counts that are not the mesh's are refused.
  CHECK(cut_crease(sphere, north, 1, round, 0.3).length == 0);
  CHECK_THROWS_AS(cut_crease(sphere, owner, 0, round, 0.3), std::invalid_argument);
}

// A fish like the one above, its fluke smaller: its body is convex from the snout to the
// stalk, and the merge tree sees its front half as a limb, cut where the superlevel sets of
// the snout and the tail meet (the PSB's fish heads: the humans keep them in the body). Its
// cut crosses no crease: with `crease` it is body; the fluke, below a crease at its neck,
// stays a part.
TEST_CASE("merge tree: a fish's head, cut across its convex body, is body") {
  const creature fish = make_fish(0.5);
  const topology t = make_topology(fish.mesh);
  // The labels of the snout's faces (x > 1.8) and of the fluke's (beyond the tail's tip).
  const auto at = [&](const segmentation& s, auto&& where) {
    std::set<int> labels;
    for (Eigen::Index f = 0; f < fish.mesh.F.rows(); ++f) {
      const double x = (fish.mesh.V(fish.mesh.F(f, 0), 0) + fish.mesh.V(fish.mesh.F(f, 1), 0) +
                        fish.mesh.V(fish.mesh.F(f, 2), 0)) / 3.0;
      if (where(x)) labels.insert(s.labels[static_cast<std::size_t>(f)]);
    }
    return labels;
  };
  const auto snout = [](double x) { return x > 1.8; };
  const auto fluke = [&](double x) { return x < fish.tips[0].x() + 0.4; };
  merge_tree_segmenter without;
  without.opt.crease = 0;
  const segmentation plain = without(t);
  const auto head = at(plain, snout);  // the head's part, to halfway along the body
  REQUIRE(head.size() == 1);
  CHECK(*head.begin() > 0);
  const segmentation s = merge_tree_segmenter{}(t);
  CHECK(at(s, snout) == std::set<int>{0});  // the body
  // ... and a node of the fish's ARG all the same, the core being what it was.
  REQUIRE(s.body_limbs.size() == 1);
  const std::vector<int> graph = arg_labels(s);
  std::set<int> snout_nodes;
  for (Eigen::Index f = 0; f < fish.mesh.F.rows(); ++f)
    if (s.labels[static_cast<std::size_t>(f)] == 0 &&
        std::find(s.body_limbs[0].begin(), s.body_limbs[0].end(), static_cast<index_t>(f)) !=
            s.body_limbs[0].end())
      snout_nodes.insert(graph[static_cast<std::size_t>(f)]);
  CHECK(snout_nodes == std::set<int>{2});
  std::size_t plain_core = 0, graph_core = 0;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    plain_core += plain.labels[f] == 0;
    graph_core += graph[f] == 0;
  }
  CHECK(graph_core == plain_core);
  const auto fin = at(s, fluke);
  REQUIRE(fin.size() == 1);
  CHECK(*fin.begin() > 0);
  CHECK(s.protrusion_count() == 1);
}

// Faces right: 0.94, below what both segmentations reach on these creatures
// (docs/results.md, "Generated creatures").
TEST_CASE("merge tree: creatures of 2 to 8 limbs, every limb found") {
  for (int limbs = 2; limbs <= 8; ++limbs)
    for (double bend : {0.0, 0.6}) {
      const creature c = make_creature(pose(limbs, bend, static_cast<unsigned>(limbs)));
      CAPTURE(limbs);
      CAPTURE(bend);
      check_merge_tree(c, static_cast<std::size_t>(limbs), 0.94);
    }
}

// The cut at the limb's base is bisected between the sweep's levels: the same parts whatever
// the spacing of the levels. (The narrowest level, `narrowest`, moves with them: on these
// creatures up to 5% of the faces change label between spacings, and 7 of these 24 checks
// fail.)
TEST_CASE("merge tree: the cut does not move with the sweep's levels") {
  for (int i = 0; i < 24; i += 2) {
    const topology t = make_topology(make_creature(test::varied_creature(i)).mesh);
    std::vector<std::vector<int>> labels;
    for (double step : {0.02, 0.03, 0.04}) {
      merge_tree_segmenter seg;
      seg.opt.step = step;
      labels.push_back(seg(t).labels);
    }
    CAPTURE(i);
    for (std::size_t k = 1; k < labels.size(); ++k) CHECK(agreement(labels[k], labels[0]) >= 0.995);
  }
}

TEST_CASE("merge tree: a body with only short protrusions falls back to the range") {
  // Stubs of a fifth of the body's radius (a bust's head, a machine part's bosses): too short
  // against the body's size to be limbs, so the fallback takes them by the range alone.
  for (int limbs : {2, 3, 4}) {
    const creature c = stubby(limbs, 0.15, 0.25);
    const topology t = make_topology(c.mesh);
    CAPTURE(limbs);
    merge_tree_segmenter without;
    without.opt.fallback = 0;
    CHECK(without(t).protrusion_count() == 0);
    check_merge_tree(c, static_cast<std::size_t>(limbs), 0.9);
  }
}

TEST_CASE("merge tree: a sphere gives a core only") {
  // Its pf is constant up to the mesh's noise: no maximum is a limb (min_height).
  const segmentation s = merge_tree_segmenter{}(make_topology(test::icosphere(4)));
  CHECK(s.protrusion_count() == 0);
  CHECK(std::all_of(s.labels.begin(), s.labels.end(), [](int l) { return l == 0; }));
}

TEST_CASE("merge tree: branches of a function with known maxima") {
  // Height on a creature with limbs up and down: the global maximum's branch never dies, the
  // others die at saddles lower than their maxima, and persistence sorts nothing away.
  const creature c = make_creature(pose(4, 0.0, 1));
  const topology t = make_topology(c.mesh);
  std::vector<double> f(t.vertex_count());
  for (std::size_t v = 0; v < f.size(); ++v) f[v] = -t.positions[v].norm();  // max at the centre
  const auto b = superlevel_branches(t, f);
  REQUIRE(!b.empty());
  CHECK(b[0].into == -1);
  CHECK(b[0].saddle == -1);
  for (std::size_t i = 1; i < b.size(); ++i) {
    CHECK(b[i].into >= 0);
    CHECK(f[b[i].saddle] <= f[b[i].maximum]);
    CHECK(b[i].persistence >= 0);
  }
}

TEST_CASE("merge tree: the segmenter is rebuilt from its recorded parameters") {
  merge_tree_segmenter a;
  a.opt.persistence = 0.07;
  a.opt.cut = limb_cut::saddle;
  a.opt.refine = false;
  a.opt.katz_tal.band_high = 1.2;
  const std::string text = a.parameters();
  const merge_tree_segmenter b = merge_tree_segmenter::from_parameters(text);
  CHECK(b.parameters() == text);
  CHECK(b.opt.cut == limb_cut::saddle);
  CHECK(!b.opt.refine);
  CHECK(b.opt.katz_tal.band_high == 1.2);
  CHECK(merge_tree_segmenter::from_parameters("").parameters() ==
        merge_tree_segmenter{}.parameters());
  // A text lacking keys means today's defaults for them (a database file of an older version
  // has the values its absent keys meant then added as it is read: test_cgal_retrieval.cpp).
  const merge_tree_segmenter partial =
      merge_tree_segmenter::from_parameters("base_vertices=64 neck=2 neck_balance=0.25");
  const merge_tree_segmenter today;
  CHECK(partial.opt.base_vertices == 64);
  CHECK(partial.opt.neck == 2);
  CHECK(partial.opt.fallback == today.opt.fallback);
  CHECK(partial.opt.step == today.opt.step);
  CHECK(partial.opt.narrowest == today.opt.narrowest);
  CHECK(partial.opt.neck_narrowing == today.opt.neck_narrowing);
  CHECK(partial.opt.neck_persistence == today.opt.neck_persistence);
  CHECK(partial.opt.wall == today.opt.wall);
  CHECK(partial.opt.handles == today.opt.handles);
  CHECK(partial.opt.katz_tal.smoothing == 5);
  CHECK(partial.opt.blade == today.opt.blade);
  CHECK(partial.opt.blade > 0);
  CHECK(partial.opt.crease == today.opt.crease);
  CHECK(partial.opt.crease > 0);
  CHECK_THROWS_AS(merge_tree_segmenter::from_parameters("cut=knee"), arges::invalid_argument);
  CHECK_THROWS_AS(merge_tree_segmenter::from_parameters("group_factor=0.3"),
                  arges::invalid_argument);
}

using namespace arges;
namespace fs = std::filesystem;

namespace {

const fs::path psb_dir = test::psb_folder();

// The class of mesh N by its number (the benchmark folder's README.md, "Classes by mesh number").
std::string class_of(int n) {
  static const char* names[] = {"Human",   "Cup",   "Glasses", "Airplane", "Ant",
                                "Chair",   "Octopus", "Table", "Teddy",    "Hand",
                                "Plier",   "Fish",  "Bird",    "Spring",   "Armadillo",
                                "Bust",    "Mech",  "Bearing", "Vase",     "FourLeg"};
  return names[(n - 1) / 20];
}

std::vector<int> psb_meshes() {
  std::vector<int> ids;
  for (int n = 1; n <= 400; ++n)
    if (n <= 260 || n > 280) ids.push_back(n);
  return ids;
}

// Mesh 351 (Bearing) has seven zero-area faces (three collinear vertices), which
// make_topology rejects and the benchmark's evaluator, which validates nothing, accepts. The
// scores need no face normal: lift the middle vertex of each such face off its line by 1e-9 of
// the bounding-box diagonal. Areas change by about 1e-11 of a face, no score visibly.
void lift_degenerate_faces(eigen_mesh& m) {
  const double diag = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d p[3] = {m.V.row(m.F(f, 0)).transpose(), m.V.row(m.F(f, 1)).transpose(),
                                  m.V.row(m.F(f, 2)).transpose()};
    if ((p[1] - p[0]).cross(p[2] - p[0]).norm() > 1e-12 * diag * diag) continue;
    int middle = 0;  // the vertex opposite the longest edge
    double longest = -1;
    for (int k = 0; k < 3; ++k) {
      const double l = (p[(k + 1) % 3] - p[(k + 2) % 3]).norm();
      if (l > longest) longest = l, middle = k;
    }
    const Eigen::Vector3d line = p[(middle + 1) % 3] - p[(middle + 2) % 3];
    Eigen::Vector3d off = line.cross(Eigen::Vector3d::UnitX());
    if (off.norm() < 0.5 * line.norm()) off = line.cross(Eigen::Vector3d::UnitY());
    m.V.row(m.F(f, middle)) += (1e-9 * diag * off.normalized()).transpose();
  }
}

topology read_off(const fs::path& path) {
  using point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  std::vector<point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if (!CGAL::IO::read_polygon_soup(path.string(), points, polygons))
    throw format_error(path.string() + ": not a readable OFF file");
  eigen_mesh m;
  m.V.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t v = 0; v < points.size(); ++v)
    m.V.row(static_cast<Eigen::Index>(v)) << points[v].x(), points[v].y(), points[v].z();
  m.F.resize(static_cast<Eigen::Index>(polygons.size()), 3);
  for (std::size_t f = 0; f < polygons.size(); ++f) {
    if (polygons[f].size() != 3)
      throw format_error(path.string() + ": face " + std::to_string(f) + " is not a triangle");
    for (std::size_t k = 0; k < 3; ++k)
      m.F(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(k)) =
          static_cast<int>(polygons[f][k]);
  }
  try {
    return make_topology(m);
  } catch (const invalid_mesh& e) {
    if (e.defect() != mesh_defect::degenerate_face) throw;
    const std::string note = path.string() + ": " + e.what() + "; zero-area faces lifted";
    MESSAGE(note);
    lift_degenerate_faces(m);
    return make_topology(m);
  }
}

// The human segmentations seg/N/N_K.seg of mesh N, by increasing K.
std::vector<std::vector<int>> read_humans(int n, std::size_t faces) {
  std::map<int, fs::path> files;
  const std::string prefix = std::to_string(n) + "_";
  for (const auto& entry : fs::directory_iterator(psb_dir / "seg" / std::to_string(n))) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() == ".seg" && name.starts_with(prefix))
      files[std::stoi(name.substr(prefix.size()))] = entry.path();
  }
  std::vector<std::vector<int>> humans;
  for (const auto& [k, path] : files) humans.push_back(read_seg(path, faces));
  return humans;
}

// Human segmentations read, and those of a single segment (no cut: their CD is undefined).
struct human_counts {
  std::size_t segmentations = 0, single_segment = 0;
};

// The benchmark's human figure for mesh N: each human against the others, then the mean.
segmentation_scores human_scores(int n, human_counts* counts = nullptr) {
  const topology t = read_off(psb_dir / "off" / (std::to_string(n) + ".off"));
  const auto humans = read_humans(n, t.face_count());
  if (counts) {
    counts->segmentations += humans.size();
    for (const auto& h : humans)
      if (std::all_of(h.begin(), h.end(), [&](int l) { return l == h.front(); }))
        ++counts->single_segment;
  }
  return mean_scores(score_against_each_other(t, humans));
}

// The benchmark README's human row, all 380 meshes: RI, HD, Rm, Rf, GCE, LCE, CD.
constexpr double readme_human[7] = {0.103, 0.099, 0.099, 0.099, 0.067, 0.045, 0.172};
constexpr const char* score_names[7] = {"RI", "HD", "Rm", "Rf", "GCE", "LCE", "CD"};

std::array<double, 7> as_row(const segmentation_scores& s) {
  return {s.rand_index, s.hamming,  s.hamming_rm,
          s.hamming_rf, s.gce,      s.lce,
          s.cut_discrepancy.value_or(std::nan(""))};
}

std::string format_row(const std::string& name, const std::array<double, 7>& r, int digits = 3) {
  std::ostringstream out;
  out << "| " << name << " |" << std::fixed << std::setprecision(digits);
  for (double x : r) out << ' ' << x << " |";
  return out.str();
}

}  // namespace

TEST_CASE("PSB: human segmentations against each other, first mesh of each class") {
  if (psb_dir.empty()) ARGES_SKIP(test::psb_missing);
  std::vector<segmentation_scores> meshes;
  for (int n : psb_meshes())
    if ((n - 1) % 20 == 0) meshes.push_back(human_scores(n));
  REQUIRE(meshes.size() == 19);
  const auto mean = mean_scores(meshes);
  REQUIRE(mean.cut_discrepancy);
  const auto m = as_row(mean);
  // The subset is 19 of 380 meshes, one per class (a stratified sample): its mean may differ
  // from the README's by sampling error only. Allow three standard errors of the mean, the
  // spread taken from the subset's own per-mesh values.
  std::array<double, 7> tolerance{};
  for (std::size_t k = 0; k < 7; ++k) {
    double sum2 = 0;
    for (const auto& s : meshes) sum2 += std::pow(as_row(s)[k] - m[k], 2);
    const double se = std::sqrt(sum2 / static_cast<double>(meshes.size() - 1)) /
                      std::sqrt(static_cast<double>(meshes.size()));
    INFO(score_names[k], ": subset ", m[k], ", README ", readme_human[k], ", standard error ", se);
    tolerance[k] = 3 * se;
    CHECK(std::abs(m[k] - readme_human[k]) < tolerance[k]);
  }
  MESSAGE(format_row("first mesh of each class (19)", m));
  MESSAGE(format_row("tolerance, 3 standard errors", tolerance));
}

TEST_CASE("PSB: human segmentations against each other, all 380 meshes") {
  // Prints the per-class and overall rows (Markdown) on stdout.
  if (psb_dir.empty()) ARGES_SKIP(test::psb_missing);
  const auto start = std::chrono::steady_clock::now();
  std::map<std::string, std::vector<segmentation_scores>> by_class;
  std::vector<segmentation_scores> every;
  std::vector<std::string> order;
  human_counts counts;
  for (int n : psb_meshes()) {
    const std::string c = class_of(n);
    if (by_class.find(c) == by_class.end()) order.push_back(c);
    by_class[c].push_back(human_scores(n, &counts));
    every.push_back(by_class[c].back());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "| labelling | RI | HD | Rm | Rf | GCE | LCE | CD |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const auto& c : order) std::cout << format_row(c, as_row(mean_scores(by_class[c]))) << '\n';
  const auto overall = as_row(mean_scores(every));
  std::cout << format_row("all 380 meshes", overall) << '\n'
            << format_row("all 380 meshes, 4 digits", overall, 4) << '\n'
            << format_row("README", {readme_human[0], readme_human[1], readme_human[2],
                                     readme_human[3], readme_human[4], readme_human[5],
                                     readme_human[6]})
            << '\n'
            << "meshes: " << every.size() << ", human segmentations: " << counts.segmentations
            << " (" << counts.single_segment << " of a single segment), time: " << std::fixed
            << std::setprecision(1) << seconds << " s\n";
  CHECK(every.size() == 380);
  // The README rounds to three decimals: the same evaluator is within half a unit of the last.
  for (std::size_t k = 0; k < 7; ++k) {
    INFO(score_names[k], ": ", overall[k], ", README ", readme_human[k]);
    CHECK(std::abs(overall[k] - readme_human[k]) <= 0.0005 + 1e-9);
  }
}
