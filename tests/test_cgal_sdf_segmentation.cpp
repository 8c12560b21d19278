// Tests of the SDF segmentation policy (arges/cgal/sdf_segmentation.hpp, CGAL's
// Surface_mesh_segmentation) on a generated creature with known parts.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/sdf_segmentation.hpp>
#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <string>
#include <vector>

using namespace arges;

namespace {

const creature& four_limbs() {
  static const creature c = make_creature({.limbs = 4, .bend = 0.5, .vertices = 2500});
  return c;
}

const topology& creature_topology() {
  static const topology t = make_topology(four_limbs().mesh);
  return t;
}

// Number of connected patches of the faces labelled `label`, through the dual graph.
int patches(const topology& t, const std::vector<int>& labels, int label) {
  std::vector<char> seen(t.face_count(), 0);
  int count = 0;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    if (seen[f] || labels[f] != label) continue;
    ++count;
    std::vector<index_t> stack{static_cast<index_t>(f)};
    seen[f] = 1;
    while (!stack.empty()) {
      const index_t g = stack.back();
      stack.pop_back();
      for (index_t h : t.face_neighbors[static_cast<std::size_t>(g)])
        if (!seen[static_cast<std::size_t>(h)] && labels[static_cast<std::size_t>(h)] == label) {
          seen[static_cast<std::size_t>(h)] = 1;
          stack.push_back(h);
        }
    }
  }
  return count;
}

}  // namespace

TEST_CASE("sdf: every face labelled, connected segments, numbered by decreasing area") {
  const topology& t = creature_topology();
  const sdf_segmenter sdf;
  const auto before = std::chrono::steady_clock::now();
  const segmentation s = sdf(t);
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - before).count();
  REQUIRE(s.labels.size() == t.face_count());
  const int k = static_cast<int>(s.parts.size());
  REQUIRE(k >= 1);
  // Not bounded by `clusters`: the graph cut's segments are the connected components of each
  // cluster (CGAL's documentation: no direct relation between the two counts).
  for (int l = 0; l < k; ++l) CHECK(patches(t, s.labels, l) == 1);
  std::vector<std::size_t> faces(static_cast<std::size_t>(k), 0);
  for (int l : s.labels) {
    REQUIRE(l >= 0);
    REQUIRE(l < k);
    ++faces[static_cast<std::size_t>(l)];
  }
  double sum = 0;
  for (int l = 0; l < k; ++l) {
    const auto& p = s.parts[static_cast<std::size_t>(l)];
    CHECK(p.label == l);
    CHECK(p.faces == faces[static_cast<std::size_t>(l)]);
    CHECK(p.faces > 0);
    sum += p.area_fraction;
    if (l > 0) CHECK(p.area_fraction <= s.parts[static_cast<std::size_t>(l - 1)].area_fraction);
  }
  CHECK(sum == doctest::Approx(1.0).epsilon(1e-9));
  // The two stages, each timed from the end of the one before: both take time (CGAL casts
  // rays, then a graph cut), and together no more than the call's wall time. A lap that did
  // not restart its clock would count the SDF twice and exceed it.
  std::vector<std::string> stages;
  double staged_ms = 0;
  for (const auto& [stage, ms] : s.timings_ms) {
    stages.push_back(stage);
    CHECK(ms > 0);
    staged_ms += ms;
  }
  CHECK(stages == std::vector<std::string>{"sdf", "segmentation"});
  MESSAGE("stages ", staged_ms, " ms of a call of ", wall_ms, " ms");
  CHECK(staged_ms <= wall_ms);
  CHECK(staged_ms > 0.5 * wall_ms);  // the stages are what the call spends its time on
  CHECK(s.pf.empty());
  CHECK(s.refined.empty());
}

TEST_CASE("sdf: the same labels on repeated runs") {
  const topology& t = creature_topology();
  const sdf_segmenter sdf;
  const segmentation a = sdf(t);
  const segmentation b = sdf(t);
  CHECK(a.labels == b.labels);
}

TEST_CASE("sdf: the limbs are separated from the body") {
  const topology& t = creature_topology();
  const std::vector<int>& truth = four_limbs().labels;
  const segmentation s = sdf_segmenter{}(t);
  CHECK(s.parts.size() >= 2);
  // The body's majority segment covers little of the limbs: most limb faces lie elsewhere.
  std::map<int, std::size_t> body_votes;
  for (std::size_t f = 0; f < truth.size(); ++f)
    if (truth[f] == 0) ++body_votes[s.labels[f]];
  const int body = std::max_element(body_votes.begin(), body_votes.end(), [](auto& x, auto& y) {
                     return x.second < y.second;
                   })->first;
  std::size_t limb_faces = 0, limb_in_body = 0;
  for (std::size_t f = 0; f < truth.size(); ++f)
    if (truth[f] > 0) {
      ++limb_faces;
      limb_in_body += s.labels[f] == body;
    }
  MESSAGE("segments ", s.parts.size(), ", limb faces in the body's segment ", limb_in_body,
          " of ", limb_faces);
  CHECK(2 * limb_in_body < limb_faces);
}

TEST_CASE("sdf: min_area_fraction merges the small segments into neighbours, nothing else") {
  const topology& t = creature_topology();
  const segmentation cgal = sdf_segmenter{}(t);
  const double floor = 0.5 * cgal.parts[1].area_fraction;  // at least one segment goes
  sdf_segmenter merging;
  merging.opt.min_area_fraction = floor;
  const segmentation s = merging(t);
  MESSAGE("segments ", cgal.parts.size(), " -> ", s.parts.size());
  REQUIRE(s.parts.size() >= 1);
  CHECK(s.parts.size() < cgal.parts.size());
  for (const auto& p : s.parts) CHECK(p.area_fraction >= floor);
  // Each of CGAL's segments lies whole in one merged segment, which is connected.
  std::map<int, std::set<int>> into;
  for (std::size_t f = 0; f < t.face_count(); ++f) into[cgal.labels[f]].insert(s.labels[f]);
  for (const auto& [l, merged] : into) CHECK(merged.size() == 1);
  for (int l = 0; l < static_cast<int>(s.parts.size()); ++l) CHECK(patches(t, s.labels, l) == 1);
  // The segments above the floor keep their faces: they only gain.
  for (const auto& p : cgal.parts)
    if (p.area_fraction >= floor) {
      std::size_t kept = 0;
      const int to = *into[p.label].begin();
      for (std::size_t f = 0; f < t.face_count(); ++f) kept += cgal.labels[f] == p.label;
      CHECK(s.parts[static_cast<std::size_t>(to)].faces >= kept);
    }
  // The merge is recorded, and rebuilt from the record.
  CHECK(merging.parameters() != sdf_segmenter{}.parameters());
  CHECK(sdf_segmenter::from_parameters(merging.parameters()).opt.min_area_fraction ==
        merging.opt.min_area_fraction);
}

TEST_CASE("sdf: rebuilt from its recorded parameters") {
  sdf_segmenter a;
  a.opt.clusters = 7;
  a.opt.smoothing_lambda = 0.3;
  a.opt.cone_angle = 1.0 / 3.0;  // 17 digits read back to the same double
  a.opt.rays = 11;
  a.opt.min_area_fraction = 0.01;
  const sdf_segmenter b = sdf_segmenter::from_parameters(a.parameters());
  CHECK(b.parameters() == a.parameters());
  CHECK(b.opt.cone_angle == a.opt.cone_angle);
  CHECK(b.opt.clusters == 7);
  CHECK(sdf_segmenter::from_parameters("").parameters() == sdf_segmenter{}.parameters());
  CHECK_THROWS_AS(sdf_segmenter::from_parameters("clusters=5 colour=red"), arges::invalid_argument);
  CHECK_THROWS_AS(sdf_segmenter::from_parameters("clusters=five"), arges::invalid_argument);
  CHECK_THROWS_AS(sdf_segmenter::from_parameters("clusters=5 clusters=6"),
                  arges::invalid_argument);
  CHECK_THROWS_AS(sdf_segmenter::from_parameters("clusters"), arges::invalid_argument);
}

TEST_CASE("sdf: bad options are rejected") {
  sdf_segmenter sdf;
  sdf.opt.clusters = 0;
  CHECK_THROWS_AS(sdf(creature_topology()), arges::invalid_argument);
}
