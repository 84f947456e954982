"""boidloop: boids in a flexible loop (Quillen, Smucker, Peshkov, PRE 101, 052618, 2020).

The C++ simulator and its analysis from Python. Units are the paper's: R = v0 = M_boids = 1, so
lengths are in R, velocities in v0 and times in t_R = R / v0.

    import boidloop
    sim = boidloop.Simulation(boidloop.Params(n_boids=200, d_align=0.5), seed=3)
    sim.run(10.0)                       # to t = 10 t_R, sampling every sample_every steps
    sim.run(20.0, trajectory="traj.gsd", every=100, callback=print)   # as `boidloop run` writes
    sim.boid_positions                  # (200, 2) float64 copy
    ts = sim.timeseries()               # ts["t"], ts["amplitude"][:, m] = A_m(t) / R
    boidloop.classify(sim)              # {"flock": "circulating", "boundary": ..., ...}
    run = boidloop.load_run("runs/x")   # summary, timeseries, modes, trajectory, frames
    boidloop.plot.snapshot(ax, sim)     # and plot.band_sums(ax, run), on matplotlib axes

The dictionaries have the keys of summary.json: analyze() is its "analysis", classify() its
"analysis"/"classification", observables() its "final". In a notebook a Simulation and a Run
show themselves as a picture (_repr_png_, _repr_html_).

Arrays returned are always new float64 copies; nothing returned aliases a simulation's memory.
Bad input raises a ValueError: a value out of range names the key, the value and the range; an
unknown key (naming the closest one) or a value of the wrong type raises ParamsTypeError, also a
TypeError; a bad config file raises ConfigError with its file and line; an unreadable checkpoint
or GSD file raises FormatError naming the file.
"""

from ._boidloop import (  # noqa: F401  (the public API)
    ConfigError,
    FormatError,
    NonFiniteError,
    Params,
    ParamsTypeError,
    Sample,
    Simulation,
    State,
    Trajectory,
    __version__,
    linear_theory,
    loop_stability,
    read_state_csv,
)
import sys as _sys

from . import _boidloop, _signatures, display, plot
from .run import Run, load_run

# help(), repr() and pickle name the classes where users import them from.
for _cls in (ConfigError, FormatError, NonFiniteError, Params, ParamsTypeError, Sample,
             Simulation, State, Trajectory):
    _cls.__module__ = "boidloop"
for _cls in (Params, Sample, Simulation, State, Trajectory):
    _signatures.expose_class(_cls, "boidloop")
for _cls in (ConfigError, FormatError, NonFiniteError, ParamsTypeError):
    _signatures.exception_signature(_cls)
for _mod in (linear_theory, loop_stability):
    # help() and `import boidloop.linear_theory` find the submodules where users see them.
    _mod.__name__ = "boidloop." + _mod.__name__.rsplit(".", 1)[1]
    _sys.modules[_mod.__name__] = _mod
    _signatures.expose_module(_mod, _mod.__name__)
del _mod
read_state_csv = _signatures.expose_function(read_state_csv, "boidloop")
del _cls

Simulation._repr_png_ = display.simulation_png
Simulation._repr_html_ = display.simulation_html


def _params_from_toml(text):
    return Params.from_toml(text, "<pickle>")


# Params pickle as their config text, which reads back exactly. (A __reduce__, for every
# protocol: pybind11's own pickling leaves protocols 0 and 1 an instance without a C++ object.)
Params.__reduce__ = lambda self: (_params_from_toml, (self.to_toml(),))

__all__ = [
    "ConfigError", "FormatError", "NonFiniteError", "Params", "ParamsTypeError", "Sample",
    "Run", "Simulation", "State", "Trajectory",
    "analyze", "classify", "complex_modes", "fourier_modes", "linear_theory", "loop_stability",
    "mode_growth", "observables", "pressure_modes", "pressure_response", "sample",
    "wave_frequencies",
    "load_run", "plot", "read_state_csv", "samples_from_timeseries", "timeseries",
]


def _as_state(source):
    """A State from a Simulation, a State, or a tuple (boid_positions, boid_velocities,
    node_positions, node_velocities) of (N, 2) arrays."""
    if isinstance(source, State):
        return source
    if isinstance(source, Simulation):
        return source.state
    if isinstance(source, (tuple, list)) and len(source) == 4:
        return State(*source)
    raise TypeError(
        "expected a Simulation, a State or a tuple (boid_positions, boid_velocities, "
        f"node_positions, node_velocities), not {type(source).__name__}")


def observables(source, band=None):
    """Observables of one state, about the node centroid, as a dict of floats (ints for
    'escaped' and 'rotation'): mean_speed, polarization, boid_tangential, node_tangential,
    perimeter, area, escaped, rotation, angular_momentum, dispersion, area_over_piR2,
    perimeter_over_2piR, border_fraction, max_spring_strain and the loop's motion
    (centroid_vx, centroid_vy, node_spin, loop_crossed): the keys of summary.json's "final".
    Lengths in R, velocities in v0, angular velocities in 1/t_R.

    source: a Simulation, a State or a tuple of the four (N, 2) arrays. band: the width / R of
    the band along the loop that border_fraction counts (default: a Simulation's
    params.border_band, else 0.1).
    """
    if band is None:
        band = source.params.border_band if isinstance(source, Simulation) else 0.1
    return _boidloop._observables(_as_state(source), band)


def fourier_modes(nodes, m_max=40, average="nodes"):
    """The Fourier modes of the loop's shape about the node centroid: (A, phi), two float64
    arrays of length m_max + 1 with A[m] = A_m / R and phi[m] = phi_m in [-pi, pi], so that
    R(theta) = sum_m A_m cos(m theta + phi_m).

    nodes: an (n_nodes, 2) array of node positions in loop order, or a Simulation or State.
    average: "nodes" (the plain node average of the model's definition) or "angle" (each node
    weighted by half the angle between its neighbours: the Fourier amplitudes of R(theta) for any
    node spacing of a star-shaped loop).
    """
    if isinstance(nodes, (Simulation, State)):
        nodes = nodes.node_positions
    return _boidloop._fourier_modes(nodes, m_max, average)


def complex_modes(source, m_max=40):
    """The complex modes c_m (m = 0..m_max) of the node radius about the node centroid, angle
    averaged, as a complex128 array: R(theta) = Re sum_m c_m e^{i m theta}, c_m = A_m e^{i phi_m};
    a wave travelling counter-clockwise at omega has c_m ~ e^{-i omega t} (docs/theory.md).
    source: a Simulation, a State or a tuple of the four (N, 2) arrays."""
    return _boidloop._complex_modes(_as_state(source), m_max)


def pressure_modes(source, params=None, m_max=40):
    """The complex modes p_m of the swim pressure along the loop (the outward normal node-boid
    force of Eq. 20 per unit length), angle averaged like complex_modes. params: the run's
    Params (default: a Simulation's)."""
    if params is None:
        if not isinstance(source, Simulation):
            raise TypeError("pressure_modes(state): give the params")
        params = source.params
    return _boidloop._pressure_modes(_as_state(source), params, m_max)


def wave_frequencies(t, c):
    """The counter-clockwise (omega_ccw > 0) and clockwise (omega_cw < 0) parts of a mode's
    series c(t) at equally spaced times: a dict of omega_ccw, amp_ccw, omega_cw, amp_cw."""
    return _boidloop._wave_frequencies(t, c)


def mode_growth(t, c, omega):
    """The growth rate of a mode's series c(t) (the slope of ln(|c|^2 + |dc/dt|^2/omega^2)/2 in
    its exponential window): a dict of growth, gamma, gamma_err, t_start, t_end, reason."""
    return _boidloop._mode_growth(t, c, omega)


def pressure_response(p, w, tension, k, omega):
    """H = <p w*> / <|w|^2> over the samples and its parts beta = Re H / (T k^2) and delta =
    -sgn(omega) Im H / (T k^2) (delta > 0 feeds the wave): a dict of h, beta, delta."""
    return _boidloop._pressure_response(p, w, tension, k, omega)


def sample(source, t=None, m_max=40, band=None):
    """A Sample (observables and modes) of a Simulation (at its time) or of a State at time t."""
    if isinstance(source, Simulation):
        t = source.time if t is None else t
        band = source.params.border_band if band is None else band
    elif t is None:
        raise TypeError("sample(state): give the time t of the state")
    return _boidloop._sample(_as_state(source), t, m_max, 0.1 if band is None else band)


def _samples_and_params(source, params):
    if isinstance(source, Simulation):
        return source.samples, source.params if params is None else params
    if isinstance(source, dict):
        return samples_from_timeseries(source), Params() if params is None else params
    return list(source), Params() if params is None else params


def classify(source, params=None):
    """The state of the flock and of the boundary over the last params.window t_R of samples, as
    summary.json's analysis.classification: flock ("gas", "circulating", "bullet", "sloshing" or
    "unclassified"), boundary ("circle", "oval", "sprocket", "irregular" or "unclassified"),
    sprocket_m, boundary_rotating, reason, "numbers" (the window means behind the labels, times
    in t_R, velocities in v0) and "thresholds" (docs/classification.md).

    source: a Simulation (its recorded samples and params), a list of Sample in increasing t, or
    a dict of numpy arrays as Simulation.timeseries() returns.
    params: the thresholds' Params (default: the simulation's, else Params()).
    """
    samples, params = _samples_and_params(source, params)
    return _boidloop._classify(samples, params)


def analyze(source, params=None):
    """What summary.json's analysis says of the samples: window means, the classification, the
    dominant mode, the growth fits of the Fig. 4 band sums and the linear theory of the run's
    parameters, as nested dicts. source and params as for classify()."""
    samples, params = _samples_and_params(source, params)
    return _boidloop._analyze(samples, params)


def timeseries(samples):
    """A list of Sample as numpy arrays, like Simulation.timeseries()."""
    return _boidloop._samples_to_dict(list(samples))


def samples_from_timeseries(ts):
    """A list of Sample from a dict of numpy arrays: "t" and "step" (n,), each observable (n,),
    "amplitude" and "phase" (n, m_max + 1), as Simulation.timeseries() returns; other keys are
    ignored. ValueError names a key that is missing or has the wrong shape."""
    return _boidloop._samples_from_dict(dict(ts))
