"""boidloop.load_run: a run directory (what `boidloop run` or a sweep wrote) as Python objects."""

import json
import os

import numpy

from . import _boidloop

_FILES = _boidloop.run_file_names()


class Run:
    """A finished run directory, read on demand.

    summary     the dict of summary.json (status, params, derived, analysis, ...), read at once
    params      the Params of config.toml (the run repeats from them bit for bit)
    timeseries  timeseries.csv as a numpy structured array, one field per column
                (step, t / t_R, mean_speed / v0, polarization, ..., band_3_7 and band_10_20 / R)
    modes       modes.csv as a numpy structured array: fields step, t (t_R), loop_rotation
                (1/t_R) and c, the complex boundary modes c_m / R, shape (m_max + 1,) per row
                (c[:, 0], not recorded, is nan), so that modes["c"][:, m] is c_m(t)
    final_state the State of final_state.csv
    trajectory  trajectory.gsd as a boidloop.Trajectory: len(), [k] the exact State of frame k,
                time(k); frames are read when indexed. None without a trajectory.
    frames      trajectory.gsd opened with gsd.hoomd (python3-gsd): len(), [k] a gsd.hoomd
                frame (particles, bonds, log), read when indexed. None without a trajectory.
    path(role)  the file of a role: "config", "summary", "timeseries", "modes", "trajectory",
                "final_state", "checkpoint", "final_png"

    The tables are read on first use and kept; close() (or a with block) closes the GSD file.
    In a notebook a Run shows its last state and its band sums (_repr_png_, _repr_html_).
    """

    def __init__(self, directory):
        self.dir = os.fspath(directory)
        if not os.path.isdir(self.dir):
            raise FileNotFoundError(f"{self.dir}: no such run directory")
        if not os.path.isfile(self.path("summary")):
            raise ValueError(f"{self.dir}: no {_FILES['summary']}; the run did not finish "
                             "(it is written last)")
        with open(self.path("summary"), encoding="utf-8") as f:
            self.summary = json.load(f)
        self._timeseries = None
        self._modes = None
        self._trajectory = None
        self._frames = None

    def path(self, role):
        """The path of one of the run's files, by role (see the class docstring)."""
        return os.path.join(self.dir, _FILES[role])

    @property
    def status(self):
        """"completed", or "failed" when the simulation turned non-finite."""
        return self.summary["status"]

    @property
    def params(self):
        """The Params of config.toml."""
        return _boidloop.Params.from_file(self.path("config"))

    @property
    def timeseries(self):
        """timeseries.csv as a structured array (read once), one field per column."""
        if self._timeseries is None:
            self._timeseries = numpy.genfromtxt(self.path("timeseries"), delimiter=",",
                                                names=True, dtype=None, encoding="utf-8",
                                                ndmin=1)
        return self._timeseries

    @property
    def modes(self):
        """modes.csv as a structured array (read once): step, t, loop_rotation, c."""
        if self._modes is None:
            self._modes = read_modes_csv(self.path("modes"))
        return self._modes

    @property
    def final_state(self):
        """The State of final_state.csv (exact doubles)."""
        return _boidloop.read_state_csv(self.path("final_state"))

    @property
    def trajectory(self):
        """trajectory.gsd as a boidloop.Trajectory of exact States, or None."""
        if self._trajectory is None and os.path.isfile(self.path("trajectory")):
            self._trajectory = _boidloop.Trajectory(self.path("trajectory"))
        return self._trajectory

    @property
    def frames(self):
        """trajectory.gsd through gsd.hoomd (opened once, frames read when indexed), or None."""
        if self._frames is None and os.path.isfile(self.path("trajectory")):
            import gsd.hoomd  # python3-gsd; only this property needs it
            self._frames = gsd.hoomd.open(self.path("trajectory"), "rb")
        return self._frames

    def close(self):
        """Closes the GSD file that `frames` opened (the rest holds no open file)."""
        if self._frames is not None:
            self._frames.file.close()
            self._frames = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _repr_png_(self):
        from . import display
        return display.run_png(self)

    def _repr_html_(self):
        from . import display
        return display.run_html(self)

    def __repr__(self):
        analysis = self.summary.get("analysis", {}).get("classification", {})
        label = analysis.get("flock", "?") + ", " + analysis.get("boundary", "?")
        return f"Run('{self.dir}', {self.status}, {label})"


def read_modes_csv(path):
    """modes.csv (step,t,loop_rotation,re_1,im_1,...) as the structured array of Run.modes."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
    if header[:3] != ["step", "t", "loop_rotation"] or (len(header) - 3) % 2:
        raise ValueError(f"{path}: header {','.join(header[:5])}...: expected "
                         "step,t,loop_rotation,re_1,im_1,...")
    table = numpy.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    m_max = (len(header) - 3) // 2
    out = numpy.empty(table.shape[0], dtype=[("step", numpy.int64), ("t", numpy.float64),
                                             ("loop_rotation", numpy.float64),
                                             ("c", numpy.complex128, (m_max + 1,))])
    out["step"] = table[:, 0]
    out["t"] = table[:, 1]
    out["loop_rotation"] = table[:, 2]
    out["c"][:, 0] = numpy.nan
    out["c"][:, 1:] = table[:, 3::2] + 1j * table[:, 4::2]
    return out


def load_run(directory):
    """The run directory `directory` (what `boidloop run` or a sweep wrote) as a Run, its files
    read when first used; FileNotFoundError when there is no such directory, ValueError when it
    holds no summary.json (a run that did not finish)."""
    return Run(directory)
