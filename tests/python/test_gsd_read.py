"""boidloop's GSD trajectories as Debian's python3-gsd (gsd 2.7) reads them, and files written by
gsd.hoomd as boidloop reads them.

BOIDLOOP_GSD_FIXTURE names the folder where gsd_fixture wrote fixture.gsd and fixture.json (the
values each frame should hold); BOIDLOOP_GSD_FIXTURE_EXE is gsd_fixture itself, whose --read mode
prints a file's frames as boidloop reads them.
"""

import json
import math
import os
import pathlib
import subprocess

import gsd.fl
import gsd.hoomd
import numpy
import pytest

FLOAT_TOL = 1e-6  # float32 positions of order 1


def fixture_dir():
    value = os.environ.get("BOIDLOOP_GSD_FIXTURE")
    if not value:
        pytest.fail("BOIDLOOP_GSD_FIXTURE is not set: run through ctest (python_gsd_read)")
    return pathlib.Path(value)


@pytest.fixture(scope="module")
def expected():
    with open(fixture_dir() / "fixture.json", encoding="utf-8") as f:
        return json.load(f)["frames"]


@pytest.fixture(scope="module")
def trajectory():
    traj = gsd.hoomd.open(str(fixture_dir() / "fixture.gsd"), "rb")
    yield traj
    traj.close()


def positions(e):
    """Boids then nodes, as an N x 2 float64 array."""
    return numpy.column_stack(
        (numpy.array(e["x"] + e["nx"], dtype=numpy.float64),
         numpy.array(e["y"] + e["ny"], dtype=numpy.float64))).reshape(-1, 2)


def velocities(e):
    return numpy.column_stack(
        (numpy.array(e["vx"] + e["ux"], dtype=numpy.float64),
         numpy.array(e["vy"] + e["uy"], dtype=numpy.float64))).reshape(-1, 2)


def test_header():
    with gsd.fl.open(name=str(fixture_dir() / "fixture.gsd"), mode="rb") as f:
        assert f.schema == "hoomd"
        assert tuple(f.schema_version) == (1, 4)
        assert tuple(f.gsd_version) == (2, 0)
        assert f.application.startswith("boidloop")


def test_frame_count(trajectory, expected):
    assert len(expected) == 25
    assert len(trajectory) == len(expected)


def test_configuration(trajectory, expected):
    for i, e in enumerate(expected):
        frame = trajectory[i]
        assert frame.configuration.step == e["step"]
        assert frame.configuration.dimensions == 2
        box = numpy.asarray(frame.configuration.box)
        assert box.dtype == numpy.float32
        assert box[0] == box[1] and box[0] > 0
        assert list(box[2:]) == [1, 0, 0, 0]
        pos = frame.particles.position
        assert numpy.all(numpy.abs(pos[:, :2]) < box[0] / 2), f"frame {i}: a particle outside"


def test_particles(trajectory, expected):
    for i, e in enumerate(expected):
        frame = trajectory[i]
        nb, nn = e["n_boids"], e["n_nodes"]
        n = nb + nn
        p = frame.particles
        assert p.N == n
        assert list(p.types) == ["boid", "node"]
        assert list(p.typeid) == [0] * nb + [1] * nn
        assert p.position.shape == (n, 3) and p.position.dtype == numpy.float32
        assert p.velocity.shape == (n, 3) and p.velocity.dtype == numpy.float32
        assert p.orientation.shape == (n, 4)
        assert numpy.all(p.diameter > 0)
        assert p.mass.dtype == numpy.float32 and numpy.all(p.mass == 1)  # no masses given

        exact = positions(e)
        origin = exact[nb:].mean(axis=0)
        got_origin = numpy.asarray(frame.log["boidloop/origin"]).reshape(-1)
        assert numpy.allclose(got_origin, origin, rtol=0, atol=1e-12)
        assert numpy.allclose(p.position[:, :2], exact - got_origin, rtol=0, atol=FLOAT_TOL)
        assert numpy.all(p.position[:, 2] == 0)
        assert numpy.allclose(p.velocity[:, :2], velocities(e), rtol=0, atol=FLOAT_TOL)
        assert numpy.all(p.velocity[:, 2] == 0)

        v = velocities(e)
        heading = numpy.arctan2(v[:nb, 1], v[:nb, 0])
        q = p.orientation
        assert numpy.allclose(q[:nb, 0], numpy.cos(heading / 2), atol=FLOAT_TOL)
        assert numpy.allclose(q[:nb, 3], numpy.sin(heading / 2), atol=FLOAT_TOL)
        assert numpy.all(q[:nb, 1:3] == 0)
        assert numpy.all(q[nb:] == numpy.array([1, 0, 0, 0], dtype=numpy.float32))


def test_bonds_close_the_loop(trajectory, expected):
    for i, e in enumerate(expected):
        b = trajectory[i].bonds
        nb, nn = e["n_boids"], e["n_nodes"]
        assert b.N == nn
        assert list(b.types) == ["spring"]
        assert list(b.typeid) == [0] * nn
        want = [[nb + k, nb + (k + 1) % nn] for k in range(nn)]
        assert b.group.tolist() == want


def test_exact_copies_and_logs(trajectory, expected):
    for i, e in enumerate(expected):
        log = trajectory[i].log
        pos = numpy.asarray(log["particles/position_double"])
        vel = numpy.asarray(log["particles/velocity_double"])
        assert pos.dtype == numpy.float64 and vel.dtype == numpy.float64
        assert numpy.array_equal(pos, positions(e)), f"frame {i}: positions not bit-exact"
        assert numpy.array_equal(vel, velocities(e)), f"frame {i}: velocities not bit-exact"
        assert float(numpy.asarray(log["boidloop/time"]).reshape(-1)[0]) == e["time"]
        assert not any(k.startswith("boidloop/") and k.endswith("_double") for k in log)
        assert set(e["log"]) == {"energy", "polar_order", "extra"}
        for name, value in e["log"].items():
            got = numpy.asarray(log[name])
            assert got.dtype == numpy.float64
            got = float(got.reshape(-1)[0])
            if value is None:  # not logged in this frame: NaN
                assert math.isnan(got), f"frame {i}: log {name}"
            else:
                assert got == value, f"frame {i}: log {name}"


def test_snapshots_validate(trajectory):
    for i in range(len(trajectory)):
        trajectory[i].validate()


def boidloop_read(path):
    exe = os.environ.get("BOIDLOOP_GSD_FIXTURE_EXE")
    if not exe:
        pytest.fail("BOIDLOOP_GSD_FIXTURE_EXE is not set: run through ctest (python_gsd_read)")
    out = subprocess.run([exe, "--read", str(path)], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)["frames"]


def hoomd_snapshot(step, nb, nn, rng, log_names=("kinetic",)):
    s = gsd.hoomd.Snapshot()
    s.configuration.step = step
    s.configuration.dimensions = 2
    s.configuration.box = [10, 10, 1, 0, 0, 0]
    s.particles.N = nb + nn
    s.particles.types = ["boid", "node"]
    s.particles.typeid = [0] * nb + [1] * nn
    pos = numpy.zeros((nb + nn, 3), dtype=numpy.float32)
    pos[:, :2] = rng.uniform(-2, 2, size=(nb + nn, 2))
    s.particles.position = pos
    vel = numpy.zeros((nb + nn, 3), dtype=numpy.float32)
    vel[:, :2] = rng.uniform(-1, 1, size=(nb + nn, 2))
    s.particles.velocity = vel
    for name in log_names:
        s.log[name] = numpy.array([0.5 * step], dtype=numpy.float64)
    return s


def test_boidloop_reads_files_gsd_wrote(tmp_path):
    """gsd.hoomd leaves out of later frames the chunks equal to frame 0's (types, typeid):
    boidloop takes them from frame 0."""
    rng = numpy.random.default_rng(3)
    snaps = [hoomd_snapshot(5 * k, 6, 4, rng) for k in range(4)]
    snaps.append(hoomd_snapshot(100, 3, 5, rng))
    path = tmp_path / "from_gsd.gsd"
    with gsd.hoomd.open(str(path), "wb") as traj:
        traj.extend(snaps)
    frames = boidloop_read(path)
    assert len(frames) == len(snaps)
    for s, f in zip(snaps, frames):
        nb = int(numpy.count_nonzero(s.particles.typeid == 0))
        assert f["step"] == s.configuration.step
        assert f["n_boids"] == nb and f["n_nodes"] == s.particles.N - nb
        assert not f["exact"]
        assert f["time"] is None
        pos, vel = s.particles.position, s.particles.velocity
        assert f["x"] + f["nx"] == [float(v) for v in pos[:, 0]]
        assert f["y"] + f["ny"] == [float(v) for v in pos[:, 1]]
        assert f["vx"] + f["ux"] == [float(v) for v in vel[:, 0]]
        assert f["vy"] + f["uy"] == [float(v) for v in vel[:, 1]]
        assert f["log"] == {"kinetic": 0.5 * s.configuration.step}


def test_gsd_appends_to_boidloop_files(tmp_path, expected):
    """A frame gsd.hoomd appends to a boidloop trajectory (with the log names of frame 0, as
    gsd.hoomd needs): both read the whole file."""
    path = tmp_path / "appended.gsd"
    path.write_bytes((fixture_dir() / "fixture.gsd").read_bytes())
    rng = numpy.random.default_rng(4)
    with gsd.hoomd.open(str(path), "rb+") as traj:
        traj.append(hoomd_snapshot(999, 2, 5, rng, ("energy", "polar_order", "extra")))
    with gsd.hoomd.open(str(path), "rb") as traj:
        assert len(traj) == len(expected) + 1
        assert traj[-1].configuration.step == 999
    frames = boidloop_read(path)
    assert len(frames) == len(expected) + 1
    for e, f in zip(expected, frames):
        assert f["exact"]
        for key in ("x", "y", "vx", "vy", "nx", "ny", "ux", "uy", "step", "time"):
            assert f[key] == e[key]
        assert f["log"] == e["log"]
    last = frames[-1]
    assert last["step"] == 999 and last["n_boids"] == 2 and last["n_nodes"] == 5
    assert not last["exact"]
    assert last["log"] == {"energy": 499.5, "polar_order": 499.5, "extra": 499.5}
