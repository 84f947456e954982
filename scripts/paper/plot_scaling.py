"""The scalings of the transition lines, from DIR/transitions.csv and DIR/fits.csv: (a) the
d_align of the gas/circulating transition against N_boids, (b) that of the circulating/bullet
transition against the mass ratio. Each transition is its bracket (a vertical bar between the
two neighbouring runs' d_align, the point at its geometric centre); the line is the fitted power
law, its exponent and 95 % interval in the legend; in (a) a grey line of slope -1/2 (the
paper's) through the data's mean. Writes DIR/scaling.png.

    /usr/bin/python3 scripts/paper/plot_scaling.py DIR
"""

import math
import sys

from paper_plot import number, plt, read_table, save

PANELS = [("gas_circulating", r"$N_{boids}$", "gas / circulating"),
          ("circulating_bullet", r"$M_{nodes}/M_{boids}$", "circulating / bullet")]


def panel(ax, rows, fit, xlabel, title, letter):
    xs = [number(r["value"]) for r in rows]
    lo = [number(r["d_align_lo"]) for r in rows]
    hi = [number(r["d_align_hi"]) for r in rows]
    mid = [math.sqrt(a * b) for a, b in zip(lo, hi)]
    ax.errorbar(xs, mid, yerr=[[m - a for m, a in zip(mid, lo)], [b - m for m, b in zip(mid, hi)]],
                fmt="o", color="black", capsize=3, label="transition (bracket)")
    if xs and fit and fit["exponent"] != "nan":
        b, c = number(fit["exponent"]), number(fit["prefactor"])
        line = [min(xs) / 1.2, max(xs) * 1.2]
        ax.plot(line, [c * x ** b for x in line], color="red",
                label=f"fit: exponent {b:.2f} [{number(fit['exponent_lo']):.2f}, "
                      f"{number(fit['exponent_hi']):.2f}]")
        paper = fit["paper_exponent"]
        if paper != "nan":
            p = number(paper)
            mean_log_x = sum(math.log(x) for x in xs) / len(xs)
            mean_log_y = sum(math.log(m) for m in mid) / len(mid)
            ax.plot(line, [math.exp(mean_log_y + p * (math.log(x) - mean_log_x)) for x in line],
                    color="grey", linestyle="--", label=f"paper: exponent {p:g}")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(r"$d_{align}/R$ at the transition")
    ax.set_title(f"({letter}) {title}")
    ax.legend(fontsize=8)


def main(out):
    rows = read_table(f"{out}/transitions.csv")
    fits = {r["kind"]: r for r in read_table(f"{out}/fits.csv")}
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
    for ax, (kind, xlabel, title), letter in zip(axes, PANELS, "ab"):
        panel(ax, [r for r in rows if r["kind"] == kind], fits.get(kind), xlabel, title, letter)
    fig.tight_layout()
    save(fig, f"{out}/scaling.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
