// The analysis layer from Python: observables, Fourier modes, samples, classification, the run
// analysis of summary.json and the linear theory of Sec. III C, taking and returning numpy arrays.

#include <pybind11/stl.h>

#include <string>

#include "analysis/boundary_modes.hpp"
#include "analysis/classify.hpp"
#include "analysis/linear_theory.hpp"
#include "analysis/observables.hpp"
#include "analysis/run_analysis.hpp"
#include "bindings.hpp"

namespace boidloop::python {

namespace {

py::array_t<double> to_array(const std::vector<double>& v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

ObserveOptions observe_options(double band) {
  if (!(band > 0)) throw py::value_error("band = " + std::to_string(band) + ": must be > 0");
  return ObserveOptions{band};
}

ModeAverage mode_average(const std::string& average) {
  if (average == "nodes") return ModeAverage::nodes;
  if (average == "angle") return ModeAverage::angle;
  throw py::value_error("average = '" + average + "': must be 'nodes' or 'angle'");
}

void check_m_max(int m_max) {
  if (m_max < 0 || m_max > 100000)
    throw py::value_error("m_max = " + std::to_string(m_max) + ": must be in [0, 100000]");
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

py::dict classification_dict(const Classification& c) {
  py::dict d;
  d["flock"] = c.flock;
  d["boundary"] = c.boundary;
  d["sprocket_m"] = c.sprocket_m;
  d["boundary_rotating"] = c.boundary_rotating;
  d["reason"] = c.reason;
  d["t_start"] = c.t_start;
  d["t_end"] = c.t_end;
  d["n_samples"] = c.n_samples;
  d["max_escaped"] = c.max_escaped;
  d["polarization"] = c.polarization;
  d["dispersion"] = c.dispersion;
  d["boid_tangential"] = c.boid_tangential;
  d["angular_momentum"] = c.angular_momentum;
  d["node_tangential"] = c.node_tangential;
  d["border_fraction"] = c.border_fraction;
  d["dominant_m"] = c.dominant_m;
  d["dominant_relative"] = c.dominant_relative;
  d["second_relative"] = c.second_relative;
  return d;
}

py::dict growth_dict(const GrowthFit& g) {
  py::dict d;
  d["growth"] = g.growth;
  d["gamma"] = g.gamma;
  d["gamma_err"] = g.gamma_err;
  d["t_start"] = g.t_start;
  d["t_end"] = g.t_end;
  d["reason"] = g.reason;
  d["rise"] = g.rise;
  d["r2"] = g.r2;
  d["n_points"] = g.n_points;
  return d;
}

py::dict analysis_dict(const RunAnalysis& a) {
  py::dict means = observables_dict(a.means.obs);
  means["t_start"] = a.means.t_start;
  means["t_end"] = a.means.t_end;
  means["n_samples"] = a.means.n_samples;
  means["band_3_7"] = a.means.band_3_7;
  means["band_10_20"] = a.means.band_10_20;
  py::dict dominant;
  dominant["m"] = a.dominant.m;
  dominant["amplitude"] = a.dominant.amplitude;
  dominant["relative"] = a.dominant.relative;
  py::dict theory;
  theory["k_crit_R"] = a.theory.k_crit_R;
  theory["lambda_crit_over_R"] = a.theory.lambda_crit_over_R;
  theory["lambda_crit_eq27"] = a.theory.lambda_crit_eq27;
  theory["m_crit"] = a.theory.m_crit;
  theory["delta_lag_3_7"] = a.theory.delta_lag_3_7;
  theory["delta_lag_10_20"] = a.theory.delta_lag_10_20;
  py::dict d;
  d["means"] = means;
  d["classification"] = classification_dict(a.classification);
  d["dominant"] = dominant;
  d["growth_3_7"] = growth_dict(a.growth_3_7);
  d["growth_10_20"] = growth_dict(a.growth_10_20);
  d["theory"] = theory;
  return d;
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

namespace {

// The fields of Observables by name, in the order of the struct.
struct ObservableField {
  const char* name;
  double (*get)(const Observables&);
  bool integer;
};

constexpr ObservableField kObservableFields[] = {
    {"mean_speed", [](const Observables& o) { return o.mean_speed; }, false},
    {"polarization", [](const Observables& o) { return o.polarization; }, false},
    {"boid_tangential", [](const Observables& o) { return o.boid_tangential; }, false},
    {"node_tangential", [](const Observables& o) { return o.node_tangential; }, false},
    {"perimeter", [](const Observables& o) { return o.perimeter; }, false},
    {"area", [](const Observables& o) { return o.area; }, false},
    {"escaped", [](const Observables& o) { return static_cast<double>(o.escaped); }, true},
    {"rotation", [](const Observables& o) { return static_cast<double>(o.rotation); }, true},
    {"angular_momentum", [](const Observables& o) { return o.angular_momentum; }, false},
    {"dispersion", [](const Observables& o) { return o.dispersion; }, false},
    {"area_ratio", [](const Observables& o) { return o.area_ratio; }, false},
    {"perimeter_ratio", [](const Observables& o) { return o.perimeter_ratio; }, false},
    {"border_fraction", [](const Observables& o) { return o.border_fraction; }, false},
    {"max_spring_strain", [](const Observables& o) { return o.max_spring_strain; }, false},
};

}  // namespace

py::dict observables_dict(const Observables& o) {
  py::dict d;
  for (const auto& f : kObservableFields) {
    if (f.integer)
      d[f.name] = static_cast<long long>(f.get(o));
    else
      d[f.name] = f.get(o);
  }
  return d;
}

py::dict samples_to_dict(std::span<const ClassifySample> samples) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  const py::ssize_t modes = samples.empty() ? 0 : samples.front().modes.m_max() + 1;
  py::array_t<std::int64_t> step(n);
  py::array_t<double> t(n), amplitude({n, modes}), phase({n, modes});
  for (py::ssize_t i = 0; i < n; ++i) {
    const ClassifySample& s = samples[static_cast<std::size_t>(i)];
    step.mutable_at(i) = s.step;
    t.mutable_at(i) = s.t;
    for (py::ssize_t m = 0; m < modes; ++m) {
      amplitude.mutable_at(i, m) = s.modes.amplitude[static_cast<std::size_t>(m)];
      phase.mutable_at(i, m) = s.modes.phase[static_cast<std::size_t>(m)];
    }
  }
  py::dict d;
  d["step"] = step;
  d["t"] = t;
  for (const auto& f : kObservableFields) {
    // Integer observables too as float64, so that every column can be plotted alike.
    py::array_t<double> column(n);
    for (py::ssize_t i = 0; i < n; ++i)
      column.mutable_at(i) = f.get(samples[static_cast<std::size_t>(i)].obs);
    d[f.name] = column;
  }
  d["amplitude"] = amplitude;
  d["phase"] = phase;
  return d;
}

void bind_analysis(py::module_& m) {
  m.def(
      "_observables",
      [](const State& s, double band) {
        return observables_dict(observe(s, observe_options(band)));
      },
      py::arg("state"), py::arg("band") = 0.1);
  m.def("_fourier_modes", &fourier_modes, py::arg("node_positions"), py::arg("m_max") = 40,
        py::arg("average") = "nodes");

  py::class_<ClassifySample>(m, "Sample",
                             "One sample of a run: its step, time, observables and Fourier "
                             "modes (what the classifier reads).")
      .def_readonly("step", &ClassifySample::step)
      .def_readonly("t", &ClassifySample::t)
      .def_property_readonly("observables",
                             [](const ClassifySample& s) { return observables_dict(s.obs); })
      .def_property_readonly(
          "amplitude", [](const ClassifySample& s) { return to_array(s.modes.amplitude); },
          "A_m / R, m = 0..m_max (float64)")
      .def_property_readonly(
          "phase", [](const ClassifySample& s) { return to_array(s.modes.phase); },
          "phi_m in [-pi, pi]")
      .def("__repr__", [](const ClassifySample& s) {
        return "Sample(step=" + std::to_string(s.step) + ", t=" + std::to_string(s.t) + ")";
      });
  m.def(
      "_sample",
      [](const State& s, double t, int m_max, double band) {
        check_m_max(m_max);
        return make_sample(s, t, m_max, observe_options(band));
      },
      py::arg("state"), py::arg("t"), py::arg("m_max") = 40, py::arg("band") = 0.1);
  m.def(
      "_classify",
      [](const std::vector<ClassifySample>& samples, const Params& p) {
        return classification_dict(classify(window_of(samples, p.window), thresholds_from(p)));
      },
      py::arg("samples"), py::arg("params"));
  m.def(
      "_analyze",
      [](const std::vector<ClassifySample>& samples, const Params& p) {
        return analysis_dict(analyze_run(p, samples));
      },
      py::arg("samples"), py::arg("params"));
  m.def("_samples_to_dict",
        [](const std::vector<ClassifySample>& samples) { return samples_to_dict(samples); });
  bind_linear_theory(m);
}

}  // namespace boidloop::python
