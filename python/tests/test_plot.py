"""boidloop.plot on matplotlib's Agg canvas: what each function draws, read back from the axis."""

import matplotlib

matplotlib.use("Agg")

import gsd.hoomd  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402
import pytest  # noqa: E402

import boidloop  # noqa: E402
import boidloop.plot  # noqa: E402


@pytest.fixture
def ax():
    fig, axis = plt.subplots()
    yield axis
    plt.close(fig)


def quiver_of(axis):
    (q,) = [c for c in axis.collections if isinstance(c, matplotlib.quiver.Quiver)]
    return q


def test_snapshot_draws_the_loop_closed_and_each_boid_along_its_velocity(ax, cli_run):
    state = boidloop.load_run(cli_run).final_state
    boidloop.plot.snapshot(ax, state, view=1.5)
    loop = ax.lines[0]
    xy = numpy.column_stack(loop.get_data())
    assert xy.shape == (state.node_positions.shape[0] + 1, 2)
    numpy.testing.assert_array_equal(xy[:-1], state.node_positions)
    numpy.testing.assert_array_equal(xy[-1], xy[0])
    q = quiver_of(ax)
    numpy.testing.assert_array_equal(q.X, state.boid_positions[:, 0])
    v = state.boid_velocities
    direction = numpy.column_stack((q.U, q.V))
    numpy.testing.assert_allclose(numpy.hypot(q.U, q.V), 0.035, rtol=1e-12)
    numpy.testing.assert_allclose(direction / 0.035, v / numpy.hypot(v[:, :1], v[:, 1:]),
                                  rtol=1e-12)
    centre = state.node_positions.mean(axis=0)
    assert ax.get_xlim() == pytest.approx((centre[0] - 1.5, centre[0] + 1.5))
    assert ax.get_ylim() == pytest.approx((centre[1] - 1.5, centre[1] + 1.5))
    assert ax.get_aspect() == 1.0
    assert len(ax.texts) == 0  # a State has no time: no label unless asked


def test_snapshot_of_a_simulation_is_labelled_and_many_boids_are_dots(ax):
    sim = boidloop.Simulation(boidloop.Params(n_boids=2500, n_nodes=200, dt=0.002), seed=1)
    sim.step(4)
    boidloop.plot.snapshot(ax, sim)
    assert [t.get_text() for t in ax.texts] == [f"t = {sim.time:.1f} t_R"]
    assert not any(isinstance(c, matplotlib.quiver.Quiver) for c in ax.collections)
    dots = ax.lines[-1]
    numpy.testing.assert_array_equal(dots.get_xdata(), sim.boid_positions[:, 0])


def test_a_gsd_frame_draws_as_its_exact_state(cli_run):
    traj = boidloop.Trajectory(str(cli_run / "trajectory.gsd"))
    with gsd.hoomd.open(str(cli_run / "trajectory.gsd"), "rb") as frames:
        frame = frames[2]
        drawn = []
        for source in (frame, traj[2]):
            fig, axis = plt.subplots()
            boidloop.plot.snapshot(axis, source, label="")
            drawn.append((axis.lines[0].get_xydata(), quiver_of(axis).U.copy()))
            plt.close(fig)
    numpy.testing.assert_array_equal(drawn[0][0], drawn[1][0])
    numpy.testing.assert_array_equal(drawn[0][1], drawn[1][1])
    x, v, nodes, t = boidloop.plot.state_arrays(frame)
    assert t == pytest.approx(traj.time(2))
    numpy.testing.assert_array_equal(nodes, traj[2].node_positions)


def test_snapshot_refuses_what_it_cannot_draw(ax):
    with pytest.raises(TypeError, match="Simulation"):
        boidloop.plot.snapshot(ax, "state.csv")
    with pytest.raises(ValueError, match="view = 0"):
        boidloop.plot.snapshot(ax, boidloop.Simulation(boidloop.Params(n_boids=5)), view=0)


def test_band_sums_of_a_run_are_its_timeseries_columns(ax, cli_run):
    run = boidloop.load_run(cli_run)
    boidloop.plot.band_sums(ax, run)
    ts = run.timeseries
    lines = {line.get_label(): line for line in ax.lines}
    for label, column in (("m = 3-7", "band_3_7"), ("m = 10-20", "band_10_20")):
        shown = ts[column] > 0
        numpy.testing.assert_array_equal(lines[label].get_ydata(), ts[column][shown])
        numpy.testing.assert_array_equal(lines[label].get_xdata(), ts["t"][shown])
    assert ax.get_yscale() == "log"
    assert ax.get_xlabel() == "t / t_R"


def test_band_sums_of_a_simulation_sum_its_amplitudes(ax):
    sim = boidloop.Simulation(boidloop.Params(n_boids=50, n_nodes=60, t_max=0.5))
    sim.run()
    boidloop.plot.band_sums(ax, sim)
    amplitude = sim.timeseries()["amplitude"]
    y = amplitude[:, 10:21].sum(axis=1)
    numpy.testing.assert_allclose(ax.lines[1].get_ydata(), y[y > 0], rtol=1e-14)


def test_band_sums_draw_the_growth_fit_of_a_run_over_its_window(ax, tmp_path):
    # A run directory whose band sums grow as e^{0.2 t}, with the fit summary.json would hold.
    t = numpy.linspace(0.0, 20.0, 81)
    rows = "\n".join(f"{int(k * 50)},{tk},{0.01 * numpy.exp(0.2 * tk)},{0.02}"
                     for k, tk in enumerate(t))
    (tmp_path / "timeseries.csv").write_text("step,t,band_3_7,band_10_20\n" + rows + "\n")
    (tmp_path / "summary.json").write_text(
        '{"status": "completed", "analysis": {"growth_3_7": {"growth": true, "gamma_tR": 0.2, '
        '"gamma_err": 0.01, "t_start": 5.0, "t_end": 15.0}, "growth_10_20": {"growth": false}}}')
    boidloop.plot.band_sums(ax, boidloop.load_run(tmp_path))
    (fit,) = [line for line in ax.lines if line.get_label().startswith("fit")]
    assert "0.20" in fit.get_label()
    assert fit.get_xdata().min() >= 5.0 and fit.get_xdata().max() <= 15.0
    numpy.testing.assert_allclose(fit.get_ydata(), 0.01 * numpy.exp(0.2 * fit.get_xdata()),
                                  rtol=1e-12)
