// Tests of the hole repair (cgal/repair.hpp) on seeded holes (generate/holes.hpp) cut
// into spheres, generated creatures and PSB meshes: holes within the limits are filled by a
// faired patch, the segmentation and the EMD-CRSP ranking of the holed mesh are those of the
// closed one, and a larger opening is refused with its size or, with raised limits, filled and
// reported.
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
#include <string>
#include <vector>

#include "creature_cases.hpp"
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

TEST_CASE("holes: the generator cuts seeded discs, the same for the same seed") {
  const topology t = make_topology(test::icosphere(4));
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    CAPTURE(seed);
    const holed_mesh a = cut_holes(t, {.seed = seed}), b = cut_holes(t, {.seed = seed});
    CHECK(a.mesh.F == b.mesh.F);
    REQUIRE(a.holes.size() >= 1);
    CHECK(a.holes.size() <= 4);
    std::size_t removed = 0;
    for (const cut_hole& h : a.holes) {
      CHECK(h.boundary_edges >= 6);
      CHECK(h.boundary_edges <= 60 + 2);  // one face adds at most two edges past the target
      CHECK(h.area_fraction <= 0.025);
      removed += h.faces;
    }
    CHECK(a.kept_faces.size() + removed == t.face_count());
    CHECK_THROWS_WITH_AS(validate(a.mesh), doctest::Contains("open boundary"), invalid_mesh);
  }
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
