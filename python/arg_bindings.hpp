// python/arg_bindings.hpp: the attributed relational graph of a segmentation (`arg`, the `ARG`
// type, picklable) and the Earth Mover's Distance between two (`distance`, with the part pairs
// of the match).
#pragma once

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "arrays.hpp"
#include "interrupt.hpp"
#include "options.hpp"
#include "policies.hpp"

namespace arges::python {

// An ARG as Python holds it (the interface is abstract: pybind11 holds it by shared_ptr).
using arg_handle = std::shared_ptr<const any_arg>;

inline arg_handle make_arg(const py::handle& v, const py::handle& f, const py::handle& labels,
                           const std::string& attributes, const py::kwargs& options) {
  return with_attributes_type(attributes, [&]<class P>(std::type_identity<P>) {
    const P policy = attributes_from<P>(option_pairs(options), "arg");  // before the work
    const topology t = topology_of(v, f);
    const std::vector<int> l = labels_from(labels, t.face_count(), "labels");
    return run_interruptible([&] { return arg_handle(build_any_arg(t, l, policy)); });
  });
}

inline py::dict pair_dict(const part_pair& p) {
  using namespace pybind11::literals;
  const auto node = [](index_t i) -> py::object {
    if (i == part_pair::unmatched) return py::none();
    return py::int_(i);
  };
  return py::dict("a"_a = node(p.a), "b"_a = node(p.b), "flow"_a = p.flow, "cost"_a = p.cost,
                  "share"_a = p.share);
}

inline py::object arg_distance(const arg_handle& g, const arg_handle& h, bool with_pairs,
                               const std::string& amplifier, const std::string& weights) {
  using namespace pybind11::literals;
  const node_weights w = node_weights::from_name(weights);
  std::pair<double, std::optional<correspondence>> r;
  {
    py::gil_scoped_release release;
    r = g->distance(*h, with_pairs, amplifier, w);
  }
  if (!with_pairs) return py::float_(r.first);
  py::list matched, deleted;
  for (const auto& p : r.second->matched) matched.append(pair_dict(p));
  for (const auto& p : r.second->deleted) deleted.append(pair_dict(p));
  return py::make_tuple(r.first, py::dict("distance"_a = r.second->distance,
                                          "matched"_a = matched, "deleted"_a = deleted));
}

// The options of every attribute set, from their declarations, for arg()'s docstring.
inline std::string attribute_options_doc() {
  std::string out;
  std::apply(
      [&](const auto&... p) {
        ((out +=
          options_doc(p).empty() ? std::string() : std::string(p.name) + ":\n" + options_doc(p)),
         ...);
      },
      offered_attributes{});
  return out;
}

inline py::list attribute_arrays(const std::vector<std::vector<double>>& values) {
  py::list out;
  for (const auto& u : values)
    out.append(py::array_t<double>(static_cast<py::ssize_t>(u.size()), u.data()));
  return out;
}

inline void bind_args(py::module_& m) {
  using namespace pybind11::literals;
  py::class_<any_arg, std::shared_ptr<any_arg>>(
      m, "ARG",
      "An attributed relational graph: node 0 the core, nodes 1..k the protrusions, with the "
      "attribute policy that built it. Picklable.")
      .def_property_readonly("attributes", &any_arg::attributes,
                             "The attribute policy's name (mpeg7, crsp, profile, crsp+profile)")
      .def_property_readonly("parameters", &any_arg::parameters,
                             "The attribute policy's parameters, as a database file records them")
      .def_property_readonly("node_count", &any_arg::node_count, "Nodes, the core included")
      .def_property_readonly(
          "protrusion_count", [](const any_arg& g) { return g.node_count() - 1; },
          "Nodes but the core")
      .def_property_readonly(
          "unary", [](const any_arg& g) { return attribute_arrays(g.unary()); },
          "The unary attributes of each node (a float64 array per node)")
      .def_property_readonly(
          "binary", [](const any_arg& g) { return attribute_arrays(g.binary()); },
          "The binary attributes of each node's edge to the core (empty arrays for the core and "
          "for policies without)")
      .def("__eq__", [](const any_arg& a, const any_arg& b) { return a.equals(b); },
           "Same policy, parameters and attributes")
      .def(py::pickle(
          [](const any_arg& g) {
            return py::make_tuple(g.attributes(), g.parameters(), py::bytes(g.bytes()));
          },
          [](const py::tuple& state) {
            if (state.size() != 3) throw invalid_argument("a pickled ARG of another format");
            return read_any_arg(state[0].cast<std::string>(), state[1].cast<std::string>(),
                                state[2].cast<std::string>());
          }))
      .def("__repr__", [](const any_arg& g) {
        return "<arges.ARG: " + g.attributes() + ", " + std::to_string(g.node_count()) +
               " nodes>";
      });

  m.def("arg", &make_arg, "V"_a, "F"_a, "labels"_a, py::kw_only(), "attributes"_a = "crsp+profile",
        (R"(arg(V, F, labels, *, attributes="crsp+profile", **attribute_options) -> ARG

The ARG of the segmentation `labels` (one int per face, 0 the core) of the mesh V, F.
attributes: "crsp+profile" (default, as the tool), "crsp", "mpeg7", "profile" or
"crsp+profile+edges";
attribute_options: the policy's options by the names of their C++ fields, as
`arges index --attribute-options` takes them (spheres=16, bandwidth=8 for crsp;
profile_weight=0.5 for crsp+profile, ...), set on the defaults, typed as segment()'s. The GIL
is released. A database's own graph of a mesh (its segmentation's arg_labels and, when it
fuses, the whole object's attributes) is Database.arg_of.
)" + attribute_options_doc())
            .c_str());

  m.def("distance", &arg_distance, "g"_a, "h"_a, "correspondence"_a = false,
        "amplifier"_a = "power", "node_weights"_a = "uniform",
        R"(distance(g, h, correspondence=False, amplifier="power", node_weights="uniform") -> float | (float, dict)

The Earth Mover's Distance between two ARGs of the same attributes (eq. 3), under the ground
distance of their policy (eqs. 4-5, amplifier "power" or "coefficient" as `arges query
--amplifier`) with node weights "uniform" (the paper), "area", "sqrt_area" or "area^E" (as
`arges query --node-weights`). With correspondence=True (uniform weights only), also the
part pairs of the match (arges::correspond):
{"distance", "matched": [{"a", "b", "flow", "cost", "share"}, ...], "deleted": [...]}, a or b
None for a part matched to a delete node. Raises ValueError for ARGs of different attributes.
This is the parts' distance alone: a database that fuses a global distance (its
fusion["weight"] > 0, the default) ranks by Database.distance, which adds it.)");
}

}  // namespace arges::python
