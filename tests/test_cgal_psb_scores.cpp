// The segmentation scores on the Princeton Segmentation Benchmark itself: each human
// segmentation scored against the other humans of its mesh must reproduce the human row of
// the benchmark folder's README.md. This checks the evaluator (segmentation/scores.hpp) on real data.
// Both cases skip when ARGES_PSB_DIR is empty. The run over all 380 meshes reads and scores
// (it does not segment): about a minute on one core, so it runs with the others.
#include <doctest/doctest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <arges/mesh/eigen_mesh.hpp>
#include <arges/segmentation/scores.hpp>
#include <arges/segmentation/seg_file.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "skip.hpp"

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
