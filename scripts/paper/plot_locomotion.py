"""The loop as a swimmer, from DIR/msd.csv and DIR/runs.csv (`boidloop paper locomotion`): (a) the
mean-squared displacement of the node centroid against lag for each case and seed, with the
persistent-walk fit where it holds and the slopes 2 (ballistic) and 1 (diffusive) as guides;
(b) each run's mean centroid speed against its net displacement over the run. Writes
DIR/locomotion.png.

    /usr/bin/python3 scripts/paper/plot_locomotion.py DIR
"""

import math
import sys

from paper_plot import number, plt, read_table, save

COLOURS = {"circulating": "tab:blue", "bullet": "tab:red", "noisy_0.3": "tab:green",
           "noisy_1": "tab:purple"}


def persistent_walk(lag, v_p, tau_p):
    x = lag / tau_p
    return 2 * v_p * v_p * tau_p * tau_p * (x - 1 + math.exp(-x))


def main(directory):
    msd = read_table(f"{directory}/msd.csv")
    runs = read_table(f"{directory}/runs.csv")
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(12, 5))
    curves = {}
    for r in msd:
        curves.setdefault((r["case"], r["replica"]), ([], []))
        curves[(r["case"], r["replica"])][0].append(number(r["lag"]))
        curves[(r["case"], r["replica"])][1].append(number(r["msd"]))
    labelled = set()
    for (case, replica), (lag, value) in sorted(curves.items()):
        colour = COLOURS.get(case, "k")
        label = case if case not in labelled else None
        labelled.add(case)
        ax.loglog(lag, value, "o", ms=2.5, color=colour, label=label)
        fit = next((x for x in runs if x["case"] == case and x["replica"] == replica), None)
        if fit and fit["fit_ok"] == "true":
            v_p, tau_p = number(fit["v_p"]), number(fit["tau_p"])
            ax.loglog(lag, [persistent_walk(t, v_p, tau_p) for t in lag], "-", lw=1,
                      color=colour)
    lags = sorted({number(r["lag"]) for r in msd})
    if lags:
        lo, hi = lags[0], lags[-1]
        ax.loglog([lo, hi], [1e-5, 1e-5 * (hi / lo) ** 2], "k--", lw=0.8, label="slope 2")
        ax.loglog([lo, hi], [1e-5, 1e-5 * (hi / lo)], "k:", lw=0.8, label="slope 1")
    ax.set_xlabel("lag / t_R")
    ax.set_ylabel("MSD of the node centroid / R^2")
    ax.set_title("(a) centroid MSD; lines: persistent-walk fits")
    ax.legend(fontsize=8)
    for r in runs:
        bx.plot(number(r["net_displacement"]), number(r["mean_centroid_speed"]), "o",
                color=COLOURS.get(r["case"], "k"))
    bx.set_xscale("log")
    bx.set_yscale("log")
    bx.set_xlabel("net displacement of the centroid / R")
    bx.set_ylabel("mean centroid speed / v0")
    bx.set_title("(b) each run")
    fig.tight_layout()
    save(fig, f"{directory}/locomotion.png")


if __name__ == "__main__":
    main(sys.argv[1])
