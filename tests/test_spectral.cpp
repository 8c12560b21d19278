// tests/test_spectral.cpp: the Laplace-Beltrami operator and its spectrum
// (include/arges/spectral/laplace_beltrami.hpp) against the sphere's known eigenvalues, and its
// invariance to scale and its determinism.
#include <doctest/doctest.h>

#include <limits>
#include <numbers>

#include <arges/mesh/topology.hpp>
#include <arges/spectral/heat_kernel_signature.hpp>
#include <arges/spectral/laplace_beltrami.hpp>

#include "shapes.hpp"

using namespace arges;
using std::numbers::pi;

namespace {

topology sphere(double radius, int levels) {
  eigen_mesh m = arges::test::icosphere(levels);
  m.V *= radius;
  return make_topology(m);
}

}  // namespace

TEST_CASE("laplace-beltrami: the sphere's eigenvalues are l (l + 1) times its area over 4 pi") {
  const topology t = sphere(1.0, 3);
  const spectrum s = laplace_beltrami_spectrum(t, 9);
  CHECK(std::abs(s.values[0]) < 1e-6);
  // On the unit sphere l (l + 1): 2 three times, 6 five times; scaled by the area (4 pi).
  for (int k = 1; k <= 3; ++k) CHECK(s.values[k] / t.area == doctest::Approx(2).epsilon(0.02));
  for (int k = 4; k <= 8; ++k) CHECK(s.values[k] / t.area == doctest::Approx(6).epsilon(0.02));
  // M-orthonormal eigenvectors.
  const laplace_beltrami lb = make_laplace_beltrami(t);
  const Eigen::MatrixXd gram = s.vectors.transpose() * lb.mass.asDiagonal() * s.vectors;
  CHECK((gram - Eigen::MatrixXd::Identity(9, 9)).cwiseAbs().maxCoeff() < 1e-6);
}

TEST_CASE("laplace-beltrami: the spectrum does not depend on scale and is the same on every run") {
  const spectrum a = laplace_beltrami_spectrum(sphere(1.0, 2), 6);
  const spectrum b = laplace_beltrami_spectrum(sphere(3.0, 2), 6);
  for (int k = 1; k < 6; ++k) CHECK(b.values[k] == doctest::Approx(a.values[k]).epsilon(1e-8));
  const spectrum again = laplace_beltrami_spectrum(sphere(1.0, 2), 6);
  CHECK(again.values == a.values);
  CHECK(again.vectors == a.vectors);
  CHECK_THROWS_AS(laplace_beltrami_spectrum(sphere(1.0, 0), 20), invalid_argument);
}

TEST_CASE("laplace-beltrami: below 400 vertices the dense solver gives the sphere's eigenvalues too") {
  const topology t = sphere(2.0, 2);  // 162 vertices
  const spectrum s = laplace_beltrami_spectrum(t, 9);
  CHECK(std::abs(s.values[0]) < 1e-8);
  // Scale-free: l (l + 1) times 4 pi, the unit sphere's area, at any radius.
  for (int k = 1; k <= 3; ++k) CHECK(s.values[k] / (4 * pi) == doctest::Approx(2).epsilon(0.03));
  for (int k = 4; k <= 8; ++k) CHECK(s.values[k] / (4 * pi) == doctest::Approx(6).epsilon(0.05));
  const laplace_beltrami lb = make_laplace_beltrami(t);
  const Eigen::MatrixXd gram = s.vectors.transpose() * lb.mass.asDiagonal() * s.vectors;
  CHECK((gram - Eigen::MatrixXd::Identity(9, 9)).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("heat-kernel histogram: a sphere's heat is the same everywhere, on every run") {
  const heat_kernel_histogram h;
  const topology t = sphere(1.0, 3);
  const std::vector<double> x = h(t.positions, t.faces);
  REQUIRE(x.size() == h.descriptor_size());
  const auto bins = static_cast<std::size_t>(h.opt.bins);
  for (std::size_t j = 0; j < static_cast<std::size_t>(h.opt.times); ++j) {
    double sum = 0;
    for (std::size_t b = 0; b < bins; ++b) sum += x[j * bins + b];
    CHECK(sum == doctest::Approx(1).epsilon(1e-12));
    // Every vertex's log HKS at the mean: the middle bin holds the surface.
    CHECK(x[j * bins + bins / 2] + x[j * bins + bins / 2 - 1] > 0.99);
  }
  CHECK(h(t.positions, t.faces) == x);  // the same bits on every run
}

TEST_CASE("heat-kernel histogram: an ellipsoid's spreads, the same at every scale") {
  // Its poles, more curved, keep their heat longer than its waist: the histogram leaves the
  // sphere's single bin. A copy 7 times larger has the same (up to the few vertices whose
  // rounding puts them across a bin's edge).
  const heat_kernel_histogram h;
  const auto ellipsoid = [](double scale) {
    eigen_mesh m = arges::test::icosphere(3);
    m.V.col(0) *= 3;
    m.V *= scale;
    return make_topology(m);
  };
  const topology e = ellipsoid(1), big = ellipsoid(7), s = sphere(1.0, 3);
  const std::vector<double> x = h(e.positions, e.faces);
  const auto l1 = [&](const std::vector<double>& y) {
    double sum = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sum += std::abs(x[i] - y[i]);
    return sum;
  };
  const double to_sphere = l1(h(s.positions, s.faces)), to_big = l1(h(big.positions, big.faces));
  MESSAGE("L1 of the ellipsoid's histogram to the sphere's: " << to_sphere << ", to its copy 7 times larger: " << to_big);
  CHECK(to_sphere > 2);
  CHECK(to_big < 0.01);
}

TEST_CASE("heat-kernel histogram: options out of range are refused, naming the option") {
  heat_kernel_histogram h;
  const topology t = sphere(1.0, 1);
  h.opt.t_min = 3;  // above t_max
  CHECK_THROWS_WITH_AS(h(t.positions, t.faces), doctest::Contains("t_min"), invalid_argument);
  h = {};
  h.opt.bins = 1;
  CHECK_THROWS_WITH_AS(h(t.positions, t.faces), doctest::Contains("bins"), invalid_argument);
  // Values that are not finite are refused, not binned.
  h = {};
  Eigen::MatrixXd bad = Eigen::MatrixXd::Zero(4, h.opt.times);
  bad(2, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(h.histogram(bad, Eigen::VectorXd::Ones(4)), doctest::Contains("not finite"),
                       invalid_argument);
  // A surface of fewer vertices than eigenpairs uses those it has.
  h = {};
  CHECK(h(t.positions, t.faces).size() == h.descriptor_size());
}
