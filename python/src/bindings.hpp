#pragma once
// The parts of the boidloop Python module (_boidloop), one function per concept; module.cpp calls
// them in order, so a part may use the classes an earlier one registered.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <span>
#include <string>
#include <vector>

#include "analysis/classify.hpp"
#include "core/params.hpp"
#include "core/state.hpp"

namespace boidloop::python {

namespace py = pybind11;

/// Params with keyword construction, one attribute per config key, to_dict, to_toml, from_file.
void bind_params(py::module_& m);

/// State: the four (N, 2) arrays and the step; copies in and out.
void bind_state(py::module_& m);

/// Simulation: step, run with a progress callback, loading from a config, checkpoint or GSD frame.
void bind_simulation(py::module_& m);

/// Sample, and samples as a dict of numpy columns and back.
void bind_samples(py::module_& m);

/// Observables, Fourier modes, classification and the linear theory of Sec. III C.
void bind_analysis(py::module_& m);

/// Complex modes, waves, the pressure response and the loop's linear stability (mode_bindings).
void bind_modes(py::module_& m);

/// The files of a run directory: their names, the final state, the trajectory frame by frame.
void bind_runs(py::module_& m);

/// A __reduce__ that refuses to pickle, with `advice`: without one, pickle protocols 0 and 1 would
/// make an instance without a C++ object and abort the interpreter.
void refuse_pickle(py::handle cls, const std::string& advice);

/// A (n, 2) float64 array holding (a[i], b[i]) in row i: a copy that owns its memory.
py::array_t<double> pairs_to_array(std::span<const double> a, std::span<const double> b);

/// Splits an (n, 2) array (any float dtype, any strides) into its columns; ValueError naming
/// `what` when the shape is not (n, 2) or a value is not finite.
void array_to_pairs(const py::handle& array, const char* what, std::vector<double>& a,
                    std::vector<double>& b);

/// Params from keyword arguments: unknown keys and values of the wrong type raise ParamsTypeError
/// (a TypeError and a ValueError) naming the key (the closest one, for an unknown key), values out
/// of range ValueError with the key, the value and the range; then validate().
Params params_from_kwargs(const py::kwargs& kwargs, Params base = {});

/// Sets one key from a Python value (int, float or, for choice keys, str); the errors of
/// params_from_kwargs.
void set_key(Params& p, const std::string& name, const py::handle& value);

/// The options of observe(); ValueError unless band > 0.
ObserveOptions observe_options(double band);

/// ValueError unless 0 <= m_max <= 100000.
void check_m_max(int m_max);

/// A 1-d float64 copy.
py::array_t<double> to_array(std::span<const double> v);

/// The fields of Observables by name.
py::dict observables_dict(const Observables& o);

/// Samples as numpy arrays: "step", "t", one array per observable, "amplitude" and "phase"
/// (n_samples, m_max + 1).
py::dict samples_to_dict(std::span<const ClassifySample> samples);

/// The inverse of samples_to_dict (other keys are ignored); ValueError naming a key that is
/// missing or has the wrong shape, or a t that does not increase.
std::vector<ClassifySample> samples_from_dict(const py::dict& d);

}  // namespace boidloop::python
