"""The noise study: the state diagrams over D_r t_R (noise_rot) by d_align at 400 and 100
boids, from DIR/noise.csv, noise_sparse.csv and their _transitions.csv (one row per point, one
per change of majority label, as for Fig. 2), and the lines where the gas ends and where the
bullet starts, from DIR/lines.csv, against D_r and against D_r over the density (Table I's as
1); writes DIR/noise.png.

The diagrams are drawn as Fig. 2's panels (scripts/paper/plot_fig2.py): each point a pie of
its label fractions, refined points smaller, transition brackets as thick segments. D_r = 0
sits one grid step below the smallest noise, on a tick labelled 0. In the line panels, each
bracket is a vertical segment at its row's noise with a marker at its geometric centre: red
where the gas ends, blue where the bullet starts; circles for 400 boids, squares for 100. If
the lines follow density/noise, the two densities' markers fall on one curve in the last panel.

    /usr/bin/python3 scripts/paper/plot_noise.py DIR
"""

import math
import sys

from paper_plot import number, plt, read_table, save
from plot_fig2 import legend, panel

PRESETS = [("noise", "400 boids"), ("noise_sparse", "100 boids (1/4 of the density)")]
LINES = {"gas_end": ("red", "gas ends"), "bullet_start": ("blue", "bullet starts")}
MARKERS = {"noise": "o", "noise_sparse": "s"}


def zero_stand_in(values):
    """Where D_r = 0 is drawn on a log axis: one grid step (the smallest ratio) below the
    smallest non-zero value."""
    positive = sorted({v for v in values if v > 0})
    if len(positive) < 2:
        return positive[0] / 3 if positive else 1e-3
    return positive[0] ** 2 / positive[1]


def with_zero_at(rows, key, stand_in):
    """The rows with a zero in column `key` replaced by `stand_in`."""
    out = []
    for r in rows:
        r = dict(r)
        if number(r[key]) == 0:
            r[key] = repr(stand_in)
        out.append(r)
    return out


def label_zero(axis_ticks, set_labels, stand_in, ticks):
    axis_ticks(ticks)
    set_labels(["0" if t == stand_in else f"{t:g}" for t in ticks])


def diagram(ax, out, name, title, letter):
    rows = read_table(f"{out}/{name}.csv")
    moves = read_table(f"{out}/{name}_transitions.csv")
    stand_in = zero_stand_in([number(r["y"]) for r in rows])
    rows, moves = with_zero_at(rows, "y", stand_in), with_zero_at(moves, "y", stand_in)
    panel(ax, rows, moves, letter)
    ax.set_ylabel(r"$D_r\, t_R$")
    ax.set_title(f"({letter}) {title}")
    label_zero(ax.set_yticks, ax.set_yticklabels, stand_in, sorted({number(r["y"]) for r in rows}))
    return rows


def lines_panel(ax, lines, x_key, x_label, letter):
    stand_in = zero_stand_in([number(r[x_key]) for r in lines])
    for r in lines:
        x = number(r[x_key]) or stand_in
        lo, hi = number(r["d_align_lo"]), number(r["d_align_hi"])
        colour = LINES[r["line"]][0]
        ax.plot([x, x], [lo, hi], color=colour, linewidth=2.5, alpha=0.4)
        ax.scatter([x], [math.sqrt(lo * hi)], color=colour, marker=MARKERS.get(r["preset"], "^"),
                   s=30, zorder=3)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(x_label)
    ax.set_ylabel(r"$d_{align}/R$")
    ax.set_title(f"({letter})")
    ticks = sorted({number(r[x_key]) or stand_in for r in lines})
    if ticks:
        ax.minorticks_off()
        label_zero(ax.set_xticks, ax.set_xticklabels, stand_in, ticks)
        ax.tick_params(axis="x", labelrotation=45, labelsize=7)


def line_legend(ax):
    handles = [plt.Line2D([], [], linestyle="", marker="o", color=c, label=t)
               for c, t in LINES.values()]
    handles += [plt.Line2D([], [], linestyle="", marker=MARKERS[p], color="black", label=t)
                for p, t in PRESETS]
    ax.legend(handles=handles, fontsize=7, loc="best")


def main(out):
    fig, axes = plt.subplots(1, 4, figsize=(20, 4.8))
    tables = [diagram(ax, out, name, title, letter)
              for ax, (name, title), letter in zip(axes[:2], PRESETS, "ab")]
    lines = read_table(f"{out}/lines.csv")
    lines_panel(axes[2], lines, "noise_rot", r"$D_r\, t_R$", "c")
    lines_panel(axes[3], lines, "noise_per_density", r"$D_r\, t_R\ /\ (\rho / \rho_{Table\ I})$",
                "d")
    line_legend(axes[3])
    legend(fig, tables)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    save(fig, f"{out}/noise.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
