"""Sec. III C mode by mode, from DIR/per_mode.csv, DIR/tension.csv and DIR/sets.csv (`boidloop paper
theory`): (a) the phase velocity of each growing mode along the flow against Eq. (24)'s curve
(beta_swim = 0, T of Eq. A7) and v0; (b) the swim pressure's in-phase part beta_m and (c) its
lagging part delta_m of the growing modes; (d) the measured growth rate against the discrete
loop's solver and Eq. (30) with the measured T, beta_m and delta_m; (e) the measured tension of
every run against Eq. (A7). Means over the seeds, bars one standard deviation; writes
DIR/theory.png.

    /usr/bin/python3 scripts/paper/plot_theory.py DIR
"""

import math
import statistics
import sys

from paper_plot import number, plt, read_table, save, set_label, style


def by_set(rows):
    sets = {}
    for r in rows:
        sets.setdefault(r["set"], []).append(r)
    return sets


def mean_sd(values):
    v = [x for x in values if math.isfinite(x)]
    if not v:
        return math.nan, math.nan
    return statistics.fmean(v), (statistics.stdev(v) if len(v) > 1 else 0.0)


def per_m(rows, column, growing_only=True):
    """m -> (mean, sd) of `column` over the seeds (growing modes only)."""
    out = {}
    for r in rows:
        if growing_only and r["growth"] != "1":
            continue
        out.setdefault(int(r["m"]), []).append(number(r[column]))
    return {m: mean_sd(v) for m, v in sorted(out.items())}


def main(out):
    modes = by_set(read_table(f"{out}/per_mode.csv"))
    tensions = read_table(f"{out}/tension.csv")
    fig, axes = plt.subplots(2, 3, figsize=(15, 8.4))
    (a, b, c), (d, e, f) = axes
    for s, rows in modes.items():
        mr, ab = number(rows[0]["mass_ratio"]), number(rows[0]["alpha_bend"])
        st = style(mr, ab)
        label = set_label(mr, ab)
        v = per_m(rows, "along_flow")
        a.errorbar(list(v), [x[0] for x in v.values()], yerr=[x[1] for x in v.values()],
                   fmt="o", ms=3, color=st["color"], label=label)
        eq24 = per_m(rows, "phase_velocity_eq24_A7", growing_only=False)
        a.plot(list(eq24), [x[0] for x in eq24.values()], color=st["color"],
               linestyle=st["linestyle"], linewidth=st["linewidth"])
        for ax, column in ((b, "beta"), (c, "delta")):
            v = per_m(rows, column)
            ax.errorbar(list(v), [x[0] for x in v.values()], yerr=[x[1] for x in v.values()],
                        fmt="o-", ms=3, color=st["color"], label=label, linewidth=0.8)
        g = per_m(rows, "gamma")
        d.errorbar(list(g), [x[0] for x in g.values()], yerr=[x[1] for x in g.values()],
                   fmt="o", ms=3, color=st["color"], label=label + " measured")
        for column, ls in (("solver_gamma", "-"), ("gamma_eq30", ":")):
            v = per_m(rows, column)
            d.plot(list(v), [x[0] for x in v.values()], color=st["color"], linestyle=ls,
                   linewidth=1.0)
    a.axhline(1.0, color="grey", linewidth=0.8)
    a.set_ylabel(r"phase velocity along the flow / $v_0$")
    a.set_title("(a) lines: Eq. (24), $\\beta$ = 0, T of (A7)")
    b.set_ylabel(r"$\beta_m$ = Re $H_m$ / (T $k^2$)")
    c.axhline(0.1, color="grey", linewidth=0.8)
    c.set_ylabel(r"$\delta_m$ = $-$sgn($\omega$) Im $H_m$ / (T $k^2$)  (grey: 0.1)")
    d.axhline(0.0, color="grey", linewidth=0.8)
    d.set_ylabel(r"$\gamma_m t_R$")
    d.set_title("(d) points: measured; solid: solver; dotted: Eq. (30)")
    for ax, letter in zip((b, c), "bc"):
        ax.set_title(f"({letter})")
    for ax in (a, b, c, d):
        ax.set_xlabel("m")
    a.legend(fontsize=7)
    sets = {}
    for r in tensions:
        sets.setdefault((number(r["mass_ratio"]), number(r["alpha_bend"])), []).append(
            (number(r["tension"]), number(r["tension_A7"])))
    for i, ((mr, ab), vals) in enumerate(sets.items()):
        st = style(mr, ab)
        e.plot([i] * len(vals), [x[0] for x in vals], "o", ms=4, color=st["color"])
        e.plot([i - 0.3, i + 0.3], [vals[0][1]] * 2, color="black", linewidth=1.0)
    e.set_xticks(range(len(sets)))
    e.set_xticklabels([set_label(mr, ab) for mr, ab in sets], rotation=20, fontsize=7)
    e.set_ylabel("spring tension (points: each seed; line: Eq. A7)")
    e.set_title("(e)")
    f.axis("off")
    fig.tight_layout()
    save(fig, f"{out}/theory.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
