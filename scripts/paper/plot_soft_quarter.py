"""A loop soft on one quarter beside the uniform loop, from DIR/kymograph.csv, DIR/halves.csv and
DIR/runs.csv (`boidloop paper soft_quarter`): (a, b) the corrugation of each arc along the loop
over time, soft and uniform loop, first seed (the soft quarter is s < 1/4, between the dashed
lines); (c) the rms corrugation over the soft quarter and over the rest of each loop, means over
the seeds; (d) the distance of the node centroid from its start. Writes DIR/soft_quarter.png.

    /usr/bin/python3 scripts/paper/plot_soft_quarter.py DIR
"""

import statistics
import sys

from paper_plot import number, plt, read_table, save


def kymograph(rows, loop):
    """Times, arc centres and the rms corrugation [time][arc] of the loop's first seed."""
    first = min(int(r["replica"]) for r in rows if r["loop"] == loop)
    cells = {}
    for r in rows:
        if r["loop"] == loop and int(r["replica"]) == first:
            cells[(number(r["t"]), int(r["arc"]))] = number(r["rms"])
    times = sorted({t for t, _ in cells})
    arcs = sorted({a for _, a in cells})
    return times, arcs, [[cells[(t, a)] for a in arcs] for t in times]


def mean_over_seeds(rows, loop, column):
    by_t = {}
    for r in rows:
        if r["loop"] == loop:
            by_t.setdefault(number(r["t"]), []).append(number(r[column]))
    times = sorted(by_t)
    return times, [statistics.fmean(by_t[t]) for t in times]


def main(directory):
    kymo = read_table(f"{directory}/kymograph.csv")
    halves = read_table(f"{directory}/halves.csv")
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    top = max(number(r["rms"]) for r in kymo)
    for ax, loop, title in ((axes[0][0], "soft", "(a) soft quarter"),
                            (axes[0][1], "uniform", "(b) uniform loop")):
        times, arcs, z = kymograph(kymo, loop)
        n = len(arcs)
        image = ax.imshow([list(col) for col in zip(*z)], origin="lower", aspect="auto",
                          extent=(times[0], times[-1], 0, 1), vmin=0, vmax=top, cmap="magma")
        if loop == "soft":
            for s in (0.0, 0.25):
                ax.axhline(s, color="cyan", ls="--", lw=1)
        ax.set_title(f"{title}: corrugation along the loop ({n} arcs)")
        ax.set_xlabel("t / t_R")
        ax.set_ylabel("arc fraction s")
        fig.colorbar(image, ax=ax, label="rms corrugation / R")
    for loop, colour in (("soft", "tab:red"), ("uniform", "tab:blue")):
        for column, ls, part in (("soft_rms", "-", "s < 1/4"), ("rest_rms", ":", "s > 1/4")):
            t, v = mean_over_seeds(halves, loop, column)
            axes[1][0].plot(t, v, ls, color=colour, label=f"{loop} loop, {part}")
        t, d = mean_over_seeds(halves, loop, "centroid_displacement")
        axes[1][1].plot(t, d, color=colour, label=f"{loop} loop")
    axes[1][0].set_title("(c) rms corrugation, mean over seeds")
    axes[1][0].set_xlabel("t / t_R")
    axes[1][0].set_ylabel("rms corrugation / R")
    axes[1][0].legend(fontsize=8)
    axes[1][1].set_title("(d) node centroid's distance from its start, mean over seeds")
    axes[1][1].set_xlabel("t / t_R")
    axes[1][1].set_ylabel("|X(t) - X(0)| / R")
    axes[1][1].legend(fontsize=8)
    fig.tight_layout()
    save(fig, f"{directory}/soft_quarter.png")


if __name__ == "__main__":
    main(sys.argv[1])
