"""boidloop.load_run: a run directory of the `boidloop` command read back from Python, each file
against its own contents."""

import csv
import json

import numpy
import pytest

import boidloop

from conftest import read_state_csv


def test_load_run_reads_every_file_of_a_run_directory(cli_run, reference_params):
    run = boidloop.load_run(cli_run)
    assert run.status == "completed"
    with open(cli_run / "summary.json", encoding="utf-8") as f:
        assert run.summary == json.load(f)
    assert run.params == reference_params.replace(seed=7)
    with open(cli_run / "timeseries.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    ts = run.timeseries
    assert list(ts.dtype.names) == list(rows[0].keys())
    assert len(ts) == len(rows)
    for name in ("step", "t", "polarization", "band_3_7"):
        assert numpy.array_equal(ts[name], [float(r[name]) for r in rows]), name
    boids, boid_v, nodes, node_v = read_state_csv(cli_run / "final_state.csv")
    state = run.final_state
    assert numpy.array_equal(state.boid_positions, boids)
    assert numpy.array_equal(state.node_velocities, node_v)
    traj = run.trajectory
    assert len(traj) == 5  # steps 0, 50, ..., 200
    last = traj[-1]
    assert numpy.array_equal(last.boid_positions, boids)  # the exact doubles
    assert traj.time(-1) == pytest.approx(1.0)
    with pytest.raises(IndexError):
        traj[5]
    assert run.path("checkpoint") == str(cli_run / "checkpoint.bin")
    assert "completed" in repr(run)


def test_modes_are_a_structured_array_of_modes_csv(cli_run):
    run = boidloop.load_run(cli_run)
    modes = run.modes
    assert modes.dtype.names == ("step", "t", "loop_rotation", "c")
    assert modes["c"].shape == (len(run.timeseries), 41) and modes["c"].dtype == numpy.complex128
    with open(cli_run / "modes.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    numpy.testing.assert_array_equal(modes["step"], run.timeseries["step"])
    for k in (0, len(rows) - 1):
        assert modes["t"][k] == float(rows[k]["t"])
        assert modes["loop_rotation"][k] == float(rows[k]["loop_rotation"])
        assert modes["c"][k, 7] == complex(float(rows[k]["re_7"]), float(rows[k]["im_7"]))
    assert numpy.isnan(modes["c"][:, 0]).all()
    assert run.modes is modes  # read once


def test_frames_read_the_trajectory_through_gsd_hoomd_on_access(cli_run):
    with boidloop.load_run(cli_run) as run:
        frames = run.frames
        assert len(frames) == len(run.trajectory) == 5
        last = frames[-1]
        assert last.configuration.step == 200
        exact = numpy.asarray(last.log["particles/position_double"])
        n = run.params.n_boids
        numpy.testing.assert_array_equal(exact[:n], run.trajectory[-1].boid_positions)
        assert last.log["polarization"][0] == pytest.approx(run.timeseries["polarization"][-1])
        assert run.frames is frames
    assert run._frames is None  # closed by the with block


def test_load_run_refuses_a_directory_without_a_summary(tmp_path):
    with pytest.raises(ValueError, match="summary.json"):
        boidloop.load_run(tmp_path)
    with pytest.raises(FileNotFoundError):
        boidloop.load_run(tmp_path / "nowhere")
