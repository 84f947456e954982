// boidloop.State: the boids' and nodes' positions and velocities as (N, 2) float64 arrays. Arrays
// are copied in and out, so no array outlives or aliases the memory of a simulation.

#include <pybind11/operators.h>

#include <cmath>
#include <string>

#include "bindings.hpp"

namespace boidloop::python {

py::array_t<double> pairs_to_array(std::span<const double> a, std::span<const double> b) {
  const auto n = static_cast<py::ssize_t>(a.size());
  py::array_t<double> out({n, py::ssize_t{2}});
  auto w = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    w(i, 0) = a[i];
    w(i, 1) = b[i];
  }
  return out;
}

void array_to_pairs(const py::handle& array, const char* what, std::vector<double>& a,
                    std::vector<double>& b) {
  // forcecast: int or float32 arrays (and nested lists) become float64 copies.
  auto arr = py::array_t<double, py::array::forcecast>::ensure(array);
  if (!arr) throw py::type_error(std::string(what) + ": must be an (n, 2) array of numbers");
  if (arr.ndim() == 1 && arr.shape(0) == 0) arr = arr.reshape({0, 2});
  if (arr.ndim() != 2 || arr.shape(1) != 2)
    throw py::value_error(std::string(what) + ": must have shape (n, 2), not " +
                          py::str(arr.attr("shape")).cast<std::string>());
  const auto r = arr.unchecked<2>();
  const py::ssize_t n = arr.shape(0);
  a.resize(static_cast<std::size_t>(n));
  b.resize(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) {
    if (!std::isfinite(r(i, 0)) || !std::isfinite(r(i, 1)))
      throw py::value_error(std::string(what) + "[" + std::to_string(i) + "] = (" +
                            std::to_string(r(i, 0)) + ", " + std::to_string(r(i, 1)) +
                            "): must be finite");
    a[static_cast<std::size_t>(i)] = r(i, 0);
    b[static_cast<std::size_t>(i)] = r(i, 1);
  }
}

void refuse_pickle(py::handle cls, const std::string& advice) {
  const std::string name = py::str(cls.attr("__name__"));
  cls.attr("__reduce__") = py::cpp_function(
      [name, advice](const py::handle&) -> py::object {
        throw py::type_error("a " + name + " cannot be pickled: " + advice);
      },
      py::is_method(cls));
}

namespace {

State state_from_arrays(const py::handle& boid_positions, const py::handle& boid_velocities,
                        const py::handle& node_positions, const py::handle& node_velocities,
                        std::int64_t step) {
  State s;
  array_to_pairs(boid_positions, "boid_positions", s.x, s.y);
  array_to_pairs(boid_velocities, "boid_velocities", s.vx, s.vy);
  array_to_pairs(node_positions, "node_positions", s.nx, s.ny);
  array_to_pairs(node_velocities, "node_velocities", s.ux, s.uy);
  if (s.vx.size() != s.x.size())
    throw py::value_error("boid_velocities: " + std::to_string(s.vx.size()) + " rows, but " +
                          std::to_string(s.x.size()) + " boid_positions");
  if (s.ux.size() != s.nx.size())
    throw py::value_error("node_velocities: " + std::to_string(s.ux.size()) + " rows, but " +
                          std::to_string(s.nx.size()) + " node_positions");
  if (step < 0) throw py::value_error("step = " + std::to_string(step) + ": must be >= 0");
  s.step = step;
  return s;
}

}  // namespace

void bind_state(py::module_& m) {
  py::class_<State>(m, "State",
                    "Positions and velocities of the boids and of the boundary nodes (in loop "
                    "order), and the steps taken. Every array property returns a new (N, 2) "
                    "float64 array (a copy): changing it changes nothing here.")
      .def(py::init(&state_from_arrays), py::arg("boid_positions"), py::arg("boid_velocities"),
           py::arg("node_positions"), py::arg("node_velocities"), py::arg("step") = 0,
           "A state from four (N, 2) arrays (copied); the node arrays may be empty.")
      .def_property_readonly(
          "boid_positions", [](const State& s) { return pairs_to_array(s.x, s.y); },
          "(n_boids, 2) float64: x, y / R")
      .def_property_readonly(
          "boid_velocities", [](const State& s) { return pairs_to_array(s.vx, s.vy); },
          "(n_boids, 2) float64: v / v0")
      .def_property_readonly(
          "node_positions", [](const State& s) { return pairs_to_array(s.nx, s.ny); },
          "(n_nodes, 2) float64, in loop order")
      .def_property_readonly(
          "node_velocities", [](const State& s) { return pairs_to_array(s.ux, s.uy); },
          "(n_nodes, 2) float64")
      .def_property_readonly("n_boids", &State::n_boids)
      .def_property_readonly("n_nodes", &State::n_nodes)
      .def_readonly("step", &State::step, "steps taken; the time is step * dt")
      .def(
          "hash", [](const State& s) { return hash(s); },
          "FNV-1a 64 of every bit of the state, step included (the golden-hash contract)")
      .def(py::self == py::self)
      // The four arrays and the step (see params_bindings.cpp for why not py::pickle).
      .def("__reduce__",
           [](const State& s) {
             return py::make_tuple(
                 py::type::of<State>(),
                 py::make_tuple(pairs_to_array(s.x, s.y), pairs_to_array(s.vx, s.vy),
                                pairs_to_array(s.nx, s.ny), pairs_to_array(s.ux, s.uy), s.step));
           })
      .def("__repr__", [](const State& s) {
        return "State(n_boids=" + std::to_string(s.n_boids()) +
               ", n_nodes=" + std::to_string(s.n_nodes()) + ", step=" + std::to_string(s.step) +
               ")";
      });
}

}  // namespace boidloop::python
