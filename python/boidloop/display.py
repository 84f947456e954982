"""Rich display in notebooks: _repr_png_ and _repr_html_ of a Simulation and of a Run.

A Simulation shows its current state as plot.snapshot draws it; a Run its last state beside its
band sums, with its status and classification. The pictures are small (a few hundred pixels, a
few tens of kB) and drawn with matplotlib's Agg canvas directly, so that showing one changes no
pyplot state and opens no window.
"""

import base64
import html
import io

from . import plot

# Inches at DPI: a 240-pixel snapshot, as small as still shows the loop's corrugations.
DPI = 80
SNAPSHOT_INCHES = 3.0


def _figure(width, height):
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    fig = Figure(figsize=(width, height), dpi=DPI)
    FigureCanvasAgg(fig)
    return fig


def _png(fig):
    out = io.BytesIO()
    fig.savefig(out, format="png", dpi=DPI)
    return out.getvalue()


def snapshot_png(source, **kwargs):
    """A PNG (bytes) of plot.snapshot(source, **kwargs) on a small square canvas."""
    fig = _figure(SNAPSHOT_INCHES, SNAPSHOT_INCHES)
    ax = fig.add_axes([0.02, 0.02, 0.96, 0.96])
    plot.snapshot(ax, source, **kwargs)
    return _png(fig)


def run_png(run):
    """A PNG of a Run: its last state and, when it recorded samples, its band sums."""
    fig = _figure(2.2 * SNAPSHOT_INCHES, SNAPSHOT_INCHES)
    left = fig.add_axes([0.01, 0.02, 0.44, 0.96])
    plot.snapshot(left, _last_state(run), label=f"t = {run.summary.get('t', 0.0):.1f} t_R"
                  if isinstance(run.summary.get("t"), (int, float)) else None)
    right = fig.add_axes([0.58, 0.17, 0.4, 0.78])
    plot.band_sums(right, run)
    return _png(fig)


def _last_state(run):
    trajectory = run.trajectory
    if trajectory is not None and len(trajectory) > 0:
        return trajectory[-1]
    return run.final_state


def _img(png):
    data = base64.b64encode(png).decode("ascii")
    return f'<img src="data:image/png;base64,{data}" alt="snapshot"/>'


def _table(rows):
    cells = "".join(f"<tr><th style='text-align:left'>{html.escape(str(k))}</th>"
                    f"<td style='text-align:left'>{html.escape(str(v))}</td></tr>"
                    for k, v in rows)
    return f"<table>{cells}</table>"


def simulation_png(sim):
    return snapshot_png(sim)


def simulation_html(sim):
    p = sim.params
    rows = [("n_boids, n_nodes", f"{sim.n_boids}, {sim.n_nodes}"),
            ("t / t_R", f"{sim.time:g} (step {sim.step_count})"),
            ("d_align / R", f"{p.d_align:g}"), ("alpha_bend", f"{p.alpha_bend:g}"),
            ("mass_ratio", f"{p.mass_ratio:g}"), ("seed", p.seed)]
    return f"<div><b>boidloop.Simulation</b>{_table(rows)}{_img(simulation_png(sim))}</div>"


def run_html(run):
    s = run.summary
    c = s.get("analysis", {}).get("classification", {})
    rows = [("directory", run.dir), ("status", s.get("status")),
            ("flock, boundary", f"{c.get('flock', '?')}, {c.get('boundary', '?')}")]
    for band in ("3_7", "10_20"):
        g = s.get("analysis", {}).get(f"growth_{band}", {})
        if g.get("growth"):
            rows.append((f"γ t_R, m = {band.replace('_', '-')}",
                         f"{g['gamma_tR']:.3f} ± {g['gamma_err']:.3f}"))
    return f"<div><b>boidloop.Run</b>{_table(rows)}{_img(run_png(run))}</div>"
