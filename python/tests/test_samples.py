"""Samples as numpy columns and back: Simulation.timeseries(), boidloop.timeseries() and
samples_from_timeseries(), and classify()/analyze() reading either form alike."""

import numpy
import pytest

import boidloop


@pytest.fixture(scope="module")
def ran():
    sim = boidloop.Simulation(boidloop.Params(n_boids=100, n_nodes=80, t_max=6.0, window=5.0),
                              seed=2, threads=1)
    sim.run()
    return sim


def test_columns_round_trip_to_the_same_samples(ran):
    ts = ran.timeseries()
    back = boidloop.timeseries(boidloop.samples_from_timeseries(ts))
    assert list(back) == list(ts)
    for key in ts:
        assert back[key].dtype == ts[key].dtype, key
        numpy.testing.assert_array_equal(back[key], ts[key], err_msg=key)
    assert ts["escaped"].dtype == numpy.float64  # integer observables as float64 columns


def test_classify_and_analyze_read_columns_as_samples(ran):
    ts = ran.timeseries()
    assert boidloop.classify(ts, ran.params) == boidloop.classify(ran)
    # repr: the growth fits of 6 t_R leave NaNs, which == would call different.
    assert repr(boidloop.analyze(ts, ran.params)) == repr(boidloop.analyze(ran))
    # Columns of another dtype, and extra keys, are fine.
    ts32 = {k: v.astype(numpy.float32) if k == "t" else v for k, v in ts.items()}
    ts32["note"] = numpy.zeros(3)
    assert len(boidloop.samples_from_timeseries(ts32)) == len(ts["t"])


def test_a_bullet_built_from_columns_is_classified_as_one():
    n = 41  # 10 t_R at 0.25 t_R
    ts = {name: numpy.zeros(n) for name in boidloop.observables(boidloop.Simulation())}
    ts.update(t=numpy.linspace(0.0, 10.0, n), step=numpy.arange(n) * 50,
              mean_speed=numpy.ones(n), polarization=numpy.ones(n), area_over_piR2=numpy.ones(n),
              perimeter_over_2piR=numpy.ones(n), amplitude=numpy.zeros((n, 41)),
              phase=numpy.zeros((n, 41)))
    ts["amplitude"][:, 0] = 1.0
    c = boidloop.classify(ts)
    assert (c["flock"], c["boundary"]) == ("bullet", "circle"), c["reason"]


@pytest.mark.parametrize("change, words", [
    (lambda ts: ts.pop("polarization"), "no 'polarization' key"),
    (lambda ts: ts.update(area=ts["area"][:-1]), "timeseries['area']"),
    (lambda ts: ts.update(phase=ts["phase"][:, :5]), "timeseries['phase']"),
    (lambda ts: ts.update(escaped=ts["escaped"] + 0.5), "escaped[0] = 0.5"),
    (lambda ts: ts.update(t=ts["t"][::-1].copy()), "timeseries['t'][1]"),
])
def test_bad_columns_raise_value_error_naming_the_key(ran, change, words):
    ts = ran.timeseries()
    change(ts)
    with pytest.raises(ValueError, match=words.replace("[", r"\[").replace("]", r"\]")):
        boidloop.samples_from_timeseries(ts)
