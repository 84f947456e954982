"""The numbers of docs/reproduction.md from the tables that `boidloop paper all` writes: Fig. 1's
labels and corrugation indices per series, Fig. 2's states per grid row, Fig. 3's crossings and
Fig. 4's growth rates, as Markdown.

    /usr/bin/python3 scripts/paper/summarize.py DIR
"""

import os
import sys

from paper_plot import number, read_table

SHORT = {"gas": "G", "circulating": "C", "bullet": "B", "unclassified": "?"}


def fig1(out):
    rows = read_table(f"{out}/fig1/fig1.csv")
    print("### Fig. 1\n")
    print("| series | value | flock | boundary | dominant m | corrugation k (contrast) |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['series']} | {number(r['value']):.4g} | {r['flock']} | {r['boundary']} | "
              f"{r['dominant_m']} | {r['corrugation_k']} ({number(r['c_curv']):.2f}) |")
    print()


def fig2(out):
    print("### Fig. 2 (G gas, C circulating, B bullet, ? unclassified)\n")
    for panel in ("fig2a", "fig2b", "fig2c"):
        rows = read_table(f"{out}/fig2/{panel}.csv")
        xs = sorted({number(r["x"]) for r in rows})
        ys = sorted({number(r["y"]) for r in rows})
        state = {(number(r["x"]), number(r["y"])): r["flock"] for r in rows}
        print(f"{panel}: {rows[0]['y_key']} (rows) by d_align (columns)\n")
        print("| | " + " | ".join(f"{x:.3g}" for x in xs) + " |")
        print("|---" * (len(xs) + 1) + "|")
        for y in ys:
            print(f"| {y:.3g} | " + " | ".join(SHORT.get(state[(x, y)], "?") for x in xs) + " |")
        print()


def fig3(out):
    rows = read_table(f"{out}/fig3/crossings.csv")
    print("### Fig. 3 crossings\n")
    print("| beta_swim | mass ratio | alpha_bend | k_crit R | lambda/R at v0 | lambda/R at 0.75 v0 |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['beta_swim']} | {r['mass_ratio']} | {r['alpha_bend']} | "
              f"{number(r['k_crit_R']):.1f} | {number(r['lambda_crit_over_R']):.3f} | "
              f"{number(r['lambda_075_over_R']):.3f} |")
    print()


def fig4(out):
    rows = read_table(f"{out}/fig4/growth.csv")
    print("### Fig. 4 growth\n")
    print("| mass ratio | alpha_bend | band | gamma t_R | +- | window t_R | delta_lag (Eq. 31) |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        if r["growth"] == "1":
            print(f"| {r['mass_ratio']} | {r['alpha_bend']} | {r['band']} | "
                  f"{number(r['gamma']):.3f} | {number(r['gamma_err']):.3f} | "
                  f"{number(r['t_start']):.1f}-{number(r['t_end']):.1f} | "
                  f"{number(r['delta_lag']):.3f} |")
        else:
            print(f"| {r['mass_ratio']} | {r['alpha_bend']} | {r['band']} | none | | | "
                  f"{r['reason']} |")
    print()


def main(out):
    for part in (fig1, fig2, fig3, fig4):
        part(out)


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        raise SystemExit(__doc__)
    main(sys.argv[1])
