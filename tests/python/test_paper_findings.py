"""The paper's findings, checked on the data that `boidloop paper all` writes (the --quick run in
CI; the full run for docs/reproduction.md): Fig. 1(a), (c) corrugation trends, Fig. 2 states
along d_align, Fig. 3 curves equal to Eq. (24), Fig. 4 growth rates.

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


@pytest.mark.parametrize("fig", ["fig1", "fig2", "fig3", "fig4"])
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


def grid(panel):
    rows = table(f"fig2/{panel}.csv")
    xs = sorted({float(r["x"]) for r in rows})
    ys = sorted({float(r["y"]) for r in rows})
    assert len(xs) >= 3, f"{panel}: fewer than three d_align values"
    state = {(float(r["x"]), float(r["y"])): r["flock"] for r in rows}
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
    # Over the whole grid: most runs at the smallest d_align are gas, most at the largest bullet
    # (docs/reproduction.md names the rows that are not).
    y_key, xs, ys, state = grid(panel)
    first = [state[(xs[0], y)] for y in ys]
    last = [state[(xs[-1], y)] for y in ys]
    assert 2 * first.count("gas") > len(ys), f"{panel}, d_align = {xs[0]}: {first}"
    assert 2 * last.count("bullet") > len(ys), f"{panel}, d_align = {xs[-1]}: {last}"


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
