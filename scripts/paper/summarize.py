"""The numbers of docs/reproduction.md from the tables that `boidloop paper all` writes: Fig. 1's
labels and corrugation indices per series, Fig. 2's label fractions per grid row and its transitions,
Fig. 3's crossings, Fig. 4's growth rates, the scalings' fits and the noise study, as Markdown.

    /usr/bin/python3 scripts/paper/summarize.py DIR
"""

import os
import sys

from paper_plot import number, read_table

SHORT = {"gas": "G", "circulating": "C", "bullet": "B", "sloshing": "S", "unclassified": "?"}


def fig1(out):
    rows = read_table(f"{out}/fig1/fig1.csv")
    print("### Fig. 1\n")
    print("| series | value | flock | boundary | dominant m | corrugation k (contrast) |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['series']} | {number(r['value']):.4g} | {r['flock']} | {r['boundary']} | "
              f"{r['dominant_m']} | {r['corrugation_k']} ({number(r['c_curv']):.2f}) |")
    print()


LABELS = ["gas", "circulating", "bullet", "sloshing", "unclassified"]


def fractions(r):
    """A point's label fractions, e.g. "C 0.75, B 0.25" (labels with no run left out)."""
    parts = []
    for label in LABELS:
        f = number(r[f"frac_{label}"]) if r[f"frac_{label}"] not in ("", "nan") else 0.0
        if f > 0:
            parts.append(f"{SHORT[label]} {f:.2g}")
    return ", ".join(parts)


def counts(r):
    """A point's runs by label, e.g. "C3 B1" (labels with no run left out)."""
    n = int(r["runs"])
    parts = []
    for label in LABELS:
        cell = r[f"frac_{label}"]
        k = round(number(cell) * n) if cell not in ("", "nan") else 0
        if k > 0:
            parts.append(f"{SHORT[label]}{k}")
    return " ".join(parts)


def points_by_row(rows, y_name):
    """Every point of a diagram, grid and refined, row by row along d_align: "0.0144 G2 C2 r *"
    (r: added by refinement, *: bistable)."""
    print(f"| {y_name} | d_align: states |")
    print("|---|---|")
    for y in sorted({number(r["y"]) for r in rows}):
        row = sorted((r for r in rows if number(r["y"]) == y), key=lambda r: number(r["x"]))
        cells = [f"{number(r['x']):.3g} {counts(r)}" + (" r" if r["refined"] == "1" else "")
                 + (" *" if r["bistable"] == "1" else "") for r in row]
        print(f"| {y:.3g} | " + " · ".join(cells) + " |")
    print()


def fig2(out):
    print("### Fig. 2 (G gas, C circulating, B bullet, S sloshing, ? unclassified; "
          "fractions of each point's runs, * bistable)\n")
    for panel in ("fig2a", "fig2b", "fig2c"):
        rows = read_table(f"{out}/fig2/{panel}.csv")
        grid = [r for r in rows if r["refined"] == "0"]
        xs = sorted({number(r["x"]) for r in grid})
        ys = sorted({number(r["y"]) for r in grid})
        cell = {(number(r["x"]), number(r["y"])): r for r in grid}
        runs = sorted({r["runs"] for r in rows})
        print(f"{panel}: {rows[0]['y_key']} (rows) by d_align (columns), "
              f"{'/'.join(runs)} runs a point, {len(rows) - len(grid)} points added by "
              "refinement\n")
        print("| | " + " | ".join(f"{x:.3g}" for x in xs) + " |")
        print("|---" * (len(xs) + 1) + "|")
        for y in ys:
            cells = []
            for x in xs:
                r = cell[(x, y)]
                cells.append(fractions(r) + (" *" if r["bistable"] == "1" else ""))
            print(f"| {y:.3g} | " + " | ".join(cells) + " |")
        print()
        points_by_row(rows, rows[0]["y_key"])
        moves = read_table(f"{out}/fig2/{panel}_transitions.csv")
        print(f"{panel} transitions along d_align (majority labels either side)\n")
        print(f"| {rows[0]['y_key']} | below | above | d_align from | to | factor |")
        print("|---|---|---|---|---|---|")
        for m in moves:
            print(f"| {number(m['y']):.3g} | {m['below']} | {m['above']} | "
                  f"{number(m['x_lo']):.4g} | {number(m['x_hi']):.4g} | "
                  f"{number(m['factor']):.3g} |")
        print()
        odd = [r for r in rows if r["bistable"] == "1"]
        if odd:
            print("bistable points: " + "; ".join(
                f"d_align {number(r['x']):.3g}, {r['y_key']} {number(r['y']):.3g} "
                f"({fractions(r)})" for r in odd) + "\n")


def scaling(out):
    if not os.path.isfile(f"{out}/scaling/fits.csv"):
        return
    print("### Scalings of the transitions\n")
    print("| transition | against | value | d_align from | to |")
    print("|---|---|---|---|---|")
    for r in read_table(f"{out}/scaling/transitions.csv"):
        print(f"| {r['kind']} | {r['key']} | {number(r['value']):.4g} | "
              f"{number(r['d_align_lo']):.4g} | {number(r['d_align_hi']):.4g} |")
    print()
    print("| transition | against | points | exponent | 95 % interval | paper | contains it |")
    print("|---|---|---|---|---|---|---|")
    for r in read_table(f"{out}/scaling/fits.csv"):
        if r["exponent"] == "nan":
            print(f"| {r['kind']} | {r['key']} | {r['n']} | no fit: {r['reason']} | | | |")
            continue
        paper = "" if r["paper_exponent"] == "nan" else r["paper_exponent"]
        print(f"| {r['kind']} | {r['key']} | {r['n']} | {number(r['exponent']):.3f} ± "
              f"{number(r['exponent_err']):.3f} | [{number(r['exponent_lo']):.3f}, "
              f"{number(r['exponent_hi']):.3f}] | {paper} | {r['contains_paper']} |")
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


def noise(out):
    """The noise study (docs/studies/noise.md), when DIR/noise/ holds it."""
    if not os.path.isfile(f"{out}/noise/lines.csv"):
        return
    print("### Noise (`boidloop paper noise`)\n")
    for name in ("noise", "noise_sparse"):
        rows = read_table(f"{out}/noise/{name}.csv")
        print(f"{name}: {rows[0]['y_key']} (rows) by d_align\n")
        points_by_row(rows, "D_r t_R")
    print("| preset | D_r t_R | D_r t_R / density | line | d_align from | to |")
    print("|---|---|---|---|---|---|")
    for r in read_table(f"{out}/noise/lines.csv"):
        print(f"| {r['preset']} | {number(r['noise_rot']):.3g} | "
              f"{number(r['noise_per_density']):.3g} | {r['line']} | "
              f"{number(r['d_align_lo']):.2g} | {number(r['d_align_hi']):.2g} |")
    print()


def main(out):
    for part in (fig1, fig2, fig3, fig4, scaling, noise):
        part(out)


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        raise SystemExit(__doc__)
    main(sys.argv[1])
