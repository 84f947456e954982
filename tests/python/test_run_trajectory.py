"""The trajectory.gsd of `boidloop run` as gsd.hoomd (Debian's python3-gsd) reads it, field by
field against the run's own files: particles/mass against the model's masses, every
log/particles/* array against final_state.csv (the last frame) and the float chunks, every log/*
observable against the row of timeseries.csv (or modes.csv) of the frame's step.

BOIDLOOP_EXE names the boidloop command; ctest sets it (python_gsd_run).
"""

import csv
import json
import os
import pathlib
import subprocess

import gsd.hoomd
import numpy
import pytest

# The runs: Table I for 0.5 t_R (100 steps) with a frame every 20 steps, and the same with a loop
# whose first half is heavier (a mass profile: each node its own mass).
RUN = ["--set", "t_max=0.5", "--set", "gsd_every=20", "--set", "sample_every=10",
       "--no-warn", "A10", "--quiet"]
PROFILE = "1 + 0.5*(s < 0.5)"  # factors 1.5 and 1, scaled to mean 1

# Log names that are no observables of timeseries.csv: boidloop's own and the boundary modes.
OWN = ("boidloop/time", "boidloop/origin")


def boidloop():
    exe = os.environ.get("BOIDLOOP_EXE")
    if not exe:
        pytest.fail("BOIDLOOP_EXE is not set: run through ctest (python_gsd_run)")
    return exe


def run(out, *extra):
    r = subprocess.run([boidloop(), "run", *RUN, *extra, "--out", str(out)],
                       capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def uniform(tmp_path_factory):
    return run(tmp_path_factory.mktemp("run") / "uniform")


@pytest.fixture(scope="module")
def profiled(tmp_path_factory):
    return run(tmp_path_factory.mktemp("run") / "profiled", "--set", f"mass_profile={PROFILE}")


def frames(run_dir):
    with gsd.hoomd.open(str(run_dir / "trajectory.gsd"), "rb") as traj:
        return [traj[i] for i in range(len(traj))]


def table(path):
    """A CSV as {column: [floats]}, each number read back to the bit."""
    with open(path, encoding="utf-8", newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def final_state(run_dir):
    """final_state.csv as N x 2 positions and velocities, boids then nodes."""
    with open(run_dir / "final_state.csv", encoding="utf-8", newline="") as f:
        rows = list(csv.DictReader(f))
    kinds = [r["kind"] for r in rows]
    pos = numpy.array([[float(r["x"]), float(r["y"])] for r in rows])
    vel = numpy.array([[float(r["vx"]), float(r["vy"])] for r in rows])
    return kinds, pos, vel


def params(run_dir):
    with open(run_dir / "summary.json", encoding="utf-8") as f:
        return json.load(f)["params"]


def test_every_frame_is_a_row_of_the_time_series(uniform):
    ts = table(uniform / "timeseries.csv")
    steps = [f.configuration.step for f in frames(uniform)]
    assert steps == [0, 20, 40, 60, 80, 100]
    assert set(steps) <= set(int(s) for s in ts["step"])


def test_masses_are_the_models(uniform):
    p = params(uniform)
    nb, nn = p["n_boids"], p["n_nodes"]
    assert (nb, nn, p["mass_ratio"]) == (400, 150, 10)
    for f in frames(uniform):
        m = f.particles.mass
        assert m.dtype == numpy.float32 and m.shape == (nb + nn,)
        # Table I: 1/400 = 0.0025 a boid, 10/150 = 0.0667 a node.
        assert numpy.all(m[:nb] == numpy.float32(1 / nb))
        assert numpy.all(m[nb:] == numpy.float32(p["mass_ratio"] / nn))
        assert m[:nb].sum(dtype=numpy.float64) == pytest.approx(1, rel=1e-6)  # M_boids = 1


def test_a_profiled_loop_has_each_nodes_mass(profiled):
    p = params(profiled)
    nb, nn = p["n_boids"], p["n_nodes"]
    assert p["mass_profile"] == PROFILE
    m = frames(profiled)[-1].particles.mass.astype(numpy.float64)
    m_node = p["mass_ratio"] / nn
    s = numpy.arange(nn) / nn
    factor = numpy.where(s < 0.5, 1.5, 1.0)
    want = m_node * factor / factor.mean()
    assert numpy.allclose(m[nb:], want, rtol=1e-6, atol=0)
    assert m[nb:].sum() == pytest.approx(p["mass_ratio"], rel=1e-6)  # M_nodes = mass_ratio
    assert numpy.all(m[:nb] == numpy.float32(1 / nb))


def test_the_per_particle_doubles_are_the_final_state(uniform):
    kinds, pos, vel = final_state(uniform)
    last = frames(uniform)[-1]
    nb = kinds.count("boid")
    assert kinds == ["boid"] * nb + ["node"] * (len(kinds) - nb)
    per_particle = {k: v for k, v in last.log.items() if k.startswith("particles/")}
    assert set(per_particle) == {"particles/position_double", "particles/velocity_double"}
    exact_pos = numpy.asarray(per_particle["particles/position_double"])
    exact_vel = numpy.asarray(per_particle["particles/velocity_double"])
    assert exact_pos.dtype == numpy.float64 and exact_pos.shape == (len(kinds), 2)
    assert exact_vel.dtype == numpy.float64 and exact_vel.shape == (len(kinds), 2)
    assert numpy.array_equal(exact_pos, pos), "positions not bit for bit"
    assert numpy.array_equal(exact_vel, vel), "velocities not bit for bit"
    # No second copy under boidloop/.
    assert not any(k.startswith("boidloop/") and k not in OWN for k in last.log)


def test_the_per_particle_doubles_agree_with_the_float_chunks(uniform):
    for f in frames(uniform):
        origin = numpy.asarray(f.log["boidloop/origin"]).reshape(2)
        exact_pos = numpy.asarray(f.log["particles/position_double"])
        exact_vel = numpy.asarray(f.log["particles/velocity_double"])
        assert numpy.allclose(f.particles.position[:, :2] + origin, exact_pos, atol=1e-5, rtol=0)
        assert numpy.array_equal(f.particles.velocity[:, :2],
                                 exact_vel.astype(numpy.float32))


def test_every_observable_of_the_time_series_is_logged_with_its_value(uniform):
    ts = table(uniform / "timeseries.csv")
    modes = table(uniform / "modes.csv")
    columns = [c for c in ts if c not in ("step", "t")]
    assert len(columns) == 21
    for f in frames(uniform):
        step = f.configuration.step
        row = [int(s) for s in ts["step"]].index(step)
        mrow = [int(s) for s in modes["step"]].index(step)
        scalars = {k: numpy.asarray(v) for k, v in f.log.items()
                   if not k.startswith("particles/")}
        observables = [k for k in scalars if k not in OWN and not k.startswith("modes/")]
        assert sorted(observables) == sorted(columns), f"step {step}"
        for name in columns:
            got = scalars[name]
            assert got.dtype == numpy.float64 and got.size == 1
            assert float(got.reshape(-1)[0]) == ts[name][row], f"step {step}: {name}"
        # The boundary modes as modes.csv has them, and the time as its t.
        mode_names = [k for k in scalars if k.startswith("modes/")]
        assert sorted(mode_names) == sorted("modes/" + c for c in modes if c not in ("step", "t"))
        for name in mode_names:
            got = float(scalars[name].reshape(-1)[0])
            assert got == modes[name[len("modes/"):]][mrow], f"step {step}: {name}"
        assert float(scalars["boidloop/time"].reshape(-1)[0]) == ts["t"][row]


def test_the_loop_is_bonded_as_before(uniform):
    p = params(uniform)
    nb, nn = p["n_boids"], p["n_nodes"]
    for f in frames(uniform):
        assert f.bonds.N == nn and list(f.bonds.types) == ["spring"]
        assert f.bonds.group.tolist() == [[nb + k, nb + (k + 1) % nn] for k in range(nn)]
        f.validate()
