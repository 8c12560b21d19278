// Tests of the generated creatures (arges/cgal/generate/creature.hpp): closed manifolds with one
// labelled part per limb, deterministic, and with their protrusion-function maxima at the limb
// tips.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <algorithm>
#include <queue>
#include <set>
#include <vector>

using namespace arges;

namespace {

// Six times the enclosed volume: positive when the faces are oriented outward.
double signed_volume6(const eigen_mesh& m) {
  double v = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    v += a.dot(b.cross(c));
  }
  return v;
}

// Number of connected patches of the faces labelled `label`, through the dual graph.
int patches(const topology& t, const std::vector<int>& labels, int label) {
  std::vector<char> seen(t.face_count(), 0);
  int count = 0;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    if (labels[f] != label || seen[f]) continue;
    ++count;
    std::queue<index_t> q;
    q.push(static_cast<index_t>(f));
    seen[f] = 1;
    while (!q.empty()) {
      const index_t g = q.front();
      q.pop();
      for (index_t h : t.face_neighbors[g])
        if (labels[h] == label && !seen[h]) {
          seen[h] = 1;
          q.push(h);
        }
    }
  }
  return count;
}

// The vertex of largest pf among the vertices of the faces labelled `label` (-1: all faces).
index_t argmax_on(const topology& t, const std::vector<int>& labels, const std::vector<double>& pf,
                  int label) {
  index_t best = -1;
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    if (label >= 0 && labels[f] != label) continue;
    for (index_t v : t.faces[f])
      if (best < 0 || pf[v] > pf[best] || (pf[v] == pf[best] && v < best)) best = v;
  }
  return best;
}

// Each limb's pf maximum lies on its tip cap, and the global maximum on some limb's cap: the
// cap of a limb of radius r is the set of points within r of its tip point (its apex).
void check_maxima_at_tips(const creature& c, const topology& t, const std::vector<double>& pf,
                          double limb_radius) {
  const int k = static_cast<int>(c.tips.size());
  for (int i = 1; i <= k; ++i) {
    CAPTURE(i);
    const index_t v = argmax_on(t, c.labels, pf, i);
    CHECK((t.positions[v] - c.tips[i - 1]).norm() < limb_radius);
  }
  const index_t g = argmax_on(t, c.labels, pf, -1);
  double nearest = 1e300;
  for (const auto& tip : c.tips) nearest = std::min(nearest, (t.positions[g] - tip).norm());
  CHECK(nearest < limb_radius);
}

}  // namespace

TEST_CASE("creatures are closed oriented manifolds with one patch per part, k = 0..8") {
  for (int k = 0; k <= 8; ++k) {
    for (double bend : {0.0, 0.8}) {
      CAPTURE(k);
      CAPTURE(bend);
      // Odd k: an elongated, flattened body with thin jittered limbs.
      const bool odd = k % 2 == 1;
      const creature c = make_creature({.limbs = k,
                                        .body_axes = odd ? Eigen::Vector3d(1.5, 1, 0.7)
                                                         : Eigen::Vector3d(1, 1, 1),
                                        .limb_radius = odd ? 0.12 : 0.25,
                                        .bend = bend,
                                        .jitter = odd ? 0.2 : 0.0,
                                        .vertices = 1500});
      topology t;
      REQUIRE_NOTHROW(t = make_topology(c.mesh));  // closed, manifold, oriented, one component
      // Genus 0: Euler characteristic 2.
      CHECK(static_cast<long>(t.vertex_count()) - static_cast<long>(t.edge_count()) +
                static_cast<long>(t.face_count()) == 2);
      CHECK(signed_volume6(c.mesh) > 0);
      REQUIRE(c.labels.size() == t.face_count());
      REQUIRE(c.tips.size() == static_cast<std::size_t>(k));
      const std::set<int> used(c.labels.begin(), c.labels.end());
      CHECK(used.size() == static_cast<std::size_t>(k + 1));
      CHECK(*used.begin() == 0);
      CHECK(*used.rbegin() == k);
      for (int label = 0; label <= k; ++label) {
        CAPTURE(label);
        CHECK(patches(t, c.labels, label) == 1);
      }
      // Each tip is on the surface: some vertex is within a few edge lengths of it.
      for (const auto& tip : c.tips) {
        double nearest = 1e300;
        for (const auto& p : t.positions) nearest = std::min(nearest, (p - tip).norm());
        CHECK(nearest < 2 * t.mean_edge_length);
      }
    }
  }
}

TEST_CASE("creatures are deterministic, and the seed changes only jittered creatures") {
  const creature_options opt{.limbs = 5, .bend = 0.5, .jitter = 0.2, .vertices = 2000};
  const creature a = make_creature(opt);
  const creature b = make_creature(opt);
  CHECK(a.mesh.V == b.mesh.V);
  CHECK(a.mesh.F == b.mesh.F);
  CHECK(a.labels == b.labels);
  creature_options other = opt;
  other.seed = 2;
  const creature c = make_creature(other);
  CHECK(c.tips != a.tips);
  other.jitter = 0;
  const creature d = make_creature(other);
  creature_options first = other;
  first.seed = 1;
  CHECK(make_creature(first).mesh.V == d.mesh.V);
}

TEST_CASE("the vertex count follows the request within 25 percent") {
  for (int limbs : {0, 4, 8})
    for (int n : {2000, 8000}) {
      CAPTURE(limbs);
      CAPTURE(n);
      const creature c = make_creature({.limbs = limbs, .bend = 0.5, .vertices = n});
      CHECK(static_cast<double>(c.mesh.V.rows()) > 0.75 * n);
      CHECK(static_cast<double>(c.mesh.V.rows()) < 1.25 * n);
    }
}

TEST_CASE("bad creature options are rejected") {
  CHECK_THROWS_AS(make_creature({.limbs = 9}), arges::invalid_argument);
  CHECK_THROWS_AS(make_creature({.limbs = -1}), arges::invalid_argument);
  CHECK_THROWS_AS(make_creature({.limb_radius = 0}), arges::invalid_argument);
  CHECK_THROWS_AS(make_creature({.vertices = 10}), arges::invalid_argument);
}

TEST_CASE("the pf maxima of a generated creature lie on its limb tips") {
  SUBCASE("exact, small creature") {
    const creature c = make_creature({.limbs = 4, .bend = 0.6, .vertices = 1500});
    const topology t = make_topology(c.mesh);
    check_maxima_at_tips(c, t, protrusion::exact{}(t), 0.25);
  }
  SUBCASE("sampled, k = 1..8, straight and bent, jittered") {
    for (int k = 1; k <= 8; ++k)
      for (double bend : {0.0, 0.9}) {
        CAPTURE(k);
        CAPTURE(bend);
        const creature c =
            make_creature({.limbs = k, .bend = bend, .jitter = 0.15, .vertices = 3000,
                           .seed = static_cast<unsigned>(k)});
        const topology t = make_topology(c.mesh);
        check_maxima_at_tips(c, t, protrusion::sampled{}(t), 0.25);
      }
  }
}
