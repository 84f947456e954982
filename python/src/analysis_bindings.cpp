// The analysis layer from Python: observables, Fourier modes, classification, the run analysis of
// summary.json and the linear theory of Sec. III C, taking and returning numpy arrays.

#include <pybind11/stl.h>

#include <string>

#include "analysis/boundary_modes.hpp"
#include "analysis/classify.hpp"
#include "analysis/linear_theory.hpp"
#include "analysis/observables.hpp"
#include "analysis/run_analysis.hpp"
#include "bindings.hpp"
#include "io/summary.hpp"

namespace boidloop::python {

namespace {

ModeAverage mode_average(const std::string& average) {
  if (average == "nodes") return ModeAverage::nodes;
  if (average == "angle") return ModeAverage::angle;
  throw py::value_error("average = '" + average + "': must be 'nodes' or 'angle'");
}

py::tuple fourier_modes(const py::handle& node_positions, int m_max, const std::string& average) {
  check_m_max(m_max);
  State s;
  array_to_pairs(node_positions, "node_positions", s.nx, s.ny);
  s.ux.assign(s.nx.size(), 0.0);
  s.uy.assign(s.nx.size(), 0.0);
  const BoundaryModes modes = boundary_modes(s, m_max, mode_average(average));
  return py::make_tuple(to_array(modes.amplitude), to_array(modes.phase));
}

// The analysis and the classification as summary.json holds them, key for key (io/summary.hpp),
// so that a notebook and a run directory speak of the same quantities by the same names;
// undefined numbers are None.
py::object from_json(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

// py::vectorize broadcasts the number arguments; Params goes by value because pybind11 2.10
// cannot pass a non-vectorised const reference.
void bind_linear_theory(py::module_& m) {
  py::module_ lt = m.def_submodule(
      "linear_theory",
      "The linear theory of boundary waves, Sec. III C (Eqs. 21-31), in units R = v0 = M_boids = "
      "1. Functions of k (k R = m for mode m) take numbers or numpy arrays and broadcast.");
  lt.def("omega2",
         py::vectorize([](Params p, double k, double b) { return theory::omega2(p, k, b); }),
         py::arg("params"), py::arg("k"), py::arg("beta_swim") = 0.0,
         "omega^2 of Eq. (24): alpha_bend k^4 / mu + T (1 - beta_swim) k^2 / mu (Eq. 22 at "
         "beta_swim = 0)");
  lt.def("phase_velocity", py::vectorize([](Params p, double k, double b) {
           return theory::phase_velocity(p, k, b);
         }),
         py::arg("params"), py::arg("k"), py::arg("beta_swim") = 0.0,
         "omega / (k v0) of Eq. (24) (Fig. 3)");
  lt.def("growth_rate", py::vectorize([](Params p, double k, double d, double b) {
           return theory::growth_rate(p, k, d, b);
         }),
         py::arg("params"), py::arg("k"), py::arg("delta_lag"), py::arg("beta_swim") = 0.0,
         "gamma(k) t_R of Eq. (30): delta_lag T k^2 / (2 mu Re omega(k))");
  lt.def("k_crit", py::vectorize([](Params p, double b) { return theory::k_crit(p, b); }),
         py::arg("params"), py::arg("beta_swim") = 0.0,
         "k_crit R of Eq. (25), where the phase velocity equals v0 (NaN if there is none)");
  lt.def("k_crit_approx", &theory::k_crit_approx, py::arg("params"),
         "k_crit R of the approximation Eq. (26)");
  lt.def("lambda_crit_eq27", &theory::lambda_crit_eq27, py::arg("params"),
         "lambda_crit / R of the numerical form Eq. (27)");
  lt.def("growth_rate_eq31",
         py::vectorize([](Params p, double d) { return theory::growth_rate_eq31(p, d); }),
         py::arg("params"), py::arg("delta_lag"), "gamma(k_crit) t_R of Eq. (31)");
  lt.def("delta_lag_from_growth",
         py::vectorize([](Params p, double g) { return theory::delta_lag_from_growth(p, g); }),
         py::arg("params"), py::arg("gamma"),
         "the delta_lag that Eq. (31) needs to give the growth rate gamma t_R");
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "_observables",
      [](const State& s, double band) {
        return observables_dict(observe(s, observe_options(band)));
      },
      py::arg("state"), py::arg("band") = 0.1);
  m.def("_fourier_modes", &fourier_modes, py::arg("node_positions"), py::arg("m_max") = 40,
        py::arg("average") = "nodes");

  m.def(
      "_classify",
      [](const std::vector<ClassifySample>& samples, const Params& p) {
        return from_json(
            io::classification_json(classify(window_of(samples, p.window), thresholds_from(p))));
      },
      py::arg("samples"), py::arg("params"));
  m.def(
      "_analyze",
      [](const std::vector<ClassifySample>& samples, const Params& p) {
        return from_json(io::analysis_json(analyze_run(p, samples)));
      },
      py::arg("samples"), py::arg("params"));
  bind_linear_theory(m);
}

}  // namespace boidloop::python
