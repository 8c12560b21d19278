// python/spectral_bindings.hpp: the Laplace-Beltrami spectrum of a mesh and its heat-kernel
// signature and histogram (include/arges/spectral/), numpy arrays in and out.
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <vector>

#include "arges/spectral/heat_kernel_signature.hpp"
#include "arges/spectral/laplace_beltrami.hpp"
#include "arrays.hpp"
#include "options.hpp"

namespace arges::python {

inline py::array_t<double> vector_to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.data(), v.data() + v.size(), out.mutable_data());
  return out;
}

inline void bind_spectral(py::module_& m) {
  using namespace pybind11::literals;
  m.def(
      "laplace_beltrami_spectrum",
      [](const py::handle& v, const py::handle& f, int k) {
        const topology t = topology_of(v, f);
        spectrum s;
        {
          py::gil_scoped_release release;
          s = laplace_beltrami_spectrum(t, k);
        }
        return py::make_tuple(vector_to_numpy(s.values), to_numpy(s.vectors));
      },
      "V"_a, "F"_a = py::none(), "k"_a = 20,
      R"(laplace_beltrami_spectrum(V, F=None, k=20) -> (values, vectors)

The first k eigenpairs of the cotangent Laplace-Beltrami operator of a closed mesh with its
lumped mass (L phi = lambda M phi; spectral/laplace_beltrami.hpp): values float64 (k,),
ascending and multiplied by the surface area (free of scale; the first is 0), vectors float64
(n, k), M-orthonormal, each with its largest entry positive. The same on every run.
Raises MeshError for a mesh that is not a closed manifold, ValueError for k not in
[1, n - 2], ArithmeticError when the solver does not converge.)");
  m.def(
      "heat_kernel_signature",
      [](const py::handle& v, const py::handle& f, std::vector<double> times, int eigenpairs) {
        const topology t = topology_of(v, f);
        for (const double x : times)
          if (!(x > 0)) throw invalid_argument("heat_kernel_signature: a time that is not > 0");
        if (times.empty()) times = heat_kernel_histogram{}.time_samples();
        Eigen::MatrixXd out;
        {
          py::gil_scoped_release release;
          out = heat_kernel_signature(laplace_beltrami_spectrum(t, eigenpairs), t.area, times);
        }
        return to_numpy(out);
      },
      "V"_a, "F"_a = py::none(), "times"_a = std::vector<double>{}, "eigenpairs"_a = 20,
      R"(heat_kernel_signature(V, F=None, times=(), eigenpairs=20) -> float64 (n, len(times))

The heat-kernel signature of every vertex, sum_k exp(-lambda_k t) phi_k(x)^2, free of scale:
lambda_k times the area, phi_k^2 times the area, t in units of the area
(spectral/heat_kernel_signature.hpp). times: () for the 12 of the histogram, log-spaced in
[0.02, 2]. Raises as laplace_beltrami_spectrum does, and ValueError for a time that is not > 0.)");
  m.def(
      "heat_kernel_histogram",
      [](const py::handle& v, const py::handle& f, const py::kwargs& options) {
        heat_kernel_histogram h;
        refuse_left(set_struct_options(h.opt, option_pairs(options), "heat_kernel_histogram"),
                    "heat_kernel_histogram");
        const topology t = topology_of(v, f);
        std::vector<double> x;
        {
          py::gil_scoped_release release;
          x = h(t.positions, t.faces);
        }
        py::array_t<double> out({static_cast<py::ssize_t>(h.opt.times), static_cast<py::ssize_t>(h.opt.bins)});
        std::copy(x.begin(), x.end(), out.mutable_data());
        return out;
      },
      "V"_a, "F"_a = py::none(),
      (R"(heat_kernel_histogram(V, F=None, **options) -> float64 (times, bins)

The whole surface's heat-kernel histogram, the intrinsic part of the default's global
descriptor (crsp+profile's hks_weight): per time, the share of the area whose log HKS less its
mean falls in each bin; each row sums to 1. The L1 distance of two compares two shapes and not
their poses. Raises as laplace_beltrami_spectrum does, TypeError or ValueError for an option
of the wrong type or out of its range.
options (the fields of arges::heat_kernel_histogram::options):
)" + struct_doc(heat_kernel_histogram::options{}))
          .c_str());
}

}  // namespace arges::python
