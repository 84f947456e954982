"""Every public callable of boidloop and its submodules has a signature that inspect reads, with
the parameter names of the bindings, and a docstring."""

import inspect
import re
import types

import pytest

import boidloop
from boidloop import _signatures

MODULES = [boidloop, boidloop.linear_theory, boidloop.loop_stability, boidloop.plot]
# Made only by the module (simulations record them; boidloop.sample() makes one): calling the
# class is a TypeError, so it has no signature to read.
NOT_CONSTRUCTIBLE = {"boidloop.Sample"}


def public_callables():
    """(qualified name, callable) of every public function, class and method."""
    found = {}
    for mod in MODULES:
        names = getattr(mod, "__all__", None) or [n for n in vars(mod) if not n.startswith("_")]
        for name in names:
            obj = getattr(mod, name)
            if isinstance(obj, types.ModuleType) or not callable(obj):
                continue
            found[f"{mod.__name__}.{name}"] = obj
            if isinstance(obj, type):
                for attr, raw in vars(obj).items():
                    if attr.startswith("_") and attr != "__init__":
                        continue
                    if isinstance(raw, property) or not callable(getattr(obj, attr)):
                        continue
                    found[f"{mod.__name__}.{name}.{attr}"] = getattr(obj, attr)
    return found


CALLABLES = public_callables()


def test_the_list_covers_the_api():
    for name in ("boidloop.Simulation.run", "boidloop.Simulation.from_gsd",
                 "boidloop.Params.replace", "boidloop.Trajectory.time", "boidloop.read_state_csv",
                 "boidloop.linear_theory.k_crit", "boidloop.loop_stability.modes",
                 "boidloop.plot.snapshot", "boidloop.plot.band_sums", "boidloop.load_run",
                 "boidloop.Run.close", "boidloop.ConfigError"):
        assert name in CALLABLES, name
    assert len(CALLABLES) > 60


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_inspect_reads_the_signature_and_the_names_are_the_bindings(name):
    if name in NOT_CONSTRUCTIBLE:
        with pytest.raises(TypeError, match="constructor"):
            CALLABLES[name]()
        return
    sig = inspect.signature(CALLABLES[name])
    for p in sig.parameters.values():
        # pybind11 calls an argument without py::arg "arg0", "arg1", ...
        assert not re.fullmatch(r"arg\d+", p.name), f"{name}: unnamed argument {p.name}"


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_every_public_callable_has_a_docstring(name):
    doc = inspect.getdoc(CALLABLES[name])
    assert doc and len(doc.strip()) > 10, name


def test_simulation_run_has_its_keywords_and_defaults():
    sig = inspect.signature(boidloop.Simulation.run)
    assert list(sig.parameters) == ["self", "t", "steps", "trajectory", "every", "callback",
                                    "progress", "progress_every"]
    assert sig.parameters["t"].kind is inspect.Parameter.POSITIONAL_OR_KEYWORD
    assert all(sig.parameters[k].kind is inspect.Parameter.KEYWORD_ONLY
               for k in ("steps", "trajectory", "every", "callback"))
    assert all(p.default is None for k, p in sig.parameters.items() if k != "self")
    bound = inspect.signature(boidloop.Simulation(boidloop.Params(n_boids=10)).run)
    assert "self" not in bound.parameters
    assert list(inspect.signature(boidloop.Simulation).parameters) == [
        "params", "seed", "threads", "state", "allow_unstable"]
    assert inspect.signature(boidloop.Simulation).parameters["allow_unstable"].default is False


def test_defaults_are_the_values_of_the_bindings():
    fm = inspect.signature(boidloop.linear_theory.omega2)
    assert fm.parameters["beta_swim"].default == 0.0
    gsd = inspect.signature(boidloop.Simulation.from_gsd)
    assert gsd.parameters["frame"].default == -1


def test_wrapped_callables_behave_as_before():
    sim = boidloop.Simulation(boidloop.Params(n_boids=20, n_nodes=30), seed=2)
    sim.step(n=3)
    assert sim.step_count == 3
    with pytest.raises(TypeError):
        sim.step(nope=1)
    assert boidloop.Simulation.run.__name__ == "run"
    assert boidloop.Simulation.run.__qualname__ == "Simulation.run"


def test_parse_reads_pybind11_signature_lines():
    sig, doc = _signatures.parse(
        "f(self: m.C, a: int, b: Callable[[int, float], None] = None, *, c: str = 'x, y', "
        "d: m.P = <m.P n=1, k=2>) -> Dict[str, int]\n\nThe doc.")
    assert list(sig.parameters) == ["self", "a", "b", "c", "d"]
    assert sig.parameters["b"].default is None
    assert sig.parameters["c"].default == "x, y"
    assert sig.parameters["c"].kind is inspect.Parameter.KEYWORD_ONLY
    assert repr(sig.parameters["d"].default) == "<m.P n=1, k=2>"
    assert sig.return_annotation == "Dict[str, int]"
    assert doc == "The doc."
    sig, _ = _signatures.parse("g(**kwargs) -> None\n")
    assert sig.parameters["kwargs"].kind is inspect.Parameter.VAR_KEYWORD
    assert _signatures.parse("Overloaded function.\n\n1. g(x: int) -> None") is None
    assert _signatures.parse(None) is None
