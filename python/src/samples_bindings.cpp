// boidloop.Sample and the time series of a run as numpy arrays: samples to a dict of columns and
// back, so that classify() and analyze() read arrays as well as Sample lists.

#include <pybind11/stl.h>

#include <cmath>
#include <span>
#include <string>
#include <utility>

#include "analysis/boundary_modes.hpp"
#include "analysis/classify.hpp"
#include "bindings.hpp"

namespace boidloop::python {

namespace {

// The fields of Observables by name, in the order of the struct; the names are summary.json's
// (io/summary.cpp, observables_json), so that a notebook and a run's files agree.
struct ObservableField {
  const char* name;
  double Observables::*real;
  int Observables::*integer;
};

constexpr ObservableField kObservableFields[] = {
    {"mean_speed", &Observables::mean_speed, nullptr},
    {"polarization", &Observables::polarization, nullptr},
    {"boid_tangential", &Observables::boid_tangential, nullptr},
    {"node_tangential", &Observables::node_tangential, nullptr},
    {"perimeter", &Observables::perimeter, nullptr},
    {"area", &Observables::area, nullptr},
    {"escaped", nullptr, &Observables::escaped},
    {"rotation", nullptr, &Observables::rotation},
    {"angular_momentum", &Observables::angular_momentum, nullptr},
    {"dispersion", &Observables::dispersion, nullptr},
    {"area_over_piR2", &Observables::area_ratio, nullptr},
    {"perimeter_over_2piR", &Observables::perimeter_ratio, nullptr},
    {"border_fraction", &Observables::border_fraction, nullptr},
    {"max_spring_strain", &Observables::max_spring_strain, nullptr},
};

// The loop's motion (docs/model.md, Extensions): columns of timeseries() that a dict of columns
// may leave out (they are then 0, and a run's locomotion is not measured).
constexpr ObservableField kSwimmerFields[] = {
    {"centroid_vx", &Observables::centroid_vx, nullptr},
    {"centroid_vy", &Observables::centroid_vy, nullptr},
    {"node_spin", &Observables::node_spin, nullptr},
    {"loop_crossed", nullptr, &Observables::loop_crossed},
};

double get(const Observables& o, const ObservableField& f) {
  return f.real != nullptr ? o.*f.real : static_cast<double>(o.*f.integer);
}

// Integer observables arrive as float64 columns; a value that is not an integer is refused.
void set(Observables& o, const ObservableField& f, double value, py::ssize_t row) {
  if (f.real != nullptr) {
    o.*f.real = value;
    return;
  }
  if (value != std::floor(value) || std::abs(value) > 1e9)
    throw py::value_error(std::string(f.name) + "[" + std::to_string(row) +
                          "] = " + std::to_string(value) + ": must be an integer");
  o.*f.integer = static_cast<int>(value);
}

// The column `key` of a time series as float64 (a copy when it is another dtype), with `rows` rows
// and `ndim` dimensions; ValueError naming the key otherwise.
py::array_t<double> column(const py::dict& d, const char* key, int ndim, py::ssize_t rows) {
  if (!d.contains(key)) throw py::value_error(std::string("timeseries: no '") + key + "' key");
  auto a = py::array_t<double, py::array::forcecast>::ensure(d[key]);
  if (!a || a.ndim() != ndim || (rows >= 0 && a.shape(0) != rows))
    throw py::value_error(std::string("timeseries['") + key + "']: must be a " +
                          (ndim == 1 ? "1-d" : "2-d") + " array of numbers" +
                          (rows >= 0 ? " with " + std::to_string(rows) + " rows" : ""));
  return a;
}

// The columns of timeseries.csv that come from the modes (io/timeseries_csv.cpp): the band sums
// of Fig. 4 and the dominant mode m >= 2 with its A_m / A_0.
void add_mode_columns(py::dict& d, std::span<const ClassifySample> samples) {
  const auto n = static_cast<py::ssize_t>(samples.size());
  py::array_t<double> b37(n), b1020(n), dm(n), dr(n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const BoundaryModes& modes = samples[static_cast<std::size_t>(i)].modes;
    const DominantMode dom = dominant_mode(modes, 2);
    b37.mutable_at(i) = band_sum(modes, 3, 7);
    b1020.mutable_at(i) = band_sum(modes, 10, 20);
    dm.mutable_at(i) = dom.m;
    dr.mutable_at(i) = dom.relative;
  }
  d["band_3_7"] = b37;
  d["band_10_20"] = b1020;
  d["dominant_m"] = dm;
  d["dominant_relative"] = dr;
}

}  // namespace

ObserveOptions observe_options(double band) {
  if (!(band > 0)) throw py::value_error("band = " + std::to_string(band) + ": must be > 0");
  return ObserveOptions{band};
}

void check_m_max(int m_max) {
  if (m_max < 0 || m_max > 100000)
    throw py::value_error("m_max = " + std::to_string(m_max) + ": must be in [0, 100000]");
}

py::array_t<double> to_array(std::span<const double> v) {
  py::array_t<double> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

py::dict observables_dict(const Observables& o) {
  py::dict d;
  for (const std::span<const ObservableField> fields :
       {std::span<const ObservableField>(kObservableFields),
        std::span<const ObservableField>(kSwimmerFields)})
    for (const auto& f : fields) {
      if (f.integer != nullptr)
        d[f.name] = o.*f.integer;
      else
        d[f.name] = o.*f.real;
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
  for (const std::span<const ObservableField> fields :
       {std::span<const ObservableField>(kObservableFields),
        std::span<const ObservableField>(kSwimmerFields)})
    for (const auto& f : fields) {
      // Integer observables too as float64, so that every column can be plotted alike.
      py::array_t<double> col(n);
      for (py::ssize_t i = 0; i < n; ++i)
        col.mutable_at(i) = get(samples[static_cast<std::size_t>(i)].obs, f);
      d[f.name] = col;
    }
  py::array_t<double> cx(n), cy(n);  // the node centroid, as timeseries.csv's centroid_x, _y
  for (py::ssize_t i = 0; i < n; ++i) {
    cx.mutable_at(i) = samples[static_cast<std::size_t>(i)].modes.cx;
    cy.mutable_at(i) = samples[static_cast<std::size_t>(i)].modes.cy;
  }
  d["centroid_x"] = cx;
  d["centroid_y"] = cy;
  add_mode_columns(d, samples);
  d["amplitude"] = amplitude;
  d["phase"] = phase;
  return d;
}

std::vector<ClassifySample> samples_from_dict(const py::dict& d) {
  const auto t = column(d, "t", 1, -1);
  const py::ssize_t n = t.shape(0);
  const auto step = column(d, "step", 1, n);
  const auto amplitude = column(d, "amplitude", 2, n);
  const auto phase = column(d, "phase", 2, n);
  if (phase.shape(1) != amplitude.shape(1))
    throw py::value_error("timeseries['phase']: " + std::to_string(phase.shape(1)) +
                          " modes, but " + std::to_string(amplitude.shape(1)) + " amplitudes");
  std::vector<ClassifySample> samples(static_cast<std::size_t>(n));
  for (const auto& f : kObservableFields) {
    const auto col = column(d, f.name, 1, n);
    for (py::ssize_t i = 0; i < n; ++i)
      set(samples[static_cast<std::size_t>(i)].obs, f, col.at(i), i);
  }
  for (const auto& f : kSwimmerFields) {
    if (!d.contains(f.name)) continue;
    const auto col = column(d, f.name, 1, n);
    for (py::ssize_t i = 0; i < n; ++i)
      set(samples[static_cast<std::size_t>(i)].obs, f, col.at(i), i);
  }
  for (const auto& [key, member] :
       {std::pair{"centroid_x", &BoundaryModes::cx}, std::pair{"centroid_y", &BoundaryModes::cy}}) {
    if (!d.contains(key)) continue;
    const auto col = column(d, key, 1, n);
    for (py::ssize_t i = 0; i < n; ++i)
      samples[static_cast<std::size_t>(i)].modes.*member = col.at(i);
  }
  for (py::ssize_t i = 0; i < n; ++i) {
    ClassifySample& s = samples[static_cast<std::size_t>(i)];
    s.t = t.at(i);
    s.step = static_cast<std::int64_t>(step.at(i));
    if (i > 0 && !(s.t > samples[static_cast<std::size_t>(i) - 1].t))
      throw py::value_error("timeseries['t'][" + std::to_string(i) + "] = " + std::to_string(s.t) +
                            ": must be > the row before");
    const double* a = amplitude.data(i, 0);
    const double* p = phase.data(i, 0);
    s.modes.amplitude.assign(a, a + amplitude.shape(1));
    s.modes.phase.assign(p, p + phase.shape(1));
  }
  return samples;
}

void bind_samples(py::module_& m) {
  py::class_<ClassifySample> cls(m, "Sample",
                                 "One sample of a run: its step, time, observables and Fourier "
                                 "modes (what the classifier reads).");
  refuse_pickle(cls,
                "boidloop.timeseries(samples) gives numpy arrays that can be, and "
                "boidloop.samples_from_timeseries() reads them back");
  cls.def_readonly("step", &ClassifySample::step)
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
  m.def("_samples_to_dict",
        [](const std::vector<ClassifySample>& samples) { return samples_to_dict(samples); });
  m.def("_samples_from_dict", &samples_from_dict, py::arg("timeseries"));
}

}  // namespace boidloop::python
