"""The paper's findings, checked on the data that `boidloop paper all` writes (the --quick run in
CI; the full run for docs/reproduction.md): Fig. 1(a), (c) corrugation trends, Fig. 2 states
along d_align with their label fractions and transition brackets, no aligned flock called a gas
in any run, Fig. 3 curves equal to Eq. (24), Fig. 4 growth rates, the scalings' fits.

BOIDLOOP_PAPER_OUT names the --out folder of that run:

    BOIDLOOP_PAPER_OUT=paper /usr/bin/python3 -m pytest -q tests/python/test_paper_findings.py
"""

import csv
import math
import os
import pathlib

import numpy
import pytest


def out_dir():
    value = os.environ.get("BOIDLOOP_PAPER_OUT")
    if not value:
        pytest.fail("BOIDLOOP_PAPER_OUT is not set: run through ctest (paper_findings)")
    return pathlib.Path(value)


def table(name):
    path = out_dir() / name
    assert path.is_file(), f"{path} is missing"
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("fig", ["fig1", "fig2", "fig3", "fig4", "scaling"])
def test_every_figure_is_a_png(fig):
    png = out_dir() / fig / f"{fig}.png"
    assert png.is_file(), f"{png} is missing"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not list((out_dir() / fig).glob("*.tmp")), "a temporary file was left behind"


def series(rows, name):
    picked = [r for r in rows if r["series"] == name]
    assert picked, f"fig1.csv has no row of {name}"
    return sorted(picked, key=lambda r: float(r["value"]))


def test_fig1a_corrugation_shortens_as_alpha_bend_falls():
    # The softest boundary (first value) is corrugated on a shorter wavelength (higher index) than
    # the stiffest (last value), which stays smooth.
    rows = series(table("fig1/fig1.csv"), "fig1a")
    soft, stiff = int(rows[0]["corrugation_k"]), int(rows[-1]["corrugation_k"])
    assert soft > stiff, [(r["value"], r["corrugation_k"]) for r in rows]


def test_fig1c_corrugation_shortens_as_the_mass_ratio_rises():
    rows = series(table("fig1/fig1.csv"), "fig1c")
    light, heavy = int(rows[0]["corrugation_k"]), int(rows[-1]["corrugation_k"])
    assert heavy > light, [(r["value"], r["corrugation_k"]) for r in rows]


# The row of each grid at Table I's value of its other key.
TABLE_I = {"fig2a": 0.1, "fig2b": 10.0, "fig2c": 400.0}


LABELS = ["gas", "circulating", "bullet", "sloshing", "unclassified"]


def grid(panel):
    """The grid's points (refined ones left out) and their majority labels."""
    rows = [r for r in table(f"fig2/{panel}.csv") if r["refined"] == "0"]
    xs = sorted({float(r["x"]) for r in rows})
    ys = sorted({float(r["y"]) for r in rows})
    assert len(xs) >= 3, f"{panel}: fewer than three d_align values"
    state = {(float(r["x"]), float(r["y"])): r["majority"] for r in rows}
    return rows[0]["y_key"], xs, ys, state


@pytest.mark.parametrize("panel", ["fig2a", "fig2b", "fig2c"])
def test_fig2_gas_then_circulating_then_bullet_along_d_align(panel):
    # At Table I's value of the other key: gas at the smallest d_align, bullet at the largest,
    # circulating in between.
    y_key, xs, ys, state = grid(panel)
    y = TABLE_I[panel]
    assert y in ys, f"{panel} has no row at {y_key} = {y}"
    row = [state[(x, y)] for x in xs]
    assert row[0] == "gas", f"{panel}, {y_key} = {y}: {row}"
    assert row[-1] == "bullet", f"{panel}, {y_key} = {y}: {row}"
    assert "circulating" in row[1:-1], f"{panel}, {y_key} = {y}: {row}"


@pytest.mark.parametrize("panel", ["fig2a", "fig2b", "fig2c"])
def test_fig2_most_of_each_end_column_is_gas_or_bullet(panel):
    # Over the whole grid: at most points of the smallest d_align gas is a majority label (alone,
    # or tied with the other start's state), at most of the largest bullet (docs/reproduction.md
    # names the rows that are not).
    y_key, xs, ys, state = grid(panel)
    first = [state[(xs[0], y)] for y in ys]
    last = [state[(xs[-1], y)] for y in ys]
    assert 2 * sum("gas" in m.split("/") for m in first) > len(ys), f"{panel}: {first}"
    assert 2 * sum("bullet" in m.split("/") for m in last) > len(ys), f"{panel}: {last}"


@pytest.mark.parametrize("panel", ["fig2a", "fig2b", "fig2c"])
def test_fig2_fractions_of_every_point_sum_to_one_within_their_intervals(panel):
    for r in table(f"fig2/{panel}.csv"):
        assert int(r["runs"]) >= 2, r  # both starts
        fracs = [float(r[f"frac_{label}"]) for label in LABELS]
        assert sum(fracs) == pytest.approx(1.0, abs=1e-9), r
        for label in LABELS:
            lo, f, hi = (float(r[f"frac_{label}{s}"]) for s in ("_lo", "", "_hi"))
            assert 0 <= lo <= f <= hi <= 1, (label, r)


@pytest.mark.parametrize("panel", ["fig2a", "fig2b", "fig2c"])
def test_fig2_refinement_brackets_every_change(panel):
    # Every change of majority label along d_align lies between neighbours at most the preset's
    # until_factor apart (5 in the quick presets, of 2 runs a point; 1.5 in the full ones).
    rows = table(f"fig2/{panel}.csv")
    factor = 5.0 if all(r["runs"] == "2" for r in rows) else 1.5
    moves = table(f"fig2/{panel}_transitions.csv")
    assert moves, f"{panel}: no transition"
    for m in moves:
        assert float(m["factor"]) <= factor * (1 + 1e-9), m
    assert any(r["refined"] == "1" for r in rows), f"{panel}: refinement added no point"


def results_tables():
    runs = out_dir() / "runs-quick"
    if not runs.is_dir():
        runs = out_dir() / "runs"
    tables = sorted(runs.glob("*/results.csv"))
    assert tables, f"no results.csv under {runs}"
    return tables


def test_no_run_with_an_aligned_flock_is_called_a_gas():
    # A gas is disordered: every run labelled gas, in every sweep of the call, has a window
    # polarization of at most 0.3 (the classifier's gas_polarization).
    for path in results_tables():
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                if r["flock"] == "gas":
                    assert float(r["class_polarization"]) <= 0.3, (path.parent.name, r["dir"])


def test_every_sweep_table_has_the_point_columns():
    for path in results_tables():
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        for r in rows:
            assert r["majority"] != "" and int(r["point_runs"]) >= 1, (path, r["dir"])
            assert r["flock"] in LABELS, (path, r["dir"], r["flock"])
            if r["flock"] == "unclassified":
                assert r["class_reason"], (path, r["dir"])


def test_scaling_fits_have_an_exponent_and_an_interval():
    fits = {r["kind"]: r for r in table("scaling/fits.csv")}
    assert set(fits) == {"gas_circulating", "circulating_bullet"}
    for kind, r in fits.items():
        assert int(r["n"]) >= 3, r
        lo, b, hi = float(r["exponent_lo"]), float(r["exponent"]), float(r["exponent_hi"])
        assert lo < b < hi, r
    # The paper: d_align of the gas/circulating line falls as N_boids grows.
    assert float(fits["gas_circulating"]["exponent"]) < 0, fits["gas_circulating"]


def eq24_phase_velocity(mass_ratio, alpha_bend, beta, k):
    # Eq. (24) in units M_boids = v0 = R = 1: mu = M_nodes/(2 pi R), T = M_boids v0^2/(2 pi R).
    mu = mass_ratio / (2 * math.pi)
    tension = 1 / (2 * math.pi)
    omega2 = alpha_bend / mu * k**4 + tension * (1 - beta) / mu * k**2
    return numpy.sqrt(omega2) / k


def test_fig3_curves_are_eq24():
    rows = table("fig3/phase_velocity.csv")
    assert {float(r["beta_swim"]) for r in rows} == {0.0, 0.8}
    assert len({(r["mass_ratio"], r["alpha_bend"]) for r in rows}) == 5
    for r in rows:
        lam = float(r["lambda_over_R"])
        expected = eq24_phase_velocity(float(r["mass_ratio"]), float(r["alpha_bend"]),
                                       float(r["beta_swim"]), 2 * math.pi / lam)
        assert float(r["phase_velocity"]) == pytest.approx(expected, rel=1e-8), r


def growth(mass_ratio, alpha_bend, band):
    for r in table("fig4/growth.csv"):
        if (float(r["mass_ratio"]) == mass_ratio and float(r["alpha_bend"]) == alpha_bend
                and r["band"] == band):
            assert r["growth"] == "1", f"no growth fitted for {mass_ratio}, {alpha_bend}: {r}"
            return float(r["gamma"]), float(r["gamma_err"])
    pytest.fail(f"growth.csv has no row for {mass_ratio}, {alpha_bend}, band {band}")


def test_fig4_growth_at_the_default_is_near_the_papers_0_2():
    # The paper reads gamma t_R ~ 0.2 off the slope of its red line (one significant figure):
    # within a factor 2 of it, and of delta_lag ~ 0.1 through Eq. (31).
    gamma, err = growth(10.0, 1e-3, "3_7")
    assert 0.1 <= gamma <= 0.4, (gamma, err)
    assert err < 0.5 * gamma, (gamma, err)


def test_fig4_softer_boundary_grows_faster():
    # In m = 10..20, where the softest boundary's corrugations live: there the rates differ by a
    # factor 2, in m = 3..7 by less than their spread over seeds (docs/reproduction.md).
    soft, _ = growth(10.0, 1e-4, "10_20")
    default, _ = growth(10.0, 1e-3, "10_20")
    assert soft > default, (soft, default)
