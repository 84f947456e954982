// Sec. III C mode by mode from Python: the complex modes of the loop's radius and of its swim
// pressure, the waves and growth of a mode's series, the pressure's transfer function, and the
// discrete loop's linear stability (docs/theory.md), taking and returning numpy arrays.

#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "analysis/complex_modes.hpp"
#include "analysis/loop_stability.hpp"
#include "analysis/mode_waves.hpp"
#include "analysis/pressure_response.hpp"
#include "bindings.hpp"
#include "core/model.hpp"

namespace boidloop::python {

namespace {

using cd = std::complex<double>;

py::array_t<cd> complex_array(const std::vector<cd>& v) {
  py::array_t<cd> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

std::vector<cd> complex_vector(const py::handle& h) {
  const auto a = py::array_t<cd, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 1) throw py::value_error("expected a 1-d array of complex numbers");
  return {a.data(), a.data() + a.size()};
}

std::vector<double> real_vector(const py::handle& h) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(h);
  if (!a || a.ndim() != 1) throw py::value_error("expected a 1-d array of numbers");
  return {a.data(), a.data() + a.size()};
}

py::dict root_dict(const theory::Root& r) {
  py::dict d;
  d["lambda"] = r.lambda;
  d["omega"] = r.omega();
  d["growth"] = r.growth();
  d["shape"] = py::make_tuple(r.shape[0], r.shape[1]);
  return d;
}

py::dict roots_dict(const theory::ModeRoots& r) {
  py::dict d;
  d["bend_ccw"] = root_dict(r.bend_ccw);
  d["bend_cw"] = root_dict(r.bend_cw);
  d["spring_ccw"] = root_dict(r.spring_ccw);
  d["spring_cw"] = root_dict(r.spring_cw);
  return d;
}

theory::Ring ring_of(const Params& p, py::object tension) {
  return tension.is_none() ? theory::free_ring(p)
                           : theory::ring_with_tension(p, tension.cast<double>());
}

void bind_loop_stability(py::module_& m) {
  py::module_ ls = m.def_submodule(
      "loop_stability",
      "The linear stability of the discrete loop (docs/theory.md): per mode m, the roots "
      "e^{lambda t} of the bending and spring branches, counter-clockwise (omega > 0) and "
      "clockwise, with the swim-pressure closure p_m = T k^2 (beta - i delta sgn(omega)) w_m.");
  ls.def(
      "ring",
      [](const Params& p, py::object tension) {
        const theory::Ring r = ring_of(p, tension);
        py::dict d;
        d["radius"] = r.radius;
        d["tension"] = r.tension;
        d["pressure"] = r.pressure;
        return d;
      },
      py::arg("params"), py::arg("tension") = py::none(),
      "the ring's radius, spring tension and balancing pressure: the boid-free equilibrium "
      "(tension None) or the circle whose springs carry `tension`");
  ls.def(
      "modes",
      [](const Params& p, int m, py::object tension, double beta, double delta, double dt) {
        const theory::Ring r = ring_of(p, tension);
        const theory::Closure c{beta, delta, r.tension};
        return roots_dict(dt > 0 ? theory::euler_map_modes(r, m, dt, c)
                                 : theory::ring_modes(r, m, c));
      },
      py::arg("params"), py::arg("m"), py::arg("tension") = py::none(), py::arg("beta") = 0.0,
      py::arg("delta") = 0.0, py::arg("dt") = 0.0,
      "the four roots of mode m as dicts (lambda, omega, growth, shape); dt > 0: of the "
      "semi-implicit Euler map, lambda = ln(z) / dt");
}

}  // namespace

void bind_modes(py::module_& m) {
  m.def(
      "_complex_modes",
      [](const State& s, int m_max) {
        check_m_max(m_max);
        return complex_array(displacement_modes(s, m_max));
      },
      py::arg("state"), py::arg("m_max") = 40);
  m.def(
      "_pressure_modes",
      [](const State& s, const Params& p, int m_max) {
        check_m_max(m_max);
        return complex_array(pressure_modes(derive(p), s, m_max));
      },
      py::arg("state"), py::arg("params"), py::arg("m_max") = 40);
  m.def(
      "_wave_frequencies",
      [](const py::handle& t, const py::handle& c) {
        const ModeWave w = wave_frequencies(real_vector(t), complex_vector(c));
        py::dict d;
        d["omega_ccw"] = w.omega_ccw;
        d["amp_ccw"] = w.amp_ccw;
        d["omega_cw"] = w.omega_cw;
        d["amp_cw"] = w.amp_cw;
        return d;
      },
      py::arg("t"), py::arg("c"));
  m.def(
      "_mode_growth",
      [](const py::handle& t, const py::handle& c, double omega) {
        const GrowthFit g = mode_growth(real_vector(t), complex_vector(c), omega);
        py::dict d;
        d["growth"] = g.growth;
        d["gamma"] = g.gamma;
        d["gamma_err"] = g.gamma_err;
        d["t_start"] = g.t_start;
        d["t_end"] = g.t_end;
        d["reason"] = g.reason;
        return d;
      },
      py::arg("t"), py::arg("c"), py::arg("omega"));
  m.def(
      "_pressure_response",
      [](const py::handle& p, const py::handle& w, double tension, double k, double omega) {
        const PressureResponse r =
            pressure_response(complex_vector(p), complex_vector(w), tension, k, omega);
        py::dict d;
        d["h"] = r.h;
        d["beta"] = r.beta;
        d["delta"] = r.delta;
        return d;
      },
      py::arg("p"), py::arg("w"), py::arg("tension"), py::arg("k"), py::arg("omega"));
  bind_loop_stability(m);
}

}  // namespace boidloop::python
