// Tests of the repair (include/arges/cgal/repair.hpp): the defects it mends (flipped faces,
// duplicates, non-manifold vertices and edges, small holes, extra components, zero-area faces)
// and those it refuses; the loss it allows; and the hole repair on seeded holes
// (generate/holes.hpp) cut into spheres, generated creatures and PSB meshes: holes within the
// limits are filled by a faired patch, the segmentation and the EMD-CRSP ranking of the holed
// mesh are those of the closed one, and a larger opening is refused with its size or, with
// raised limits, filled and reported.
#include <doctest/doctest.h>
#include <tbb/parallel_for.h>

#include <arges/cgal/attributes/crsp.hpp>
#include <arges/cgal/generate/creature.hpp>
#include <arges/cgal/io.hpp>
#include <arges/cgal/repair.hpp>
#include <arges/generate/holes.hpp>
#include <arges/graph/build_arg.hpp>
#include <arges/matching/arg_ground_distance.hpp>
#include <arges/retrieval/database.hpp>
#include <arges/retrieval/labels.hpp>
#include <arges/segmentation/segment.hpp>
#include <arges/segmentation/segmenter.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "creature_cases.hpp"
#include "mesh_files.hpp"
#include "shapes.hpp"
#include "skip.hpp"

using namespace arges;
namespace fs = std::filesystem;

namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// The Rand Index error (1 - RI, over face pairs as the PSB's evaluator counts them) between
// two labellings of the same faces.
double rand_index_error(const std::vector<int>& a, const std::vector<int>& b) {
  std::map<int, double> ca, cb;
  std::map<std::pair<int, int>, double> cab;
  for (std::size_t f = 0; f < a.size(); ++f) {
    ++ca[a[f]];
    ++cb[b[f]];
    ++cab[{a[f], b[f]}];
  }
  auto c2 = [](double n) { return n * (n - 1) / 2; };
  double disagree = 0;
  for (const auto& [k, n] : ca) disagree += c2(n);
  for (const auto& [k, n] : cb) disagree += c2(n);
  for (const auto& [k, n] : cab) disagree -= 2 * c2(n);
  return disagree / c2(static_cast<double>(a.size()));
}

// The closed mesh `t` with seeded holes, repaired; checks what every repair of holes must
// give and returns the repaired mesh with the holed one.
struct holed_and_repaired {
  holed_mesh holed;
  repaired_mesh repaired;
};

holed_and_repaired cut_and_repair(const topology& t, const hole_options& o) {
  holed_and_repaired h{cut_holes(t, o), {}};
  CAPTURE(o.seed);
  REQUIRE(!h.holed.holes.empty());
  h.repaired = repair(h.holed.mesh);
  const repair_report& r = h.repaired.report;
  CAPTURE(r.to_string());
  CHECK(r.input_defect == mesh_defect::open_boundary);
  CHECK(r.holes_filled == h.holed.holes.size());
  CHECK(r.holes_not_faired == 0);
  CHECK(r.components_dropped == 0);
  std::size_t largest = 0;
  double removed = 0;
  for (const cut_hole& c : h.holed.holes) {
    largest = std::max(largest, c.boundary_edges);
    removed += c.area_fraction;
    CHECK(c.boundary_edges >= o.min_edges);
    // No deeper than a hemisphere (generate/holes.hpp): a hole, not a limb cut off.
    const double hemisphere = c.boundary_length * c.boundary_length / (2 * std::numbers::pi);
    CHECK(c.area_fraction * t.area <= hemisphere * (1 + 1e-12));
  }
  CHECK(r.largest_hole_edges <= largest);
  // The patches do not balloon: at most the area cut out, and a half more.
  CHECK(r.area_fraction() <= 1.5 * removed + 0.002);
  CHECK(r.area_fraction() > 0);
  // The mesh's own faces come first, in order, on the same points.
  const Eigen::Index kept = h.holed.mesh.F.rows();
  REQUIRE(h.repaired.mesh.F.rows() > kept);
  for (Eigen::Index f = 0; f < kept; f += 97)
    for (int k = 0; k < 3; ++k)
      CHECK(h.repaired.mesh.V.row(h.repaired.mesh.F(f, k)) ==
            h.holed.mesh.V.row(h.holed.mesh.F(f, k)));
  return h;
}

// The labels of the repaired mesh's own faces (the first ones) against the closed mesh's labels
// of the same faces.
double kept_face_error(const holed_and_repaired& h, const std::vector<int>& closed_labels,
                       const std::vector<int>& repaired_labels) {
  std::vector<int> a, b;
  for (std::size_t i = 0; i < h.holed.kept_faces.size(); ++i) {
    a.push_back(closed_labels[static_cast<std::size_t>(h.holed.kept_faces[i])]);
    b.push_back(repaired_labels[i]);
  }
  return rand_index_error(a, b);
}

eigen_mesh without_faces(const eigen_mesh& m, const std::vector<char>& drop) {
  eigen_mesh out;
  std::vector<int> index(static_cast<std::size_t>(m.V.rows()), -1);
  std::vector<Eigen::RowVector3i> faces;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (!drop[static_cast<std::size_t>(f)]) faces.push_back(m.F.row(f));
  int n = 0;
  for (auto& q : faces)
    for (int k = 0; k < 3; ++k)
      if (index[static_cast<std::size_t>(q[k])] < 0) index[static_cast<std::size_t>(q[k])] = n++;
  out.V.resize(n, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    if (const int i = index[static_cast<std::size_t>(v)]; i >= 0) out.V.row(i) = m.V.row(v);
  out.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < 3; ++k)
      out.F(static_cast<Eigen::Index>(f), k) = index[static_cast<std::size_t>(faces[f][k])];
  return out;
}

// The unit sphere without the faces whose centroid has z below `z`: one round opening.
eigen_mesh cut_sphere(int levels, double z) {
  const eigen_mesh s = test::icosphere(levels);
  std::vector<char> drop(static_cast<std::size_t>(s.F.rows()), 0);
  for (Eigen::Index f = 0; f < s.F.rows(); ++f)
    drop[static_cast<std::size_t>(f)] =
        (s.V.row(s.F(f, 0)) + s.V.row(s.F(f, 1)) + s.V.row(s.F(f, 2))).z() / 3 < z;
  return without_faces(s, drop);
}

std::string refusal(const eigen_mesh& m, const repair_options& o = {}) {
  try {
    (void)repair(m, o);
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::open_boundary);
    return e.what();
  }
  return "";
}

// The icosphere with vertex v sent to (x, 0, 0).
eigen_mesh with_far_vertex(Eigen::Index v, double x) {
  eigen_mesh m = test::icosphere(3);
  m.V.row(v) << x, 0, 0;
  return m;
}

}  // namespace

TEST_CASE("loss: one vertex sent to 1e7 or 1e308 is refused, saying how much would be lost") {
  for (const double x : {1e7, 1e308}) {
    CAPTURE(x);
    const eigen_mesh m = with_far_vertex(5, x);
    try {
      (void)repair(m);
      FAIL("a repair that keeps a remnant was accepted");
    } catch (const invalid_mesh& e) {
      CHECK(contains(e.what(), "repair failed: it would remove or reshape"));
      CHECK(contains(e.what(), "of the " + std::to_string(m.F.rows()) + " faces"));
      CHECK(contains(e.what(), "above the limit of 5 %"));
    }
    // Allowed, the remnant is reported with every face lost.
    const repaired_mesh r = repair(m, {.max_loss = 1});
    CHECK(r.mesh.F.rows() < m.F.rows() / 10);
    CHECK(r.report.input_faces == static_cast<std::size_t>(m.F.rows()));
    CHECK(r.report.faces_removed ==
          static_cast<std::size_t>(m.F.rows() - r.mesh.F.rows()) + r.report.hole_faces_added);
    CHECK(r.report.face_loss() > 0.9);
    CHECK(contains(r.report.to_string(), "input faces"));
  }
  // From a file, the message names it.
  const fs::path file = fs::temp_directory_path() / "arges_far_vertex.off";
  {
    const eigen_mesh m = with_far_vertex(5, 1e7);
    std::ofstream out(file);
    out.precision(17);
    out << "OFF\n" << m.V.rows() << ' ' << m.F.rows() << " 0\n" << m.V << '\n';
    for (Eigen::Index f = 0; f < m.F.rows(); ++f)
      out << "3 " << m.F(f, 0) << ' ' << m.F(f, 1) << ' ' << m.F(f, 2) << '\n';
  }
  CHECK_THROWS_WITH_AS(read_repaired(file), doctest::Contains((file.string() + ": ").c_str()),
                       invalid_mesh);
  fs::remove(file);
}

TEST_CASE("loss: every input face is traced to a face of the repair, a removed one to its "
          "nearest") {
  // A duplicated face and a face on a repeated vertex: both removed, the others kept.
  const eigen_mesh clean = test::icosphere(2);
  eigen_mesh m = clean;
  m.F.conservativeResize(m.F.rows() + 2, 3);
  m.F.row(m.F.rows() - 2) << clean.F(7, 0), clean.F(7, 0), clean.F(7, 1);
  m.F.row(m.F.rows() - 1) = m.F.row(40);
  const repaired_mesh r = repair(m);
  CAPTURE(r.report.to_string());
  REQUIRE(r.face_of_input.size() == static_cast<std::size_t>(m.F.rows()));
  REQUIRE(r.input_of_face.size() == static_cast<std::size_t>(r.mesh.F.rows()));
  CHECK(r.report.faces_removed == static_cast<std::size_t>(m.F.rows() - r.mesh.F.rows()));
  CHECK(r.report.faces_removed == 2);
  CHECK(r.report.faces_changed == 1);  // a duplicate loses nothing of the surface
  CHECK(r.report.face_loss() < 0.05);
  // A kept input face stands for the face on its points, which stands for it (the first of a
  // duplicate pair, the other not lost); every input face's stand-in is near it.
  std::size_t kept = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const std::size_t g = r.face_of_input[static_cast<std::size_t>(f)];
    const auto centroid = [](const eigen_mesh& x, Eigen::Index i) {
      return Eigen::RowVector3d((x.V.row(x.F(i, 0)) + x.V.row(x.F(i, 1)) + x.V.row(x.F(i, 2))) /
                                3);
    };
    CHECK((centroid(m, f) - centroid(r.mesh, static_cast<Eigen::Index>(g))).norm() < 0.3);
    if (r.input_of_face[g] == static_cast<std::size_t>(f)) ++kept;
  }
  const std::size_t duplicates = 1;
  CHECK(kept == static_cast<std::size_t>(m.F.rows()) - r.report.faces_changed - duplicates);
  // Labels carried both ways: one per input face, and back to the repair's faces.
  std::vector<int> labels(static_cast<std::size_t>(r.mesh.F.rows()));
  for (std::size_t f = 0; f < labels.size(); ++f) labels[f] = static_cast<int>(f % 5);
  const std::vector<int> per_input = input_face_labels(r, labels);
  REQUIRE(per_input.size() == static_cast<std::size_t>(m.F.rows()));
  std::size_t same = 0;
  const std::vector<int> back = repaired_face_labels(r, per_input);
  for (std::size_t f = 0; f < labels.size(); ++f) same += back[f] == labels[f];
  CHECK(same >= labels.size() - r.report.faces_changed);
  CHECK_THROWS_AS(repaired_face_labels(r, labels), invalid_argument);
  // A valid mesh: no trace, face i is face i.
  const repaired_mesh v = repair(clean);
  CHECK(v.face_of_input.empty());
  CHECK(input_face_labels(v, labels) == labels);
}

TEST_CASE("loss: PSB mesh 351 loses under 1 % of its faces, and its labels are the file's") {
  const fs::path psb = test::psb_folder();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  const repaired_mesh r = read_repaired(psb / "off" / "351.off");
  CAPTURE(r.report.to_string());
  CHECK(r.face_of_input.size() == 10380);
  CHECK(r.report.input_faces == 10380);
  CHECK(r.report.faces_removed == 36);
  CHECK(r.mesh.F.rows() == 10344);
  CHECK(r.report.face_loss() < 0.01);
  CHECK(r.report.area_changed < 0.005);
  CHECK(input_face_labels(r, segment(r.topo).labels).size() == 10380);
}

TEST_CASE("holes: a hole within the limits is filled by a faired patch on the surface") {
  const topology t = make_topology(test::icosphere(4));
  const hole_options o{.seed = 3, .min_holes = 1, .max_holes = 1, .min_edges = 30,
                       .max_edges = 30, .max_area_fraction = 0.06};
  const holed_and_repaired h = cut_and_repair(t, o);
  const repair_report& r = h.repaired.report;
  CHECK(r.holes_filled == 1);
  CHECK(r.hole_vertices_added > 0);  // refined: triangles like their neighbours, not a fan
  CHECK(r.largest_hole_boundary > 0);
  CHECK(r.perimeter_ratio() < 1.0);
  // Faired: the new vertices lie near the sphere, not on the flat disc inside it.
  const Eigen::Index old_vertices = h.holed.mesh.V.rows();
  double worst = 0;
  for (Eigen::Index v = old_vertices; v < h.repaired.mesh.V.rows(); ++v)
    worst = std::max(worst, std::abs(h.repaired.mesh.V.row(v).norm() - 1));
  CHECK(worst < 0.02);
  CHECK(h.repaired.topo.area == doctest::Approx(t.area).epsilon(0.005));
  CHECK(contains(r.to_string(), "1 holes filled"));
  CHECK(contains(r.to_string(), "largest hole "));
  CHECK(contains(r.to_json(), "\"holes_filled\": 1,"));
  CHECK(contains(r.to_json(), "\"largest_hole_boundary\": "));
  CHECK(contains(r.to_json(), "\"hole_area_added\": "));
}

TEST_CASE("holes: an opening longer than the limit is refused, naming its size") {
  // The southern hemisphere removed (faces whose centroid is below the equator): a round
  // boundary would be 2 pi = 2.5 sqrt(A) long, the zigzag of whole faces is 7.05.
  const eigen_mesh cap = cut_sphere(3, 0);
  const std::string why = refusal(cap);
  CAPTURE(why);
  CHECK(contains(why, "repair failed: an opening of 48 edges, boundary length 7.05 = 2.78 "
                      "sqrt(area), above the limit of 1.5 sqrt(area) for a hole "
                      "(max_hole_perimeter; 1 boundary loop)"));
  // A cap whose opening is 0.65 sqrt(A) long (3.5 % of the area) is filled.
  const repaired_mesh r = repair(cut_sphere(4, -0.93));
  CHECK(r.report.holes_filled == 1);
  CHECK(r.report.perimeter_ratio() < 1.5);
  CHECK(r.report.perimeter_ratio() > 0.6);
  CHECK(r.topo.area == doctest::Approx(4 * 3.14159265).epsilon(0.01));
}

TEST_CASE("holes: patches above the area limit are refused, naming the area") {
  // A perimeter allowed by a raised limit, whose patch (a hemisphere's disc, faired into a
  // dome) is far above 10 % of the area.
  const eigen_mesh cap = cut_sphere(3, 0);
  const std::string why = refusal(cap, {.max_hole_perimeter = 3});
  CAPTURE(why);
  CHECK(contains(why, "repair failed: the patches of 1 hole add an area of "));
  CHECK(contains(why, "above the limit of 10 % (max_patch_area"));
}

TEST_CASE("holes: with both limits raised, a large opening is filled and reported") {
  const eigen_mesh cap = cut_sphere(3, 0);
  const repaired_mesh r = repair(cap, {.max_hole_perimeter = 3, .max_patch_area = 2});
  CAPTURE(r.report.to_string());
  CHECK(r.report.holes_filled == 1);
  CHECK(r.report.perimeter_ratio() == doctest::Approx(2.78).epsilon(0.01));
  CHECK(r.report.area_fraction() > 0.3);
  CHECK(contains(r.report.to_string(), "% of the surface"));
  validate(r.mesh);
}

TEST_CASE("holes: the repair options as a database records them, and back") {
  const repair_options d;
  CHECK(d.parameters() ==
        "max_hole_perimeter=1.5,max_patch_area=0.1,keep_largest_component=1,min_kept_fraction=0.5,"
        "max_loss=0.05");
  const repair_options o{.max_hole_perimeter = 2.25, .max_patch_area = 0.3};
  const repair_options back = repair_options::from_parameters(o.parameters());
  CHECK(back.max_hole_perimeter == 2.25);
  CHECK(back.max_patch_area == 0.3);
  CHECK(back.parameters() == o.parameters());
  CHECK(repair_options::from_parameters("").parameters() == d.parameters());
  CHECK_THROWS_AS(repair_options::from_parameters("max_hole_perimeter=x"), invalid_argument);
  CHECK_THROWS_AS(repair_options::from_parameters("depth=3"), invalid_argument);
  // Each recorded value in its declared range (repair_options::fields).
  CHECK_THROWS_WITH_AS(repair_options::from_parameters("max_loss=2"),
                       doctest::Contains("max_loss=2 is out of range [0, 1]"), invalid_argument);
  CHECK_THROWS_AS(repair_options::from_parameters("min_kept_fraction=-0.5"), invalid_argument);
  CHECK_THROWS_AS(repair_options::from_parameters("keep_largest_component=2"), invalid_argument);
}

TEST_CASE("holes: two triangles stay refused (a hole is not a missing side)") {
  eigen_mesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0;
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 0, 2, 3;
  CHECK(contains(refusal(m), "above the limit of 1.5 sqrt(area)"));
}

// The 24 creatures of the segmentation check: 1-4 holes of 6-60 edges each (seed 100 + i);
// the Rand Index error over the kept faces between the holed mesh's segmentation and the
// closed one's, and, for scale, between the closed mesh's and that of the same mesh renumbered
// (no change of the surface at all: Dijkstra's ties and rounding only).
struct creature_errors {
  std::vector<double> holed, renumbered;
  std::vector<std::string> reports;
  int sites[3] = {0, 0, 0};
};

const creature_errors& creature_scores() {
  static const creature_errors e = [] {
    creature_errors r;
    r.holed.resize(24);
    r.renumbered.resize(24);
    r.reports.resize(24);
    std::vector<std::vector<hole_site>> sites(24);
    tbb::parallel_for(0, 24, [&](int i) {
      const auto u = static_cast<std::size_t>(i);
      const creature k = make_creature(test::varied_creature(i));
      const topology t = make_topology(k.mesh);
      const auto closed = segment(t).labels;
      const holed_mesh holed = cut_holes(t, {.seed = static_cast<std::uint64_t>(100 + i)});
      const repaired_mesh rep = repair(holed.mesh);
      r.holed[u] = kept_face_error({holed, {}}, closed, segment(rep.topo).labels);
      r.reports[u] = rep.report.to_string();
      for (const cut_hole& h : holed.holes) sites[u].push_back(h.site);
      std::vector<int> face_map;
      const auto again = segment(make_topology(test::renumbered(k.mesh, nullptr, &face_map))).labels;
      std::vector<int> back(closed.size());
      for (std::size_t f = 0; f < closed.size(); ++f)
        back[f] = again[static_cast<std::size_t>(face_map[f])];
      r.renumbered[u] = rand_index_error(closed, back);
    });
    for (const auto& s : sites)
      for (hole_site h : s) ++r.sites[static_cast<int>(h)];
    return r;
  }();
  return e;
}

TEST_CASE("holes: creatures with holes at tips, on limbs and the body segment as closed") {
  const creature_errors& e = creature_scores();
  double mean = 0, worst = 0, mean_renumbered = 0, worst_renumbered = 0;
  int above = 0;
  for (std::size_t i = 0; i < e.holed.size(); ++i) {
    mean += e.holed[i] / 24;
    worst = std::max(worst, e.holed[i]);
    mean_renumbered += e.renumbered[i] / 24;
    worst_renumbered = std::max(worst_renumbered, e.renumbered[i]);
    above += e.holed[i] > 0.02 ? 1 : 0;
  }
  MESSAGE("RI error, holed vs closed: mean ", mean, ", worst ", worst, ", ", above,
          " of 24 above 0.02; renumbered vs closed: mean ", mean_renumbered, ", worst ",
          worst_renumbered);
  CHECK(mean <= 0.02);
  for (std::size_t i = 0; i < e.holed.size(); ++i) {
    CAPTURE(i);
    CHECK(e.holed[i] <= 0.02);  // each mesh, as the issue of holed scans asks
  }
  // Every site occurs: the generator cuts at tips, on limbs and on the body.
  CHECK(e.sites[0] > 0);
  CHECK(e.sites[1] > 0);
  CHECK(e.sites[2] > 0);
}

TEST_CASE("holes: a creature's repair is checked face by face") {
  creature_options c;
  c.limbs = 5;
  c.vertices = 6000;
  const topology t = make_topology(make_creature(c).mesh);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) (void)cut_and_repair(t, {.seed = seed});
}

// Two articulated PSB classes, every mesh of each; the first three meshes of each class with
// seeded holes (seed 7 + q): their EMD-CRSP distances to every mesh of the class, and the Rand
// Index error over the kept faces against the closed mesh's segmentation.
struct psb_holed {
  std::vector<std::string> names;
  std::vector<double> own, nearest_other, rand_error;
  std::vector<std::string> reports;
};

const psb_holed& psb_scores() {
  static const psb_holed e = [] {
    psb_holed r;
    const auto all = read_labels(test::psb_folder() / "labels.tsv");
    for (const std::string cls : {"Human", "FourLeg"}) {
      std::vector<labelled_mesh> members;
      for (const auto& m : all)
        if (m.label == cls) members.push_back(m);
      const attributes::crsp policy;
      using graph = arg<attributes::crsp::unary_type, attributes::crsp::binary_type>;
      std::vector<graph> graphs(members.size());
      std::vector<topology> topos(members.size());
      std::vector<std::vector<int>> labels(members.size());
      tbb::parallel_for(std::size_t{0}, members.size(), [&](std::size_t i) {
        topos[i] = read_topology(members[i].path);
        labels[i] = segment(topos[i]).labels;
        graphs[i] = build_arg(topos[i], labels[i], policy);
      });
      const auto d = policy_ground_distance(policy);
      for (std::size_t q = 0; q < 3 && q < members.size(); ++q) {
        const holed_and_repaired h = cut_and_repair(topos[q], {.seed = 7 + q});
        const auto hl = segment(h.repaired.topo).labels;
        const graph g = build_arg(h.repaired.topo, hl, policy);
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t o = 0; o < members.size(); ++o)
          if (o != q) nearest = std::min(nearest, arg_distance(g, graphs[o], d).distance);
        r.names.push_back(members[q].path.filename().string());
        r.own.push_back(arg_distance(g, graphs[q], d).distance);
        r.nearest_other.push_back(nearest);
        r.rand_error.push_back(kept_face_error(h, labels[q], hl));
        r.reports.push_back(h.repaired.report.to_string());
      }
    }
    return r;
  }();
  return e;
}

TEST_CASE("holes: PSB meshes with holes are nearer to their original than to their class") {
  if (test::psb_folder().empty()) ARGES_SKIP(test::psb_missing);
  const psb_holed& e = psb_scores();
  REQUIRE(e.names.size() == 6);
  for (std::size_t i = 0; i < e.names.size(); ++i) {
    CAPTURE(e.names[i]);
    CAPTURE(e.reports[i]);
    MESSAGE(e.names[i], ": EMD-CRSP to the original ", e.own[i], ", to the nearest other of the "
            "class ", e.nearest_other[i], "; RI error over the kept faces ", e.rand_error[i]);
    CHECK(e.own[i] < e.nearest_other[i]);
    CHECK(e.rand_error[i] <= 0.02);  // the bound of docs/results.md, "Meshes with holes", mesh by mesh
  }
}

// ---------------------------------------------------------------------------------------------
// The defects the repair mends, and those it refuses.

namespace {

using test::off;
using test::tetra_faces;
using test::tetra_points;
using test::write_file;

// `m` with the faces of `flip` traversed the other way.
eigen_mesh flipped(eigen_mesh m, const std::vector<Eigen::Index>& flip) {
  for (Eigen::Index f : flip) std::swap(m.F(f, 1), m.F(f, 2));
  return m;
}

// The faces of `m` whose centroid satisfies `pred`.
template <class P>
std::vector<Eigen::Index> faces_where(const eigen_mesh& m, P pred) {
  std::vector<Eigen::Index> out;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d c =
        (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))).transpose() / 3;
    if (pred(c)) out.push_back(f);
  }
  return out;
}

// The union of two meshes, b's vertices after a's; the vertices of b listed in `glue` as
// (b vertex, a vertex) are replaced by a's, which makes the two share them.
eigen_mesh joined(const eigen_mesh& a, const eigen_mesh& b,
                  const std::vector<std::pair<int, int>>& glue = {}) {
  std::vector<int> map(static_cast<std::size_t>(b.V.rows()), -1);
  for (const auto& [vb, va] : glue) map[static_cast<std::size_t>(vb)] = va;
  int next = static_cast<int>(a.V.rows());
  for (auto& x : map)
    if (x < 0) x = next++;
  eigen_mesh m;
  m.V.resize(next, 3);
  m.V.topRows(a.V.rows()) = a.V;
  for (Eigen::Index v = 0; v < b.V.rows(); ++v)
    if (const int w = map[static_cast<std::size_t>(v)]; w >= a.V.rows()) m.V.row(w) = b.V.row(v);
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F.topRows(a.F.rows()) = a.F;
  for (Eigen::Index f = 0; f < b.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      m.F(a.F.rows() + f, k) = map[static_cast<std::size_t>(b.F(f, k))];
  return m;
}

eigen_mesh translated(eigen_mesh m, const Eigen::RowVector3d& t) {
  m.V.rowwise() += t;
  return m;
}

mesh_defect defect_of(const eigen_mesh& m) {
  try {
    validate(m);
  } catch (const invalid_mesh& e) {
    return e.defect();
  }
  FAIL("the mesh is valid");
  return mesh_defect::empty;
}

// Checks what every repair must give: a valid closed manifold, a report that says it changed
// and names the input's defect, and the same area as `clean` within 1 %.
repaired_mesh check_repair(const eigen_mesh& broken, const eigen_mesh& clean,
                           const repair_options& options = {}) {
  const mesh_defect defect = defect_of(broken);
  repaired_mesh r = repair(broken, options);
  CAPTURE(r.report.to_string());
  CHECK(r.report.changed);
  CHECK(r.report.input_defect == defect);
  validate(r.mesh);
  CHECK(2 * r.topo.edge_vertices.size() == 3 * r.topo.faces.size());
  CHECK(r.topo.area == doctest::Approx(make_topology(clean).area).epsilon(0.01));
  CHECK(r.topo.faces.size() == static_cast<std::size_t>(r.mesh.F.rows()));
  return r;
}

}  // namespace

TEST_CASE("repair: a valid mesh passes through byte for byte") {
  for (const eigen_mesh& m : {test::icosphere(2), test::renumbered(test::icosphere(3))}) {
    const repaired_mesh r = repair(m);
    CHECK_FALSE(r.report.changed);
    CHECK(r.report.to_string() == "unchanged");
    CHECK(r.report.to_json().rfind("{\"changed\": false, \"points_merged\": 0", 0) == 0);
    REQUIRE(r.mesh.V.rows() == m.V.rows());
    REQUIRE(r.mesh.F.rows() == m.F.rows());
    CHECK(std::memcmp(r.mesh.V.data(), m.V.data(), sizeof(double) * std::size_t(m.V.size())) == 0);
    CHECK(r.mesh.F == m.F);
    CHECK(r.topo.faces.size() == static_cast<std::size_t>(m.F.rows()));
  }
}

TEST_CASE("repair: one flipped face") {
  const eigen_mesh clean = test::icosphere(2);
  const repaired_mesh r = check_repair(flipped(clean, {17}), clean);
  CHECK(r.report.faces_flipped == 1);
  CHECK(r.mesh.V.rows() == clean.V.rows());
  CHECK(r.mesh.F.rows() == clean.F.rows());
  CHECK(r.report.vertices_split == 0);
  CHECK(r.report.to_string() == "repaired (inconsistent_orientation): 1 faces flipped");
  CHECK(r.report.to_json().find("\"faces_flipped\": 1,") != std::string::npos);
  CHECK(r.report.to_json().find("\"input_defect\": \"inconsistent_orientation\"") !=
        std::string::npos);
}

TEST_CASE("repair: a flipped region, half and three quarters of the faces") {
  const eigen_mesh clean = test::icosphere(3);
  for (double z : {0.0, -0.5}) {
    CAPTURE(z);
    const auto region = faces_where(clean, [&](const Eigen::Vector3d& c) { return c.z() > z; });
    const repaired_mesh r = check_repair(flipped(clean, region), clean);
    // Outward orientation is geometric: exactly the flipped faces are turned back.
    CHECK(r.report.faces_flipped == region.size());
    CHECK(r.mesh.V.rows() == clean.V.rows());
    CHECK(r.mesh.F.rows() == clean.F.rows());
  }
}

TEST_CASE("repair: the whole mesh inside out") {
  const eigen_mesh clean = test::icosphere(2);
  std::vector<Eigen::Index> all(static_cast<std::size_t>(clean.F.rows()));
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<Eigen::Index>(f);
  // Consistent but inward: make_topology rejects it (inside_out: the Katz-Tal capacities
  // need the outward sign of the dihedral angles), and repair turns every face over.
  const repaired_mesh r = check_repair(flipped(clean, all), clean);
  CHECK(r.report.input_defect == mesh_defect::inside_out);
  CHECK(r.report.faces_flipped == static_cast<std::size_t>(clean.F.rows()));
  CHECK(r.mesh.V.rows() == clean.V.rows());
}

TEST_CASE("repair: duplicated faces, with either orientation") {
  const eigen_mesh clean = test::icosphere(2);
  for (bool reverse : {false, true}) {
    eigen_mesh m = clean;
    m.F.conservativeResize(m.F.rows() + 1, 3);
    m.F.row(m.F.rows() - 1) = clean.F.row(30);
    if (reverse) std::swap(m.F(m.F.rows() - 1, 0), m.F(m.F.rows() - 1, 1));
    const repaired_mesh r = check_repair(m, clean);
    CHECK(r.report.duplicate_faces_removed == 1);
    CHECK(r.mesh.F.rows() == clean.F.rows());
    CHECK(r.mesh.V.rows() == clean.V.rows());
    CHECK(r.report.faces_flipped == 0);
  }
}

TEST_CASE("repair: two spheres glued at one vertex") {
  // Vertex 3 of the icosphere is the antipode of vertex 0: the sphere moved by twice vertex 0
  // touches the first one at vertex 0 exactly.
  const eigen_mesh a = test::icosphere(2), small = test::icosphere(1);
  const Eigen::RowVector3d p = a.V.row(0);
  const eigen_mesh m = joined(a, translated(small, 2 * p), {{3, 0}});
  CHECK(defect_of(m) == mesh_defect::non_manifold_vertex);
  // The small sphere is a fifth of the faces and half the area: above the default max_loss.
  const repaired_mesh r = check_repair(m, a, {.max_loss = 0.5});
  CHECK(r.report.vertices_split == 1);
  CHECK(r.report.components_dropped == 1);
  CHECK(r.report.faces_dropped == static_cast<std::size_t>(small.F.rows()));
  // The vertices of the big sphere, the split copy went with the small one.
  CHECK(r.mesh.V.rows() == m.V.rows() + 1 - small.V.rows());
  CHECK(r.mesh.F.rows() == a.F.rows());

  // Without keeping the largest component, the input's error stands.
  CHECK_THROWS_AS(repair(m, {.keep_largest_component = false}), invalid_mesh);
  try {
    (void)repair(m, {.keep_largest_component = false});
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::non_manifold_vertex);
    CHECK(contains(e.what(), "repair failed: 2 connected components"));
  }
}

TEST_CASE("repair: an edge shared by four faces") {
  // A small tetrahedron glued on edge (a, b) of the sphere, outside it.
  const eigen_mesh a = test::icosphere(2);
  const int va = a.F(0, 0), vb = a.F(0, 1);
  const Eigen::RowVector3d pa = a.V.row(va), pb = a.V.row(vb);
  const Eigen::RowVector3d mid = (pa + pb) / 2, out = mid.normalized();
  eigen_mesh tet;
  tet.V.resize(4, 3);
  tet.V << pa, pb, mid + 0.2 * out + 0.1 * (pb - pa).cross(out),
      mid + 0.2 * out - 0.1 * (pb - pa).cross(out);
  tet.F.resize(4, 3);
  tet.F << 0, 1, 2, 1, 0, 3, 0, 3, 2, 1, 2, 3;
  const eigen_mesh m = joined(a, tet, {{0, va}, {1, vb}});
  CHECK(defect_of(m) == mesh_defect::non_manifold_edge);
  const repaired_mesh r = check_repair(m, a);
  CHECK(r.report.vertices_split >= 2);
  CHECK(r.report.components_dropped == 1);
  CHECK(r.report.faces_dropped == 4);
  CHECK(r.mesh.V.rows() == a.V.rows());
  CHECK(r.mesh.F.rows() == a.F.rows());
}

TEST_CASE("repair: a missing face is filled, a large hole is not") {
  const eigen_mesh clean = test::icosphere(2);
  eigen_mesh m = clean;
  m.F.row(9) = m.F.row(m.F.rows() - 1);
  m.F.conservativeResize(m.F.rows() - 1, 3);
  const repaired_mesh r = check_repair(m, clean);
  CHECK(r.report.holes_filled == 1);
  CHECK(r.report.hole_faces_added == 1);
  CHECK(r.mesh.F.rows() == clean.F.rows());

  // The southern hemisphere, removed: a hole of many edges stays and the mesh is rejected.
  const auto north = faces_where(clean, [](const Eigen::Vector3d& c) { return c.z() > 0; });
  eigen_mesh cap = clean;
  cap.F.resize(static_cast<Eigen::Index>(north.size()), 3);
  for (std::size_t i = 0; i < north.size(); ++i)
    cap.F.row(static_cast<Eigen::Index>(i)) = clean.F.row(north[i]);
  try {
    (void)repair(cap);
    FAIL("a hemisphere was repaired");
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::open_boundary);
    CHECK(contains(e.what(), "repair failed"));
  }
}

TEST_CASE("repair: several components keep the largest") {
  const eigen_mesh a = test::icosphere(2), b = test::icosphere(1);
  const eigen_mesh m = joined(a, translated(b, {5, 0, 0}));
  // A fifth of the faces and half the area: above the default max_loss.
  CHECK_THROWS_AS(repair(m), invalid_mesh);
  const repaired_mesh r = check_repair(m, a, {.max_loss = 0.5});
  CHECK(r.report.components_dropped == 1);
  CHECK(r.report.faces_dropped == static_cast<std::size_t>(b.F.rows()));
  CHECK(r.mesh.V.rows() == a.V.rows());
}

TEST_CASE("repair: a zero-area face") {
  // Edge (a, b) of face 0 split at its midpoint m on one side only, closed by the zero-area
  // triangle (m, a, b): a closed manifold with one degenerate face.
  const eigen_mesh clean = test::icosphere(2);
  eigen_mesh m = clean;
  const int a = m.F(0, 0), b = m.F(0, 1), c = m.F(0, 2);
  const int mid = static_cast<int>(m.V.rows());
  m.V.conservativeResize(mid + 1, 3);
  m.V.row(mid) = (m.V.row(a) + m.V.row(b)) / 2;
  m.F.row(0) << a, mid, c;
  m.F.conservativeResize(m.F.rows() + 2, 3);
  m.F.row(m.F.rows() - 2) << mid, b, c;
  m.F.row(m.F.rows() - 1) << mid, a, b;
  CHECK(defect_of(m) == mesh_defect::degenerate_face);
  const repaired_mesh r = check_repair(m, clean);
  CHECK(r.report.degenerate_faces_removed >= 1);
  CHECK(r.mesh.V.rows() <= m.V.rows());
}

TEST_CASE("repair: a random triangle soup is rejected with the input's error") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  eigen_mesh m;
  m.V.resize(300, 3);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V.row(v) << u(rng), u(rng), u(rng);
  m.F.resize(100, 3);
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    m.F.row(f) << static_cast<int>(3 * f), static_cast<int>(3 * f + 1), static_cast<int>(3 * f + 2);
  const mesh_defect defect = defect_of(m);
  try {
    (void)repair(m);
    FAIL("a random soup was repaired");
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == defect);
    CHECK(contains(e.what(), "repair failed: the largest of 100 connected components has 1 of"));
  }
}

TEST_CASE("repair: defects no repair addresses keep their error") {
  eigen_mesh m = test::icosphere(1);
  m.V(4, 1) = std::nan("");
  CHECK_THROWS_WITH_AS(repair(m), doctest::Contains("non-finite coordinate"), invalid_mesh);
  m = test::icosphere(1);
  m.F(3, 2) = 1000;
  CHECK_THROWS_AS(repair(m), invalid_mesh);
}

TEST_CASE("repair: from a file, with the path in the error") {
  const fs::path dup =
      write_file("dup_repair.off", off(4, 5, tetra_points + tetra_faces + "3 0 1 3\n"));
  const repaired_mesh r = read_repaired(dup);
  CHECK(r.report.duplicate_faces_removed == 1);
  CHECK(r.mesh.F.rows() == 4);
  // Two triangles: filling their hole would double the faces, so they stay open.
  const fs::path open = write_file("half.off", off(4, 2, tetra_points + "3 0 2 1\n3 0 1 3\n"));
  try {
    (void)read_repaired(open);
    FAIL("two triangles were repaired");
  } catch (const invalid_mesh& e) {
    CHECK(e.defect() == mesh_defect::open_boundary);
    CHECK(std::string(e.what()).rfind(open.string() + ": open boundary", 0) == 0);
  }
}

TEST_CASE("repair: PSB mesh 351, zero-area faces CGAL leaves, stays outward") {
  const std::string psb = test::psb_folder().string();
  if (psb.empty()) ARGES_SKIP(test::psb_missing);
  const fs::path p = fs::path(psb) / "off" / "351.off";
  const eigen_mesh m = read_mesh(p);
  CHECK(defect_of(m) == mesh_defect::degenerate_face);
  const repaired_mesh r = read_repaired(p);
  CAPTURE(r.report.to_string());
  CHECK(r.report.degenerate_faces_removed >= 1);
  CHECK(r.report.faces_flipped == 0);
  CHECK(r.mesh.V.rows() < m.V.rows());
  // Zero-area faces removed: the area is the input's.
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  CHECK(r.topo.area == doctest::Approx(area).epsilon(1e-3));
}
