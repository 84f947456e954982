"""boidloop.Simulation against the `boidloop` command: the same config and seed give the same
bits, and checkpoints and trajectory frames load the state the command wrote."""

import csv
import threading
import time

import numpy
import pytest

import boidloop
from conftest import REFERENCE_SEED, REFERENCE_SETS, read_state_csv, run_cli

STEPS = 200  # t_max / dt of the reference run


@pytest.fixture(scope="module")
def finished(reference_params):
    sim = boidloop.Simulation(reference_params, seed=REFERENCE_SEED, threads=1)
    sim.run()
    return sim


def cli_state(cli_run):
    arrays = read_state_csv(cli_run / "final_state.csv")
    return boidloop.State(*arrays, step=STEPS)


def test_run_ends_on_the_cli_final_state_bit_for_bit(finished, cli_run):
    expected = cli_state(cli_run)
    assert finished.step_count == STEPS
    assert finished.time == pytest.approx(1.0, abs=1e-12)
    for name in ("boid_positions", "boid_velocities", "node_positions", "node_velocities"):
        numpy.testing.assert_array_equal(getattr(finished, name), getattr(expected, name),
                                         err_msg=name)
    assert finished.state_hash() == expected.hash()
    assert finished.state == expected


def test_step_n_gives_the_bits_of_run_for_any_thread_count(finished, reference_params):
    for threads in (1, 2):
        sim = boidloop.Simulation(reference_params, seed=REFERENCE_SEED, threads=threads)
        sim.step(STEPS // 2)
        sim.step(STEPS - STEPS // 2)
        assert sim.state_hash() == finished.state_hash(), f"threads={threads}"


def test_seed_argument_is_the_seed_key(reference_params):
    a = boidloop.Simulation(reference_params, seed=11)
    b = boidloop.Simulation(reference_params.replace(seed=11))
    c = boidloop.Simulation(reference_params, seed=12)
    assert a.params.seed == 11
    assert a.state_hash() == b.state_hash()
    assert a.state_hash() != c.state_hash()


def test_arrays_have_the_documented_shapes_and_dtypes_and_are_copies(finished):
    p = finished.params
    shapes = {"boid_positions": (p.n_boids, 2), "boid_velocities": (p.n_boids, 2),
              "node_positions": (p.n_nodes, 2), "node_velocities": (p.n_nodes, 2)}
    for name, shape in shapes.items():
        a = getattr(finished, name)
        assert a.shape == shape and a.dtype == numpy.float64, name
        assert a.flags["C_CONTIGUOUS"] and a.flags["OWNDATA"], name
    before = finished.state_hash()
    finished.boid_positions[:] = 0.0
    assert finished.state_hash() == before


def test_checkpoint_loads_the_cli_state_and_params(cli_run, reference_params):
    sim = boidloop.Simulation.from_checkpoint(str(cli_run / "checkpoint.bin"))
    assert sim.params == reference_params.replace(seed=REFERENCE_SEED)
    assert sim.state == cli_state(cli_run)


def test_checkpoint_round_trip_continues_bit_for_bit(tmp_path, reference_params):
    straight = boidloop.Simulation(reference_params, seed=3)
    straight.step(60)
    half = boidloop.Simulation(reference_params, seed=3)
    half.step(25)
    half.save_checkpoint(str(tmp_path / "c.bin"))
    resumed = boidloop.Simulation.from_checkpoint(str(tmp_path / "c.bin"))
    assert resumed.step_count == 25
    resumed.step(35)
    assert resumed.state_hash() == straight.state_hash()


def test_gsd_frames_load_the_cli_states(cli_run, reference_params):
    path = str(cli_run / "trajectory.gsd")
    last = boidloop.Simulation.from_gsd(path, params=reference_params)
    assert last.state == cli_state(cli_run)
    # Frame 2 is step 100; with the run's params it continues to the same final bits.
    middle = boidloop.Simulation.from_gsd(path, frame=2,
                                          params=reference_params.replace(seed=REFERENCE_SEED))
    assert middle.step_count == 100
    middle.run()
    assert middle.state == cli_state(cli_run)


def test_from_config_reads_the_cli_config(cli_run, finished):
    sim = boidloop.Simulation.from_config(str(cli_run / "config.toml"))
    assert sim.params == finished.params
    sim.run()
    assert sim.state_hash() == finished.state_hash()


def test_bad_files_raise_errors_naming_them(tmp_path):
    bad = tmp_path / "broken.bin"
    bad.write_bytes(b"not a checkpoint")
    with pytest.raises(ValueError, match="broken.bin"):
        boidloop.Simulation.from_checkpoint(str(bad))
    with pytest.raises(boidloop.FormatError, match="missing.gsd"):
        boidloop.Simulation.from_gsd(str(tmp_path / "missing.gsd"))


def test_timeseries_matches_the_cli_timeseries_csv(finished, cli_run):
    ts = finished.timeseries()
    with open(cli_run / "timeseries.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert len(ts["t"]) == len(rows) == STEPS // finished.params.sample_every + 1
    assert ts["step"].dtype == numpy.int64
    assert ts["amplitude"].shape == (len(rows), 41) and ts["amplitude"].dtype == numpy.float64
    numpy.testing.assert_array_equal(ts["step"], [int(r["step"]) for r in rows])
    # Every column of the file, by its name, to the bit (the file has shortest round-trip digits).
    for key in rows[0]:
        numpy.testing.assert_array_equal(ts[key], [float(r[key]) for r in rows], err_msg=key)
    band = ts["amplitude"][:, 3:8].sum(axis=1)
    numpy.testing.assert_allclose(band, ts["band_3_7"], rtol=1e-14)


def test_progress_is_called_up_to_the_total_and_can_stop_the_run(reference_params):
    calls = []
    sim = boidloop.Simulation(reference_params)
    sim.run(0.5, progress=lambda done, total: calls.append((done, total)), progress_every=20)
    assert calls == [(d, 100) for d in range(20, 101, 20)]

    def interrupt(done, total):
        if done >= 40:
            raise KeyboardInterrupt

    sim = boidloop.Simulation(reference_params)
    with pytest.raises(KeyboardInterrupt):
        sim.run(progress=interrupt, progress_every=10)
    assert sim.step_count == 40  # stopped between two steps; the run can go on
    sim.run()
    assert sim.step_count == STEPS


def test_run_refuses_a_time_already_passed(reference_params):
    sim = boidloop.Simulation(reference_params)
    sim.step(50)
    with pytest.raises(ValueError, match="already at t"):
        sim.run(0.1)
    with pytest.raises(ValueError, match="t_max"):
        sim.run(-1.0)


def test_a_dt_beyond_the_stability_limit_is_refused_as_by_the_cli(reference_params):
    unstable = boidloop.Params(dt=0.2, t_max=100.0)
    with pytest.raises(ValueError, match=r"dt = 0.2 breaks .*stab-springs.*use dt < 0.00692983"):
        boidloop.Simulation(unstable)
    sim = boidloop.Simulation(reference_params)
    with pytest.raises(ValueError, match="allow_unstable=True"):
        sim.params = reference_params.replace(dt=0.01)
    assert sim.params == reference_params


def test_a_blow_up_raises_non_finite_error():
    # dt far beyond the spring's stability limit (k_spring dt^2 >> 1).
    sim = boidloop.Simulation(boidloop.Params(dt=0.2, t_max=100.0), allow_unstable=True)
    with pytest.raises(boidloop.NonFiniteError):
        sim.run()
    assert isinstance(boidloop.NonFiniteError("x"), RuntimeError)


def test_another_thread_is_refused_while_the_simulation_steps(reference_params):
    sim = boidloop.Simulation(reference_params, threads=1)
    worker = threading.Thread(target=sim.step, args=(4000,))
    refused = []
    worker.start()
    while worker.is_alive():
        try:
            sim.boid_positions
        except RuntimeError as err:
            refused.append(str(err))
        time.sleep(0.0005)  # lets the worker take the GIL back between its chunks of steps
    worker.join()
    assert refused and all("stepping in another thread" in r for r in refused)
    assert sim.step_count == 4000


def test_new_params_go_on_from_the_state_and_sizes_stay(reference_params):
    sim = boidloop.Simulation(reference_params, seed=5)
    sim.run(0.25)
    before = sim.state
    sim.params = reference_params.replace(d_align=0.3, seed=5)
    assert sim.params.d_align == 0.3 and sim.state == before and sim.samples == []
    with pytest.raises(ValueError, match="n_boids"):
        sim.params = reference_params.replace(n_boids=100)
    with pytest.raises(ValueError, match="500"):
        boidloop.Simulation(reference_params.replace(n_boids=500), state=before)


def test_run_writes_the_bytes_of_the_cli_trajectory(cli_run, reference_params, tmp_path):
    sim = boidloop.Simulation(reference_params, seed=REFERENCE_SEED)
    out = tmp_path / "traj.gsd"
    sim.run(trajectory=out)
    expected = (cli_run / "trajectory.gsd").read_bytes()
    assert len(expected) > 10000
    assert out.read_bytes() == expected
    assert not (tmp_path / "traj.gsd.tmp").exists()


def test_frames_off_the_sample_grid_add_samples_as_the_cli_does(tmp_path, reference_params):
    # Frames every 25 steps and samples every 10, to 0.6 t_R (120 steps): the CLI samples at
    # each frame too, so its timeseries.csv has the steps of both grids and the last.
    sets = dict(REFERENCE_SETS, t_max="0.6", gsd_every="25")
    cli = run_cli(tmp_path / "cli", sets, REFERENCE_SEED)
    sim = boidloop.Simulation(reference_params.replace(t_max=0.6, gsd_every=25),
                              seed=REFERENCE_SEED)
    sim.run(trajectory=str(tmp_path / "py.gsd"))
    assert (tmp_path / "py.gsd").read_bytes() == (cli / "trajectory.gsd").read_bytes()
    with open(cli / "timeseries.csv", encoding="utf-8") as f:
        steps = [int(r["step"]) for r in csv.DictReader(f)]
    assert steps == sorted(set(range(0, 121, 10)) | set(range(0, 121, 25)))
    assert list(sim.timeseries()["step"]) == steps
    frames = boidloop.Trajectory(str(tmp_path / "py.gsd"))
    assert [frames[k].step for k in range(len(frames))] == [0, 25, 50, 75, 100, 120]


def test_callback_sees_the_simulation_every_k_steps_and_at_the_end(reference_params):
    seen = []

    def look(sim):
        seen.append((sim.step_count, sim.boid_positions.shape))

    sim = boidloop.Simulation(reference_params)
    sim.run(steps=130, every=40, callback=look)
    assert seen == [(40, (400, 2)), (80, (400, 2)), (120, (400, 2)), (130, (400, 2))]
    # Counted from step 0, as samples are: a run from step 130 calls back at 160, 200.
    seen.clear()
    sim.run(callback=look, every=40)
    assert [s for s, _ in seen] == [160, 200]
    # Every sample_every steps by default.
    seen.clear()
    boidloop.Simulation(reference_params).run(0.1, callback=look)
    assert [s for s, _ in seen] == [10, 20]


def test_the_callback_may_not_step_and_its_exception_stops_the_run(reference_params, tmp_path):
    sim = boidloop.Simulation(reference_params)
    with pytest.raises(RuntimeError, match="callback"):
        sim.run(callback=lambda s: s.step(1), every=50)
    assert sim.step_count == 50
    assert sim.run(steps=0) is None and sim.step_count == 50  # usable again

    def stop_at_100(s):
        if s.step_count == 100:
            raise KeyboardInterrupt

    sim = boidloop.Simulation(reference_params)
    out = tmp_path / "cut.gsd"
    with pytest.raises(KeyboardInterrupt):
        sim.run(trajectory=out, callback=stop_at_100, every=10)
    assert sim.step_count == 100
    # The frames written before the stop are there, whole, under the name asked for.
    frames = boidloop.Trajectory(str(out))
    assert [frames[k].step for k in range(len(frames))] == [0, 50, 100]
    assert not (tmp_path / "cut.gsd.tmp").exists()


def test_run_checks_its_arguments(reference_params, tmp_path):
    sim = boidloop.Simulation(reference_params)
    with pytest.raises(ValueError, match="not both"):
        sim.run(0.5, steps=10)
    with pytest.raises(ValueError, match="steps = -1"):
        sim.run(steps=-1)
    with pytest.raises(ValueError, match="every = 0"):
        sim.run(callback=print, every=0)
    with pytest.raises(ValueError, match="gsd_every = 0"):
        boidloop.Simulation(reference_params.replace(gsd_every=0)).run(trajectory=tmp_path / "x")
    with pytest.raises(OSError, match="nowhere"):
        sim.run(trajectory=tmp_path / "nowhere" / "t.gsd")
    with pytest.raises(TypeError):
        sim.run(0.5, None)  # everything after t is keyword-only
    assert sim.step_count == 0
