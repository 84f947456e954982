"""Fig. 2: the steady state of every run of the three grids, (a) d_repel, (b) mass ratio and
(c) N_boids against d_align, from DIR/fig2a.csv .. fig2c.csv; writes DIR/fig2.png. Markers as
the paper's: red circle gas, green triangle circulating, blue square bullet (grey cross: a run
the classifier left unclassified). Every axis is logarithmic: each range spans a factor 8 or
more. The shading gives each cell of the grid the colour of its run, as the paper's rough
shading of the regions.

    /usr/bin/python3 scripts/paper/plot_fig2.py DIR
"""

import math
import sys

from paper_plot import number, plt, read_table, save

MARKERS = {
    "gas": dict(marker="o", color="red", label="gas"),
    "circulating": dict(marker="^", color="green", label="circulating"),
    "bullet": dict(marker="s", color="blue", label="bullet"),
}
UNCLASSIFIED = dict(marker="x", color="grey", label="unclassified")
SHADE = {"gas": "#f6c9c9", "circulating": "#cfeccf", "bullet": "#cdd6f6"}
Y_LABELS = {
    "d_repel": r"$d_{repel}/R$",
    "mass_ratio": r"$M_{nodes}/M_{boids}$",
    "n_boids": r"$N_{boids}$",
}


def edges(values):
    """Cell edges in log space around sorted distinct values (geometric midpoints)."""
    v = sorted(set(values))
    if len(v) == 1:
        return [v[0] / 1.5, v[0] * 1.5]
    mids = [math.sqrt(a * b) for a, b in zip(v, v[1:])]
    return [v[0] ** 2 / mids[0]] + mids + [v[-1] ** 2 / mids[-1]]


def shade(ax, rows):
    xs = sorted({number(r["x"]) for r in rows})
    ys = sorted({number(r["y"]) for r in rows})
    ex, ey = edges(xs), edges(ys)
    for r in rows:
        colour = SHADE.get(r["flock"])
        if colour:
            i, j = xs.index(number(r["x"])), ys.index(number(r["y"]))
            ax.fill_between([ex[i], ex[i + 1]], ey[j], ey[j + 1], color=colour, linewidth=0)


def panel(ax, rows, letter):
    shade(ax, rows)
    for r in rows:
        m = MARKERS.get(r["flock"], UNCLASSIFIED)
        ax.scatter(number(r["x"]), number(r["y"]), marker=m["marker"], color=m["color"],
                   s=36, zorder=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$d_{align}/R$")
    y_key = rows[0]["y_key"]
    ax.set_ylabel(Y_LABELS.get(y_key, y_key))
    ax.set_title(f"({letter})")
    if y_key == "n_boids":
        ticks = sorted({number(r["y"]) for r in rows})
        ax.set_yticks(ticks)
        ax.set_yticklabels([f"{t:g}" for t in ticks])


def legend(fig, tables):
    """One legend for the three panels, below them, so that it hides no run."""
    shown = {r["flock"] for rows in tables for r in rows}
    entries = [m for k, m in MARKERS.items() if k in shown]
    if shown - set(MARKERS):
        entries.append(UNCLASSIFIED)
    handles = [plt.Line2D([], [], linestyle="", marker=m["marker"], color=m["color"],
                          markersize=7, label=m["label"]) for m in entries]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9,
               frameon=False)


def main(out):
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.6))
    tables = [read_table(f"{out}/fig2{letter}.csv") for letter in "abc"]
    for ax, rows, letter in zip(axes, tables, "abc"):
        panel(ax, rows, letter)
    legend(fig, tables)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save(fig, f"{out}/fig2.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
