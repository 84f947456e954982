"""Shared fixtures: the boidloop module from the build tree (PYTHONPATH, set by ctest) and one
run of the `boidloop` command (BOIDLOOP_EXE) whose files the tests compare against."""

import os
import pathlib
import subprocess

import pytest

# The CLI reference run: the defaults with one key changed and a seed, 1 t_R = 200 steps, a
# trajectory frame every 50 steps. Small enough to take a fraction of a second.
REFERENCE_SETS = {"d_align": "0.5", "t_max": "1.0", "gsd_every": "50"}
REFERENCE_SEED = 7


def boidloop_exe():
    value = os.environ.get("BOIDLOOP_EXE")
    if not value:
        pytest.fail("BOIDLOOP_EXE is not set: run through ctest (python_module)")
    return value


def run_cli(out, sets, seed):
    """Runs `boidloop run --out OUT --seed SEED --set KEY=VALUE...`; returns OUT as a Path."""
    cmd = [boidloop_exe(), "run", "--out", str(out), "--seed", str(seed), "--quiet"]
    for key, value in sets.items():
        cmd += ["--set", f"{key}={value}"]
    subprocess.run(cmd, check=True, timeout=120)
    return pathlib.Path(out)


@pytest.fixture(scope="session")
def cli_run(tmp_path_factory):
    """The output directory of `boidloop run` for REFERENCE_SETS and REFERENCE_SEED."""
    return run_cli(tmp_path_factory.mktemp("cli") / "run", REFERENCE_SETS, REFERENCE_SEED)


@pytest.fixture(scope="session")
def reference_params():
    import boidloop
    return boidloop.Params(d_align=0.5, t_max=1.0, gsd_every=50)


def read_state_csv(path):
    """(boid_positions, boid_velocities, node_positions, node_velocities) of a final_state.csv,
    each an (N, 2) float64 array; the CSV has 17 significant digits, which float() reads back to
    the same double."""
    import numpy
    rows = {"boid": [], "node": []}
    with open(path, encoding="utf-8") as f:
        assert f.readline().strip() == "kind,x,y,vx,vy"
        for line in f:
            kind, *numbers = line.strip().split(",")
            rows[kind].append([float(v) for v in numbers])
    boids = numpy.array(rows["boid"], dtype=numpy.float64).reshape(-1, 4)
    nodes = numpy.array(rows["node"], dtype=numpy.float64).reshape(-1, 4)
    return boids[:, :2], boids[:, 2:], nodes[:, :2], nodes[:, 2:]
