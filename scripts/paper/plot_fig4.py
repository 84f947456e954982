"""Fig. 4: ln(sum_{m=3..7} A_m/R) (a) and ln(sum_{m=10..20} A_m/R) (b) against t for the five
runs, from DIR/band_sums.csv, with the fitted growth windows of DIR/growth.csv drawn as thin
black lines and their rates (and the delta_lag of Eq. (31)) in the legend; writes DIR/fig4.png.

    /usr/bin/python3 scripts/paper/plot_fig4.py DIR
"""

import math
import sys

from paper_plot import number, plt, read_table, save, style

BANDS = (("3_7", r"$\ln(\sum_{m=3}^{7} A_m/R)$"), ("10_20", r"$\ln(\sum_{m=10}^{20} A_m/R)$"))


def main(out):
    samples = read_table(f"{out}/band_sums.csv")
    fits = read_table(f"{out}/growth.csv")
    runs = {}
    for r in samples:
        runs.setdefault(r["run"], dict(m=number(r["mass_ratio"]), a=number(r["alpha_bend"]),
                                       t=[], b3_7=[], b10_20=[]))
        runs[r["run"]]["t"].append(number(r["t"]))
        runs[r["run"]]["b3_7"].append(number(r["ln_band_3_7"]))
        runs[r["run"]]["b10_20"].append(number(r["ln_band_10_20"]))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for ax, (band, ylabel), letter in zip(axes, BANDS, "ab"):
        for run, d in runs.items():
            fit = next(f for f in fits if f["run"] == run and f["band"] == band)
            label = f"$M_n/M_b$={d['m']:g}, $\\alpha_b$={d['a']:.0e}"
            if fit["growth"] == "1":
                label += (f": $\\gamma t_R$={number(fit['gamma']):.3f}"
                          f"$\\pm${number(fit['gamma_err']):.3f}, "
                          f"$\\delta_{{lag}}$={number(fit['delta_lag']):.2f}")
            else:
                label += ": no growth window"
            t = d["t"]
            y = d["b" + band]
            keep = [(ti, yi) for ti, yi in zip(t, y) if math.isfinite(yi) and ti > 0]
            ax.plot([k[0] for k in keep], [k[1] for k in keep], label=label, **style(d["m"], d["a"]))
            if fit["growth"] == "1":
                t0, t1 = number(fit["t_start"]), number(fit["t_end"])
                inside = [k for k in keep if t0 <= k[0] <= t1]
                if inside:
                    # The fitted line through the window's samples: slope gamma, least-squares
                    # offset.
                    g = number(fit["gamma"])
                    c = sum(k[1] - g * k[0] for k in inside) / len(inside)
                    ax.plot([t0, t1], [c + g * t0, c + g * t1], color="black", linewidth=0.8)
        # The start is a perfect circle (ln A_m/R near -35) that the first t_R roughens: the axis
        # shows what follows, as the paper's does.
        later = [yi for d in runs.values() for ti, yi in zip(d["t"], d["b" + band])
                 if ti >= 1 and math.isfinite(yi)]
        if later:
            ax.set_ylim(min(later) - 0.5, max(later) + 0.5)
        ax.set_xlabel(r"$t/t_R$")
        ax.set_ylabel(ylabel)
        ax.set_title(f"({letter})")
        ax.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    save(fig, f"{out}/fig4.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
