"""Figures on a matplotlib axis, in the paper's style.

    import matplotlib.pyplot as plt
    import boidloop, boidloop.plot
    fig, (a, b) = plt.subplots(1, 2, figsize=(8, 4))
    boidloop.plot.snapshot(a, sim)            # Fig. 1: boids and the loop
    boidloop.plot.band_sums(b, run)           # Fig. 4: sum A_m / R over m = 3-7 and 10-20

Lengths are in R and times in t_R. matplotlib is imported only by these functions' callers (they
take an axis), so `import boidloop` does not need it.
"""

import math

import numpy

from . import _boidloop

__all__ = ["snapshot", "band_sums", "BOID_COLOR", "NODE_COLOR"]

# The paper's Fig. 1 colours, as `boidloop render` draws them (render/snapshot.hpp).
BOID_COLOR = "#000080"
NODE_COLOR = "#ff0000"
# Above this many boids, arrows would merge into a solid disc: dots show the density better.
_MAX_ARROWS = 2000
# The bands of Fig. 4 (inclusive), as the band_3_7 and band_10_20 columns of timeseries.csv.
BANDS = ((3, 7), (10, 20))


def _frame_arrays(frame):
    """(boid x, boid v, node x, time) of a gsd.hoomd frame: the exact doubles of
    log/particles/position_double and velocity_double where the file holds them (log/boidloop/*
    in older files), else the float positions plus the origin."""
    particles = frame.particles
    types = list(particles.types)
    if "boid" not in types or "node" not in types:
        raise ValueError(f"a GSD frame with types {types}: expected 'boid' and 'node'")
    log = getattr(frame, "log", {}) or {}
    group = next((g for g in ("particles", "boidloop") if f"{g}/position_double" in log), None)
    if group is not None:
        xy = numpy.asarray(log[f"{group}/position_double"], dtype=float).reshape(-1, 2)
        v = numpy.asarray(log.get(f"{group}/velocity_double", particles.velocity[:, :2]),
                          dtype=float).reshape(-1, 2)
    else:
        origin = numpy.asarray(log.get("boidloop/origin", [0.0, 0.0]), dtype=float).reshape(2)
        xy = numpy.asarray(particles.position[:, :2], dtype=float) + origin
        v = numpy.asarray(particles.velocity[:, :2], dtype=float)
    typeid = numpy.asarray(particles.typeid)
    boids, nodes = typeid == types.index("boid"), typeid == types.index("node")
    t = log.get("boidloop/time")
    time = float(numpy.asarray(t).reshape(-1)[0]) if t is not None else None
    return xy[boids], v[boids], xy[nodes], time


def state_arrays(source):
    """(boid_positions, boid_velocities, node_positions, time or None) of a Simulation, a
    State, a tuple of the four (N, 2) arrays or a gsd.hoomd frame."""
    if isinstance(source, _boidloop.Simulation):
        return source.boid_positions, source.boid_velocities, source.node_positions, source.time
    if isinstance(source, _boidloop.State):
        return source.boid_positions, source.boid_velocities, source.node_positions, None
    if isinstance(source, (tuple, list)) and len(source) == 4:
        x, v, nodes, _ = (numpy.asarray(a, dtype=float).reshape(-1, 2) for a in source)
        return x, v, nodes, None
    if hasattr(source, "particles"):
        return _frame_arrays(source)
    raise TypeError("snapshot: expected a Simulation, a State, a tuple (boid_positions, "
                    "boid_velocities, node_positions, node_velocities) or a gsd.hoomd frame, "
                    f"not {type(source).__name__}")


def snapshot(ax, source, *, view=1.3, arrows=None, boid_size=0.035, label=None,
             boid_color=BOID_COLOR, node_color=NODE_COLOR):
    """Draws one state on `ax` as the paper's Fig. 1 does: boids navy, pointing along their
    velocities, the loop a red line through its nodes, centred on the node centroid, equal aspect.

    source: a Simulation, a State, a tuple of the four (N, 2) arrays or a gsd.hoomd frame (of
    a boidloop trajectory, or any HOOMD file with types "boid" and "node").
    view: half the visible width, in R (the centre is the node centroid).
    arrows: boids as arrows of length boid_size (in R) along their velocities (True) or as dots
    (False); default arrows up to 2000 boids.
    label: text in the top-left corner; default "t = ... t_R" when the time is known, "" for none.
    Returns ax.
    """
    x, v, nodes, time = state_arrays(source)
    if view <= 0 or not math.isfinite(view):
        raise ValueError(f"view = {view}: must be a finite number > 0 (half the width, in R)")
    centre = nodes.mean(axis=0) if len(nodes) else numpy.zeros(2)
    if arrows is None:
        arrows = len(x) <= _MAX_ARROWS
    if len(nodes):
        loop = numpy.vstack([nodes, nodes[:1]])
        ax.plot(loop[:, 0], loop[:, 1], "-", color=node_color, lw=0.8, zorder=1)
        ax.plot(nodes[:, 0], nodes[:, 1], "o", color=node_color, ms=1.6, zorder=2)
    if len(x) and arrows:
        speed = numpy.hypot(v[:, 0], v[:, 1])
        # A boid at rest points along +x, as in `boidloop render`.
        ux = numpy.where(speed > 0, v[:, 0] / numpy.where(speed > 0, speed, 1), 1.0)
        uy = numpy.where(speed > 0, v[:, 1] / numpy.where(speed > 0, speed, 1), 0.0)
        ax.quiver(x[:, 0], x[:, 1], ux * boid_size, uy * boid_size, angles="xy",
                  scale_units="xy", scale=1, pivot="middle", color=boid_color, width=0.004,
                  headwidth=3, headlength=3, headaxislength=2.7, zorder=3)
    elif len(x):
        ax.plot(x[:, 0], x[:, 1], ".", color=boid_color, ms=1.0, zorder=3)
    ax.set_xlim(centre[0] - view, centre[0] + view)
    ax.set_ylim(centre[1] - view, centre[1] + view)
    ax.set_aspect("equal")
    ax.set_xticks([])
    ax.set_yticks([])
    if label is None:
        label = f"t = {time:.1f} t_R" if time is not None else ""
    if label:
        ax.text(0.03, 0.97, label, transform=ax.transAxes, ha="left", va="top", fontsize="small")
    return ax


def _band_columns(source):
    """(t, {band: sums}, growth fits or {}) of a Run, a Simulation, a dict of columns as
    Simulation.timeseries() returns, or a structured array with band_3_7 and band_10_20."""
    fits = {}
    summary = getattr(source, "summary", None)
    if isinstance(summary, dict):
        analysis = summary.get("analysis", {})
        fits = {band: analysis.get(f"growth_{band[0]}_{band[1]}") for band in BANDS}
    if isinstance(source, _boidloop.Simulation):
        source = source.timeseries()
    elif hasattr(source, "timeseries") and not callable(source.timeseries):
        source = source.timeseries
    names = source.dtype.names if hasattr(source, "dtype") else tuple(source.keys())
    t = numpy.asarray(source["t"], dtype=float)
    sums = {}
    for lo, hi in BANDS:
        column = f"band_{lo}_{hi}"
        if column in names:
            sums[(lo, hi)] = numpy.asarray(source[column], dtype=float)
        elif "amplitude" in names:
            sums[(lo, hi)] = numpy.asarray(source["amplitude"])[:, lo:hi + 1].sum(axis=1)
        else:
            raise ValueError(f"band_sums: the time series has neither '{column}' nor "
                             "'amplitude'")
    return t, sums, fits


def band_sums(ax, source, *, fits=True, colors=("C0", "C3")):
    """Draws the band sums of Fig. 4 on `ax` against t / t_R, on a logarithmic axis: sum A_m / R
    over m = 3-7 and over m = 10-20.

    source: a Run (boidloop.load_run), a Simulation (its recorded samples), a dict of columns as
    Simulation.timeseries() returns, or a timeseries.csv structured array.
    fits: for a Run, also the exponential growth fitted over its window (summary.json's
    analysis.growth_3_7 and growth_10_20), dashed, labelled with gamma t_R.
    Returns ax.
    """
    t, sums, growth = _band_columns(source)
    for (band, y), color in zip(sums.items(), colors):
        shown = y > 0  # the start is an exact circle: its sums may be 0, off a log axis
        ax.semilogy(t[shown], y[shown], color=color, lw=1.0, label=f"m = {band[0]}-{band[1]}")
        fit = growth.get(band) if fits else None
        if fit and fit.get("growth") and fit.get("gamma_tR") is not None:
            window = shown & (t >= fit["t_start"]) & (t <= fit["t_end"])
            if window.any():
                tw, g = t[window], fit["gamma_tR"]
                mid = numpy.log(y[window]).mean() - g * (tw.mean())
                ax.semilogy(tw, numpy.exp(mid + g * tw), "--", color="black", lw=0.8,
                            label=f"fit m = {band[0]}-{band[1]}: γ t_R = {g:.2f}")
    ax.set_xlabel("t / t_R")
    ax.set_ylabel("Σ A_m / R")
    ax.legend(fontsize="small")
    return ax
