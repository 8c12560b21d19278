// Tests of the pictures (include/arges/draw): vertex clustering, orthographic pictures and the
// colours of matched parts.
#include <doctest/doctest.h>

#include <arges/arges.hpp>
#include <arges/draw/correspondence_svg.hpp>
#include <arges/draw/orthographic_svg.hpp>
#include <arges/draw/vertex_clustering.hpp>
#include <algorithm>
#include <cstdint>
#include <sstream>
#include <string>

#include "shapes.hpp"

using namespace arges;

namespace {

// A unit sphere of 20480 faces, its northern faces labelled 1, the others 0.
picture_mesh labelled_sphere() {
  const topology t = make_topology(test::icosphere(5));
  std::vector<int> labels(t.face_count());
  for (std::size_t f = 0; f < t.face_count(); ++f) {
    const auto& q = t.faces[f];
    labels[f] = (t.positions[q[0]] + t.positions[q[1]] + t.positions[q[2]]).z() > 0 ? 1 : 0;
  }
  return picture_mesh::of(t, labels);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("vertex clustering: fewer faces, each part kept where it was, deterministic") {
  const picture_mesh m = labelled_sphere();
  REQUIRE(m.faces.size() == 20480);
  const picture_mesh c = cluster_vertices(m, 16);
  CHECK(c.faces.size() < m.faces.size() / 4);
  CHECK(c.faces.size() > 500);
  REQUIRE(c.labels.size() == c.faces.size());
  std::size_t north = 0;
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const auto& q = c.faces[f];
    const Eigen::Vector3d centre = (c.positions[q[0]] + c.positions[q[1]] + c.positions[q[2]]) / 3;
    CHECK(centre.norm() > 0.85);  // still on the sphere
    CHECK(centre.norm() < 1.0 + 1e-12);
    // A face far from the equator has the label of its hemisphere (a cell is 1/8 of the radius).
    if (std::abs(centre.z()) > 0.2) CHECK(c.labels[f] == (centre.z() > 0 ? 1 : 0));
    north += c.labels[f] == 1 ? 1 : 0;
  }
  CHECK(north > c.faces.size() / 3);
  CHECK(north < 2 * c.faces.size() / 3);
  // Orientation is kept: the normals point outwards.
  for (std::size_t f = 0; f < c.faces.size(); ++f) {
    const auto& q = c.faces[f];
    CHECK(c.normal(f).dot(c.positions[q[0]] + c.positions[q[1]] + c.positions[q[2]]) > 0);
  }
  const picture_mesh again = cluster_vertices(m, 16);
  CHECK(again.faces == c.faces);
  CHECK(again.labels == c.labels);
  CHECK(cluster_vertices(m, 1).faces.size() == m.faces.size());  // no cells: unchanged
}

TEST_CASE("orthographic pictures: the faces facing the viewer, hatched parts hatched") {
  const picture_mesh m = labelled_sphere();
  std::ostringstream one, two;
  const auto style = [](int label) { return part_style{part_colour(label), label == 1}; };
  write_picture_svg(one, m, style, 240, 1, "h1");
  write_picture_svg(two, m, style, 240, 2, "h2");
  // A sphere shows half its faces to each view; the northern ones (half) are hatched.
  const std::size_t drawn = count(one.str(), "<path color=");
  CHECK(drawn * 100 > 45 * m.faces.size());
  CHECK(drawn * 100 < 55 * m.faces.size());
  const std::size_t hatched = count(one.str(), "fill=\"url(#h1)\"");
  CHECK(hatched * 10 > 4 * drawn);
  CHECK(hatched * 10 < 6 * drawn);
  CHECK(count(two.str(), "<path color=") * 10 > 19 * drawn);
  CHECK(count(one.str(), "<pattern id=\"h1\"") == 1);
  // Every point lies inside the picture.
  const orthographic_views v(m.bounding_box(), 240, 2, 0, 0);
  for (int view = 0; view < 2; ++view)
    for (const auto& p : m.positions) {
      const auto x = v.project(view, p);
      CHECK(x[0] >= view * 240);
      CHECK(x[0] <= (view + 1) * 240);
      CHECK(x[1] >= 0);
      CHECK(x[1] <= 240);
    }
}

TEST_CASE("match colours: a pair in one colour, the first object's, and no counterpart hatched") {
  correspondence c;
  c.matched = {{0, 0, 0.25, 0.1, 0}, {1, 2, 0.25, 0.2, 0}, {2, 1, 0.2, 0.3, 0},
               {3, 1, 0.05, 0.3, 0}};  // part 3 of A sends a little to B's 1 too
  c.deleted = {{4, part_pair::unmatched, 0.25, 0.9, 0}, {part_pair::unmatched, 3, 0.25, 0.9, 0}};
  const auto [a, b] = match_styles(c, 5, 4);
  REQUIRE(a.size() == 5);
  REQUIRE(b.size() == 4);
  CHECK(a[0].rgb == part_colour(0));
  CHECK(b[0].rgb == part_colour(0));
  CHECK(a[1].rgb == part_colour(1));
  CHECK(b[2].rgb == part_colour(1));
  CHECK(a[2].rgb == part_colour(2));
  CHECK(b[1].rgb == part_colour(2));  // the larger flow (A's 2) gives B's 1 its colour
  CHECK(a[3].rgb == part_colour(3));
  CHECK_FALSE(a[3].hatched);
  CHECK(a[4].hatched);
  CHECK(b[3].hatched);
  for (std::size_t i = 0; i < 4; ++i) CHECK_FALSE(b[i].hatched != (i == 3));
}
