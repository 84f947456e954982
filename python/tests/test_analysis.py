"""The analysis functions on constructed states with known answers, and the linear theory of
Sec. III C vectorised over numpy arrays."""

import json
import math

import numpy
import pytest

import boidloop
from boidloop import linear_theory as lt


def ring(n, radius=1.0, eps=0.0, m=0, phase=0.0):
    """n nodes at equal angles on r = radius (1 + eps cos(m theta + phase))."""
    theta = 2 * math.pi * numpy.arange(n) / n
    r = radius * (1 + eps * numpy.cos(m * theta + phase))
    return numpy.column_stack((r * numpy.cos(theta), r * numpy.sin(theta)))


def flock(n_boids, velocity, n_nodes=150, spread=0.5):
    """Boids on a small grid inside the unit ring, all with the same velocity."""
    rng = numpy.random.default_rng(5)
    boids = rng.uniform(-spread, spread, size=(n_boids, 2))
    vel = numpy.tile(numpy.asarray(velocity, dtype=float), (n_boids, 1))
    nodes = ring(n_nodes)
    return boids, vel, nodes, numpy.zeros_like(nodes)


def test_fourier_modes_of_a_corrugated_ring_give_eps_r():
    nodes = ring(300, radius=0.8, eps=0.05, m=5, phase=0.3)
    for average in ("nodes", "angle"):
        a, phi = boidloop.fourier_modes(nodes, m_max=10, average=average)
        assert a.shape == phi.shape == (11,) and a.dtype == numpy.float64
        assert a[0] == pytest.approx(0.8, rel=1e-12)
        assert a[5] == pytest.approx(0.05 * 0.8, rel=1e-9)  # A_5 = eps R
        assert phi[5] == pytest.approx(0.3, abs=1e-9)
        others = numpy.delete(a[1:], 4)
        assert numpy.all(others < 1e-12), average


def test_fourier_modes_accept_a_simulation_and_check_their_input():
    sim = boidloop.Simulation()
    a, _ = boidloop.fourier_modes(sim)
    assert a.shape == (41,) and a[0] == pytest.approx(1.0, rel=1e-3)
    with pytest.raises(ValueError, match="shape"):
        boidloop.fourier_modes(numpy.zeros((10, 3)))
    with pytest.raises(ValueError, match="finite"):
        boidloop.fourier_modes(numpy.full((10, 2), numpy.nan))
    with pytest.raises(ValueError, match="average"):
        boidloop.fourier_modes(ring(20), average="mean")


def test_observables_of_a_uniform_flock_in_a_unit_ring():
    n = 150
    state = flock(50, (0.6, 0.8), n_nodes=n)
    obs = boidloop.observables(state)
    assert obs["mean_speed"] == pytest.approx(1.0, rel=1e-12)
    assert obs["polarization"] == pytest.approx(1.0, rel=1e-12)
    assert obs["dispersion"] == pytest.approx(0.0, abs=1e-12)
    assert obs["escaped"] == 0
    assert obs["perimeter"] == pytest.approx(2 * n * math.sin(math.pi / n), rel=1e-12)
    assert obs["area"] == pytest.approx(0.5 * n * math.sin(2 * math.pi / n), rel=1e-12)


def test_observables_count_escaped_boids_and_rotation():
    nodes = ring(100)
    boids = numpy.array([[0.5, 0.0], [0.0, 0.5], [2.0, 0.0]])
    vel = numpy.array([[0.0, 1.0], [-1.0, 0.0], [0.0, 1.0]])  # counter-clockwise
    obs = boidloop.observables((boids, vel, nodes, numpy.zeros_like(nodes)))
    assert obs["escaped"] == 1
    assert obs["rotation"] == 1
    assert obs["boid_tangential"] == pytest.approx(1.0, rel=1e-12)


def test_classify_a_bullet_in_a_circle_and_a_window_too_short():
    state = boidloop.State(*flock(50, (1.0, 0.0)))
    samples = [boidloop.sample(state, t=0.5 * i) for i in range(21)]  # 10 t_R
    c = boidloop.classify(samples)
    assert (c["flock"], c["boundary"], c["reason"]) == ("bullet", "circle", "")
    assert c["numbers"]["n_samples"] == 21
    assert c["numbers"]["polarization"] == pytest.approx(1.0)
    short = boidloop.classify(samples[:4])
    assert short["flock"] == "unclassified" and short["reason"]


def test_classify_and_analyze_a_simulation():
    sim = boidloop.Simulation(boidloop.Params(t_max=1.0))
    sim.run()
    c = boidloop.classify(sim)
    # 1 t_R is shorter than the classifier's shortest window (5 t_R).
    assert (c["flock"], c["boundary"]) == ("unclassified", "unclassified") and c["reason"]
    a = boidloop.analyze(sim)
    assert a["linear_theory"]["k_crit_R"] == pytest.approx(37.8, abs=0.05)
    assert a["window"]["n_samples"] == len(sim.samples)
    # The loop as a swimmer and the crossing detector, as in summary.json.
    assert a["loop_crossed_at"] is None
    loco = a["locomotion"]
    assert loco["mean_centroid_speed"] >= 0 and loco["net_displacement"] >= 0
    assert len(loco["msd"]["lag"]) == len(loco["msd"]["msd"]) > 0
    assert set(loco["msd_fit"]) >= {"ok", "tau_p", "d_eff", "v_p", "reason"}
    assert "centroid_vx" in sim.timeseries() and "loop_crossed" in sim.timeseries()


def test_analyze_names_its_numbers_as_summary_json_does(cli_run, reference_params):
    summary = json.loads((cli_run / "summary.json").read_text())["analysis"]
    sim = boidloop.Simulation(reference_params, seed=7)
    sim.run()
    a = boidloop.analyze(sim)

    def shape(d):
        return {k: shape(v) if isinstance(v, dict) else None for k, v in d.items()}

    assert shape(a) == shape(summary)
    assert a["linear_theory"] == summary["linear_theory"]
    assert a["classification"]["thresholds"] == summary["classification"]["thresholds"]


def key_tree(d):
    """The keys of nested dicts, recursively: {key: key_tree(value) or None}."""
    return {k: key_tree(v) if isinstance(v, dict) else None for k, v in d.items()}


def test_every_dict_has_the_keys_of_summary_json(cli_run, reference_params):
    """One schema: analyze() is summary.json's "analysis", classify() its "classification",
    observables() of the final state its "final", key for key at every depth."""
    summary = json.loads((cli_run / "summary.json").read_text())
    sim = boidloop.Simulation(reference_params, seed=7)
    sim.run()
    assert key_tree(boidloop.analyze(sim)) == key_tree(summary["analysis"])
    assert key_tree(boidloop.classify(sim)) == key_tree(summary["analysis"]["classification"])
    assert boidloop.classify(sim) == summary["analysis"]["classification"]
    final = boidloop.observables(boidloop.load_run(cli_run).final_state)
    assert key_tree(final) == key_tree(summary["final"])
    for key, value in summary["final"].items():
        if value is None:  # null in the file: not a number
            assert math.isnan(final[key]), key
        else:
            assert final[key] == pytest.approx(value, rel=1e-15, abs=0), key
    # summary.json's names for the window means, the dominant mode and the theory.
    a = boidloop.analyze(sim)
    assert {"averages", "dominant_mode", "linear_theory"} <= set(a)
    assert not {"means", "dominant", "theory"} & set(a)


def test_k_crit_at_defaults_and_phase_velocity_there():
    p = boidloop.Params()
    k = lt.k_crit(p)
    assert float(k) == pytest.approx(37.8, abs=0.05)  # Eq. (25)
    assert 2 * math.pi / float(k) == pytest.approx(0.166, abs=0.001)
    assert float(lt.phase_velocity(p, k)) == pytest.approx(1.0, abs=1e-12)
    assert 2 * math.pi / lt.k_crit_approx(p) == pytest.approx(0.16, abs=0.01)  # Eq. (26)


def test_linear_theory_is_vectorised_over_k():
    p = boidloop.Params()
    k = numpy.linspace(1.0, 80.0, 17)
    w2 = lt.omega2(p, k)
    assert w2.shape == k.shape and w2.dtype == numpy.float64
    for ki, wi in zip(k, w2):
        assert wi == float(lt.omega2(p, ki))
    # Eq. (22): omega^2 = (alpha_bend k^4 + T k^2) / mu grows with k; with the swim pressure
    # beta_swim = 1 only bending is left, so omega^2 falls.
    assert numpy.all(numpy.diff(w2) > 0)
    assert numpy.all(lt.omega2(p, k, 1.0) < w2)
    g = lt.growth_rate(p, k, 0.1)
    assert g.shape == k.shape and numpy.all(g > 0)
    grid = lt.phase_velocity(p, k[:, None], numpy.array([0.0, 0.5])[None, :])
    assert grid.shape == (17, 2)
    gamma = lt.growth_rate_eq31(p, 0.1)
    assert float(lt.delta_lag_from_growth(p, gamma)) == pytest.approx(0.1, rel=1e-12)
