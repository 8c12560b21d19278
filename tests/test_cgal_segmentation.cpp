// Tests of the segmentation (paper, section 3.1, and the merge tree of merge_tree.hpp) on
// generated creatures with known parts.
#include <doctest/doctest.h>
#include <tbb/global_control.h>

#include <arges/arges.hpp>
#include <arges/cgal/creature.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/segmentation/merge_tree.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <algorithm>
#include <cmath>
#include <map>

#include "shapes.hpp"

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

}  // namespace

TEST_CASE("creatures: every limb found, and 95% of the faces right") {
  for (int limbs = 2; limbs <= 8; ++limbs)
    for (double bend : {0.0, 0.6}) {
      const creature c = make_creature(pose(limbs, bend, static_cast<unsigned>(limbs)));
      const topology t = make_topology(c.mesh);
      const segmentation s = segment(t);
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
  const segmentation s = segment(make_topology(c.mesh));
  REQUIRE(s.protrusion_count() == 5);
  const segmentation moved = segment(make_topology(test::transformed(c.mesh, 3.0)));
  CHECK(moved.protrusion_count() == 5);
  CHECK(agreement(moved.labels, c.labels) >= 0.95);
  CHECK(agreement(moved.labels, s.labels) >= 0.95);
  std::vector<int> vmap, fmap;
  const segmentation renum = segment(make_topology(test::renumbered(c.mesh, &vmap, &fmap)));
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
  CHECK(text.rfind("pf=sampled B=96 ", 0) == 0);
  const segmenter<> b = segmenter<>::from_parameters(text);
  CHECK(b.parameters() == text);
  CHECK(b.boundary.opt.delta == a.boundary.opt.delta);
  CHECK(b.salient.opt.linkage == salient::grouping::representative);
  CHECK(b.refine.opt.length_weighted);
  // Absent keys keep the paper's values; foreign keys, bad values and another pf are errors.
  CHECK(segmenter<>::from_parameters("").parameters() == segmenter<>{}.parameters());
  CHECK_THROWS_AS(segmenter<>::from_parameters(text + " clusters=5"), arges::invalid_argument);
  CHECK_THROWS_AS(segmenter<>::from_parameters("grouping=nearest"), arges::invalid_argument);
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
    const segmentation s = segment(t);
    CHECK(s.protrusion_count() == 0);
    CHECK(s.parts.size() == 1);
    for (int l : s.labels) CHECK(l == 0);
  }
}

TEST_CASE("every face is labelled and parts add up") {
  const creature c = make_creature(pose(4, 0.5, 2));
  const topology t = make_topology(c.mesh);
  const segmentation s = segment(t);
  REQUIRE(s.labels.size() == t.face_count());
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
  const segmentation clean = segment(make_topology(c.mesh));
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
  for (const auto& [defect, m] : broken) {
    CAPTURE(defect);
    REQUIRE_THROWS_AS((void)make_topology(m), invalid_mesh);
    const repaired_mesh r = repair(m);
    CHECK(r.report.changed);
    const segmentation s = segment(r.topo);
    CHECK(s.protrusion_count() == clean.protrusion_count());
    const auto a = areas(s), b = areas(clean);
    if (a.size() == b.size())
      for (std::size_t i = 0; i < a.size(); ++i) CHECK(std::abs(a[i] - b[i]) < 0.01);
  }
}

// The merge-tree segmentation (segmentation/merge_tree.hpp): one part per limb, cut at the body.

namespace {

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
    const segmentation s = merge_tree_segmenter{}(make_topology(c.mesh));
    CAPTURE(seed);
    CHECK(s.protrusion_count() == 6);
    CHECK(agreement(s.labels, c.labels) >= 0.9);
  }
}

TEST_CASE("merge tree: short thick limbs are found") {
  for (int limbs : {4, 5, 6}) {
    creature_options o = pose(limbs, 0.0, static_cast<unsigned>(limbs));
    o.limb_length = 0.55;
    o.limb_radius = 0.42;
    o.blend = 0.15;
    const creature c = make_creature(o);
    const segmentation s = merge_tree_segmenter{}(make_topology(c.mesh));
    CAPTURE(limbs);
    CHECK(s.protrusion_count() == static_cast<std::size_t>(limbs));
    CHECK(agreement(s.labels, c.labels) >= 0.9);
  }
}

TEST_CASE("merge tree: a limb with a knee is one part, not two") {
  for (double bend : {0.8, 1.2}) {
    creature_options o = pose(3, bend, 4);
    o.limb_length = 2.2;
    const creature c = make_creature(o);
    const segmentation s = merge_tree_segmenter{}(make_topology(c.mesh));
    CAPTURE(bend);
    CHECK(s.protrusion_count() == 3);
    CHECK(agreement(s.labels, c.labels) >= 0.94);
  }
}

// Faces right: 0.94 (the paper's segmentation reaches 0.95 on these creatures; the merge tree
// cuts a straight two-limbed creature at 0.943, README).
TEST_CASE("merge tree: creatures of 2 to 8 limbs, every limb found") {
  for (int limbs = 2; limbs <= 8; ++limbs)
    for (double bend : {0.0, 0.6}) {
      const creature c = make_creature(pose(limbs, bend, static_cast<unsigned>(limbs)));
      const segmentation s = merge_tree_segmenter{}(make_topology(c.mesh));
      CAPTURE(limbs);
      CAPTURE(bend);
      CHECK(s.protrusion_count() == static_cast<std::size_t>(limbs));
      CHECK(agreement(s.labels, c.labels) >= 0.94);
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
  CHECK_THROWS_AS(merge_tree_segmenter::from_parameters("cut=knee"), arges::invalid_argument);
  CHECK_THROWS_AS(merge_tree_segmenter::from_parameters("group_factor=0.3"),
                  arges::invalid_argument);
}
