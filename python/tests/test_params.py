"""boidloop.Params: keyword arguments with the config keys, and the C++ checks as exceptions
that name the key, the value and the range."""

import pickle

import numpy
import pytest

import boidloop


def test_defaults_are_table_one_and_keys_keep_their_types():
    p = boidloop.Params()
    assert p.n_boids == 400 and isinstance(p.n_boids, int)
    assert p.d_align == 0.2 and isinstance(p.d_align, float)
    assert p.start == "rotating" and p.integrator == "semi_implicit"
    assert p.seed == 1
    assert list(p.to_dict()) == list(boidloop.Params.keys())
    assert boidloop.Params.keys()["d_align"]["symbol"] == "d_align"
    assert boidloop.Params.keys()["d_align"]["unit"] == "R"


def test_keywords_and_attributes_set_keys():
    p = boidloop.Params(n_boids=200, d_align=0.5, start="still", seed=2**53 - 1)
    assert (p.n_boids, p.d_align, p.start, p.seed) == (200, 0.5, "still", 2**53 - 1)
    p.k_spring = 1e4
    assert p.to_dict()["k_spring"] == 1e4
    assert repr(p) == ("Params(n_boids=200, d_align=0.5, k_spring=10000, start='still', "
                       "seed=9007199254740991)")
    assert p.replace(n_boids=100).n_boids == 100 and p.n_boids == 200


@pytest.mark.parametrize("key, value, words", [
    ("d_align", -0.2, ["d_align", "-0.2", "in [1e-06, 1000]"]),
    ("n_boids", 0, ["n_boids", "0", "[1, 10000000]"]),
    ("seed", -1, ["seed", "-1"]),
    ("start", "spinning", ["start", "spinning", "rotating|still"]),
    ("dt", float("nan"), ["dt", "nan"]),
])
def test_out_of_range_values_raise_value_error_naming_key_value_and_range(key, value, words):
    with pytest.raises(ValueError) as err:
        boidloop.Params(**{key: value})
    for word in words:
        assert word in str(err.value)


def test_numpy_numbers_are_accepted():
    p = boidloop.Params(n_boids=numpy.int64(200), d_align=numpy.float64(0.5),
                        seed=numpy.uint64(2**53 - 1))
    assert (p.n_boids, p.d_align, p.seed) == (200, 0.5, 2**53 - 1)
    assert isinstance(p.n_boids, int)


def test_cross_key_rules_raise_value_error():
    with pytest.raises(ValueError, match="inner_radius = 0.95: must be < init_radius = 0.9"):
        boidloop.Params(inner_radius=0.95)


def test_a_rejected_attribute_leaves_the_old_value():
    p = boidloop.Params()
    with pytest.raises(ValueError, match="mass_ratio"):
        p.mass_ratio = -1.0
    assert p.mass_ratio == 10.0


def test_unknown_keys_raise_params_type_error_with_the_closest_key():
    with pytest.raises(boidloop.ParamsTypeError,
                       match="unknown key 'n_boid': did you mean 'n_boids'"):
        boidloop.Params(n_boid=100)
    with pytest.raises(AttributeError):
        boidloop.Params().n_boid = 100


def test_params_type_error_is_a_type_error_and_a_value_error():
    for base in (TypeError, ValueError):
        assert issubclass(boidloop.ParamsTypeError, base)
        with pytest.raises(base, match="d_algin"):
            boidloop.Params(d_algin=0.5)


@pytest.mark.parametrize("key, value", [
    ("n_boids", 1.5), ("n_boids", True), ("d_align", "0.5"), ("start", 1)])
def test_values_of_the_wrong_type_raise_params_type_error_naming_the_key(key, value):
    with pytest.raises(boidloop.ParamsTypeError, match=key):
        boidloop.Params(**{key: value})


def test_toml_round_trip_is_exact_and_files_name_their_errors(tmp_path):
    p = boidloop.Params(d_align=0.1 + 0.2, n_nodes=77, integrator="explicit_euler")
    assert boidloop.Params.from_toml(p.to_toml()) == p
    path = tmp_path / "c.toml"
    path.write_text(p.to_toml())
    assert boidloop.Params.from_file(str(path)) == p
    path.write_text("[model]\nd_align = -1\n")
    with pytest.raises(boidloop.ConfigError, match=r"c.toml.*d_align") as err:
        boidloop.Params.from_file(str(path))
    assert isinstance(err.value, ValueError)


@pytest.mark.parametrize("protocol", range(pickle.HIGHEST_PROTOCOL + 1))
def test_params_pickle_with_every_protocol_and_compare(protocol):
    p = boidloop.Params(alpha_bend=2e-3, d_align=0.1 + 0.2)
    assert pickle.loads(pickle.dumps(p, protocol=protocol)) == p
    assert p != boidloop.Params()
    assert boidloop.Params.__module__ == "boidloop"


def test_simulation_rejects_a_bad_seed_naming_it():
    with pytest.raises(ValueError, match="seed = -5"):
        boidloop.Simulation(seed=-5)
    with pytest.raises(boidloop.ParamsTypeError, match="seed = 'x'"):
        boidloop.Simulation(seed="x")
    for threads in (0, 1025):
        with pytest.raises(ValueError, match=f"threads = {threads}: must be in \\[1, 1024\\]"):
            boidloop.Simulation(threads=threads)


def test_constraints_are_those_of_boidloop_info():
    rows = {c["id"]: c for c in boidloop.Params().constraints()}
    # The defaults keep every hard limit and break A10 only (as `boidloop info` shows).
    assert [i for i, c in rows.items() if not c["ok"]] == ["A10"]
    assert rows["A10"]["severity"] == "soft"
    springs = rows["stab-springs"]
    assert springs["severity"] == "hard" and springs["upper"] and springs["value"] == 0.005
    assert springs["limit"] == pytest.approx(0.00707107, rel=1e-5)  # sqrt(m_node / k_s)
    assert not {c["id"]: c for c in boidloop.Params(dt=0.01).constraints()}["stab-springs"]["ok"]


def _shortest(v):
    """A number as the C++ messages spell it: integers as integers, reals by their shortest
    round-trip text (repr), which for the values below is also C++'s."""
    return str(int(v)) if float(v).is_integer() else repr(float(v))


def _inside_and_outside(key):
    """A value inside the key's range (not its default) and values just outside it, as the
    command line's test of every surface (tests/cli/param_surfaces_test.cpp) takes them."""
    if key["type"] == "str" and "choices" not in key:  # a text key: a profile
        return "2 - s", [("2 -\ts", '"2 -\\u0009s"')]  # a control character
    if key["type"] == "str":
        return key["choices"][1], [("no_such_choice", '"no_such_choice"')]
    lo, hi = key["min"], key["max"]
    integer = key["type"] == "int"
    if integer:
        good = int(lo) + 1
        good = good + 1 if good == key["default"] else good
    else:
        good = 0.5 * (lo + hi) if hi != float("inf") else lo + 1
        if good == key["default"]:
            good = 0.5 * (good + hi) if hi != float("inf") else good + 1
    step = 1 if integer else 0.5
    bad = [lo - step if key["min_inclusive"] else lo]
    if hi != float("inf"):
        bad.append(hi + step if key["max_inclusive"] else hi)
    cast = int if integer else float
    return cast(good), [(cast(b), _shortest(b)) for b in bad]


@pytest.mark.parametrize("name", list(boidloop.Params.keys()))
def test_every_key_of_the_table_takes_its_range_and_refuses_the_rest_with_one_message(name):
    key = boidloop.Params.keys()[name]
    good, bad = _inside_and_outside(key)
    p = boidloop.Params(**{name: good})
    assert getattr(p, name) == good != key["default"]
    assert boidloop.Params.from_toml(p.to_toml()) == p
    for value, shown in bad:
        message = f"{name} = {shown}: must be {key['range']}"
        with pytest.raises(ValueError) as e:
            boidloop.Params(**{name: value})
        assert str(e.value) == message
        toml_value = f'"{value}"' if "choices" in key else shown
        with pytest.raises(boidloop.ConfigError) as e:
            boidloop.Params.from_toml(f"[{key['table']}]\n{name} = {toml_value}\n", "c.toml")
        assert str(e.value) == "c.toml:2: " + message
