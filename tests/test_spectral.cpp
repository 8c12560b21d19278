// tests/test_spectral.cpp: the Laplace-Beltrami operator and its spectrum
// (include/arges/spectral/laplace_beltrami.hpp) against the sphere's known eigenvalues, and its
// invariance to scale and its determinism.
#include <doctest/doctest.h>

#include <arges/mesh/topology.hpp>
#include <arges/spectral/laplace_beltrami.hpp>

#include "shapes.hpp"

using namespace arges;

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
