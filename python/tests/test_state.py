"""boidloop.State: the four (N, 2) arrays in and out, copies, and the checks of their shapes."""

import copy
import pickle

import numpy
import pytest

import boidloop


@pytest.fixture(scope="module")
def stepped():
    sim = boidloop.Simulation(boidloop.Params(n_boids=50, n_nodes=60), seed=4, threads=1)
    sim.step(30)
    return sim


def test_state_arrays_are_float64_copies_of_the_right_shapes(stepped):
    s = stepped.state
    assert (s.n_boids, s.n_nodes, s.step) == (50, 60, 30)
    for name, rows in (("boid_positions", 50), ("boid_velocities", 50),
                       ("node_positions", 60), ("node_velocities", 60)):
        a = getattr(s, name)
        assert a.shape == (rows, 2) and a.dtype == numpy.float64, name
        assert a.flags["C_CONTIGUOUS"] and a.flags["OWNDATA"], name
        numpy.testing.assert_array_equal(a, getattr(stepped, name), err_msg=name)
        before = a.copy()
        a[:] = 7.0
        numpy.testing.assert_array_equal(getattr(s, name), before, err_msg=name)


def test_state_round_trips_through_arrays(stepped):
    s = stepped.state
    copy = boidloop.State(s.boid_positions, s.boid_velocities, s.node_positions,
                          s.node_velocities, step=s.step)
    assert copy == s and copy.hash() == stepped.state_hash()
    restarted = boidloop.Simulation(stepped.params, state=copy)
    assert restarted.state_hash() == stepped.state_hash()
    # float32 and lists are converted; a changed bit is a different state.
    moved = s.boid_positions
    moved[0, 0] = numpy.nextafter(moved[0, 0], 2.0)
    assert boidloop.State(moved, s.boid_velocities, s.node_positions, s.node_velocities,
                          step=s.step) != s
    small = boidloop.State(s.boid_positions.astype(numpy.float32).tolist(), s.boid_velocities,
                           s.node_positions, s.node_velocities)
    assert small.boid_positions.dtype == numpy.float64


def test_state_names_the_array_that_is_wrong(stepped):
    s = stepped.state
    with pytest.raises(ValueError, match="boid_velocities: 49 rows, but 50 boid_positions"):
        boidloop.State(s.boid_positions, s.boid_velocities[:-1], s.node_positions,
                       s.node_velocities)
    with pytest.raises(ValueError, match=r"boid_positions: must have shape \(n, 2\)"):
        boidloop.State(s.boid_positions[:, :1], s.boid_velocities, s.node_positions,
                       s.node_velocities)
    bad = s.node_positions
    bad[3, 1] = numpy.inf
    with pytest.raises(ValueError, match=r"node_positions\[3\].*must be finite"):
        boidloop.State(s.boid_positions, s.boid_velocities, bad, s.node_velocities)
    with pytest.raises(ValueError, match="step = -1"):
        boidloop.State(s.boid_positions, s.boid_velocities, s.node_positions,
                       s.node_velocities, step=-1)


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_states_pickle_and_simulations_and_samples_refuse_to(stepped, protocol):
    s = stepped.state
    back = pickle.loads(pickle.dumps(s, protocol=protocol))
    assert back == s and back.step == 30 and copy.deepcopy(s) == s
    with pytest.raises(TypeError, match="save_checkpoint"):
        pickle.dumps(stepped, protocol=protocol)
    with pytest.raises(TypeError, match="timeseries"):
        pickle.dumps(boidloop.sample(stepped), protocol=protocol)
