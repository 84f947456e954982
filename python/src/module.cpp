// _boidloop: the compiled part of the boidloop package (python/boidloop/__init__.py wraps it).

#include "bindings.hpp"
#include "core/checks.hpp"
#include "core/errors.hpp"
#include "io/config.hpp"
#include "io/state_csv.hpp"

PYBIND11_MODULE(_boidloop, m) {
  namespace py = pybind11;
  namespace bp = boidloop::python;
  m.doc() = "boidloop: boids in a flexible loop (Quillen, Smucker, Peshkov, PRE 101, 052618).";
  m.attr("__version__") = BOIDLOOP_VERSION;
  // Bad input is a ValueError; a simulation that blew up is a RuntimeError.
  py::register_exception<boidloop::io::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<boidloop::io::FormatError>(m, "FormatError", PyExc_ValueError);
  py::register_exception<boidloop::NonFiniteError>(m, "NonFiniteError", PyExc_RuntimeError);
  // A file that cannot be written (a trajectory, a checkpoint) is the OSError Python code expects.
  py::register_exception_translator([](std::exception_ptr e) {
    try {
      if (e) std::rethrow_exception(e);
    } catch (const boidloop::EnvironmentError& err) {
      PyErr_SetString(PyExc_OSError, err.what());
    }
  });
  bp::bind_params(m);
  bp::bind_state(m);
  bp::bind_samples(m);
  bp::bind_analysis(m);
  bp::bind_modes(m);
  bp::bind_simulation(m);
  bp::bind_runs(m);
}
