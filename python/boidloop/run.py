"""boidloop.load_run: a run directory (what `boidloop run` or a sweep wrote) as Python objects."""

import json
import os

import numpy

from . import _boidloop

_FILES = _boidloop.run_file_names()


class Run:
    """A finished run directory, read on demand.

    summary     the dict of summary.json (status, params, derived, analysis, ...)
    params      the Params of config.toml (the run repeats from them bit for bit)
    timeseries  timeseries.csv as a numpy structured array, one field per column
                (step, t, mean_speed, polarization, ..., band_3_7, band_10_20)
    final_state the State of final_state.csv
    modes       modes.csv: a dict of t, loop_rotation and c, a complex (n_samples, m_max + 1)
                array of the boundary modes c_m (column 0, not recorded, is nan)
    trajectory  trajectory.gsd as a boidloop.Trajectory (len, [k], time(k)), or None
    path(role)  the file of a role: "config", "summary", "timeseries", "modes", "trajectory",
                "final_state", "checkpoint", "final_png"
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
        self._trajectory = None

    def path(self, role):
        """The path of one of the run's files, by role (see the class docstring)."""
        return os.path.join(self.dir, _FILES[role])

    @property
    def status(self):
        """"completed", or "failed" when the simulation turned non-finite."""
        return self.summary["status"]

    @property
    def params(self):
        return _boidloop.Params.from_file(self.path("config"))

    @property
    def timeseries(self):
        if self._timeseries is None:
            self._timeseries = numpy.genfromtxt(self.path("timeseries"), delimiter=",",
                                                names=True, dtype=None, encoding="utf-8")
        return self._timeseries

    @property
    def modes(self):
        table = numpy.loadtxt(self.path("modes"), delimiter=",", skiprows=1, ndmin=2)
        m_max = (table.shape[1] - 3) // 2
        c = numpy.full((table.shape[0], m_max + 1), numpy.nan, dtype=complex)
        c[:, 1:] = table[:, 3::2] + 1j * table[:, 4::2]
        return {"t": table[:, 1], "loop_rotation": table[:, 2], "c": c}

    @property
    def final_state(self):
        return _boidloop.read_state_csv(self.path("final_state"))

    @property
    def trajectory(self):
        if self._trajectory is None and os.path.isfile(self.path("trajectory")):
            self._trajectory = _boidloop.Trajectory(self.path("trajectory"))
        return self._trajectory

    def __repr__(self):
        analysis = self.summary.get("analysis", {}).get("classification", {})
        label = analysis.get("flock", "?") + ", " + analysis.get("boundary", "?")
        return f"Run('{self.dir}', {self.status}, {label})"


def load_run(directory):
    """The run directory `directory` as a Run; ValueError when it holds no summary.json."""
    return Run(directory)
