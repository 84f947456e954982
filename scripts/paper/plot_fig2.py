"""Fig. 2: the steady states of the three grids, (a) d_repel, (b) mass ratio and (c) N_boids
against d_align, from DIR/fig2a.csv .. fig2c.csv (one row per point) and
DIR/fig2a_transitions.csv .. (the changes of majority label along d_align); writes DIR/fig2.png.

Each point is a pie of the fractions of its runs (replicas and both starts) with each label, in
the paper's colours: red gas, green circulating, blue bullet, orange sloshing, grey
unclassified. Points that refinement added are smaller. A black ring marks a bistable point (its
two starts have different majority labels). Each transition is drawn as the bracket between
its two neighbouring points (a thick segment) and a line through the brackets' geometric
centres from row to row. Every axis is logarithmic.

    /usr/bin/python3 scripts/paper/plot_fig2.py DIR
"""

import math
import sys

from paper_plot import number, plt, read_table, save

LABELS = ["gas", "circulating", "bullet", "sloshing", "unclassified"]
COLOURS = {"gas": "red", "circulating": "green", "bullet": "blue", "sloshing": "#e69f00",
           "unclassified": "grey"}
Y_LABELS = {
    "d_repel": r"$d_{repel}/R$",
    "mass_ratio": r"$M_{nodes}/M_{boids}$",
    "n_boids": r"$N_{boids}$",
}


def wedge(start, end, steps=24):
    """The outline of a pie slice from angle start to end (radians), as marker vertices."""
    n = max(2, int(steps * (end - start) / (2 * math.pi)) + 2)
    arc = [(math.cos(start + (end - start) * k / (n - 1)),
            math.sin(start + (end - start) * k / (n - 1))) for k in range(n)]
    return [(0.0, 0.0)] + arc + [(0.0, 0.0)]


def pie(ax, x, y, row, size):
    start = math.pi / 2
    for label in LABELS:
        cell = row.get(f"frac_{label}", "")
        f = number(cell) if cell not in ("", "nan") else 0.0
        if f <= 0:
            continue
        end = start + 2 * math.pi * f
        ax.scatter([x], [y], marker=wedge(start, end), s=size, color=COLOURS[label],
                   linewidths=0, zorder=3)
        start = end


def transitions(ax, rows):
    """Brackets as segments; the centres of each kind of change joined from row to row."""
    kinds = {}
    for r in rows:
        lo, hi, y = number(r["x_lo"]), number(r["x_hi"]), number(r["y"])
        colour = COLOURS.get(r["above"], "black")
        ax.plot([lo, hi], [y, y], color=colour, linewidth=3, alpha=0.5, zorder=2)
        kinds.setdefault((r["below"], r["above"]), {}).setdefault(y, math.sqrt(lo * hi))
    for (below, above), centres in kinds.items():
        ys = sorted(centres)
        if len(ys) > 1:
            ax.plot([centres[y] for y in ys], ys, color=COLOURS.get(above, "black"),
                    linestyle="--", linewidth=1, zorder=1)


def panel(ax, rows, moves, letter):
    transitions(ax, moves)
    for r in rows:
        x, y = number(r["x"]), number(r["y"])
        size = 45 if r["refined"] == "1" else 110
        pie(ax, x, y, r, size)
        if r["bistable"] == "1":
            ax.scatter([x], [y], s=size * 2.2, facecolors="none", edgecolors="black",
                       linewidths=1.2, zorder=4)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$d_{align}/R$")
    y_key = rows[0]["y_key"]
    ax.set_ylabel(Y_LABELS.get(y_key, y_key))
    ax.set_title(f"({letter})")
    ticks = sorted({number(r["y"]) for r in rows})
    ax.set_yticks(ticks)
    ax.set_yticklabels([f"{t:g}" for t in ticks])
    ax.minorticks_off()


def legend(fig, tables):
    """One legend for the three panels, below them, so that it hides no point."""
    shown = {label for rows in tables for r in rows for label in LABELS
             if r.get(f"frac_{label}", "") not in ("", "nan", "0")}
    handles = [plt.Line2D([], [], linestyle="", marker="o", color=COLOURS[k], markersize=7,
                          label=k) for k in LABELS if k in shown]
    handles.append(plt.Line2D([], [], linestyle="", marker="o", markerfacecolor="none",
                              markeredgecolor="black", markersize=10, label="bistable"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=9,
               frameon=False)


def main(out):
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.8))
    tables = [read_table(f"{out}/fig2{letter}.csv") for letter in "abc"]
    moves = [read_table(f"{out}/fig2{letter}_transitions.csv") for letter in "abc"]
    for ax, rows, move, letter in zip(axes, tables, moves, "abc"):
        panel(ax, rows, move, letter)
    legend(fig, tables)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save(fig, f"{out}/fig2.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
