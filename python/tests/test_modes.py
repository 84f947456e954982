"""Sec. III C mode by mode from Python: complex modes, waves, the pressure response, the loop's
linear stability, and a run's modes.csv."""

import numpy as np

import boidloop


def ring_state(radius):
    th = 2 * np.pi * np.arange(150) / 150
    nodes = np.column_stack([radius(th) * np.cos(th), radius(th) * np.sin(th)])
    boids = np.zeros((1, 2))
    return boidloop.State(boids, boids, nodes, np.zeros_like(nodes))


def test_complex_modes_of_a_ring_with_one_mode():
    c = boidloop.complex_modes(ring_state(lambda th: 1 + 0.03 * np.cos(4 * th + 0.5)), 10)
    assert c.dtype == np.complex128 and c.shape == (11,)
    assert abs(abs(c[4]) - 0.03) < 1e-5
    assert abs(np.angle(c[4]) - 0.5) < 1e-3


def test_wave_frequencies_and_growth_of_a_travelling_wave():
    t = 0.05 * np.arange(400)
    c = 1e-3 * np.exp((0.3 - 2.5j) * t)
    w = boidloop.wave_frequencies(t, c)
    assert abs(w["omega_ccw"] - 2.5) < 1e-6
    g = boidloop.mode_growth(t, c, w["omega_ccw"])
    assert g["growth"] and abs(g["gamma"] - 0.3) < 0.006


def test_pressure_response_recovers_beta_and_delta():
    w = np.exp(-2j * 0.1 * np.arange(100))
    p = 0.16 * 25 * (0.6 - 0.1j) * w
    r = boidloop.pressure_response(p, w, 0.16, 5.0, 2.0)
    assert abs(r["beta"] - 0.6) < 1e-12 and abs(r["delta"] - 0.1) < 1e-12


def test_loop_stability_of_the_boid_free_loop():
    p = boidloop.Params()
    ring = boidloop.loop_stability.ring(p)
    assert ring["tension"] < 0 and abs(ring["radius"] - 1) < 1e-4
    roots = boidloop.loop_stability.modes(p, 10)
    assert abs(roots["bend_ccw"]["growth"] + 0.05) < 1e-12
    assert roots["spring_ccw"]["omega"] > 10 * roots["bend_ccw"]["omega"] > 0
    assert roots["bend_cw"]["omega"] < 0
    fed = boidloop.loop_stability.modes(p, 20, tension=0.159, delta=0.1)
    assert fed["bend_ccw"]["growth"] > 0


def test_a_run_has_its_modes(tmp_path):
    from boidloop import _boidloop
    assert _boidloop.run_file_names()["modes"] == "modes.csv"
    (tmp_path / "summary.json").write_text('{"status": "completed"}')
    (tmp_path / "modes.csv").write_text(
        "step,t,loop_rotation,re_1,im_1,re_2,im_2\n0,0,0.01,1,2,3,4\n10,0.05,0.02,5,6,7,8\n")
    modes = boidloop.load_run(tmp_path).modes
    assert modes["c"].shape == (2, 3)
    assert modes["c"][1, 2] == 7 + 8j and np.isnan(modes["c"][0, 0])
    assert list(modes["t"]) == [0, 0.05]
