"""Fig. 3: the phase velocity omega/(k v0) of Eq. (24) against lambda/R, (a) beta_swim = 0 and
(b) beta_swim = 0.8, from DIR/phase_velocity.csv; writes DIR/fig3.png.

    /usr/bin/python3 scripts/paper/plot_fig3.py DIR
"""

import sys

from paper_plot import number, plt, read_table, save, set_label, style


def main(out):
    rows = read_table(f"{out}/phase_velocity.csv")
    curves = {}
    for r in rows:
        key = (number(r["beta_swim"]), number(r["mass_ratio"]), number(r["alpha_bend"]))
        curves.setdefault(key, ([], []))
        curves[key][0].append(number(r["lambda_over_R"]))
        curves[key][1].append(number(r["phase_velocity"]))
    betas = sorted({k[0] for k in curves})
    fig, axes = plt.subplots(1, len(betas), figsize=(5.2 * len(betas), 4.2), sharey=True)
    axes = axes if len(betas) > 1 else [axes]
    for ax, beta, letter in zip(axes, betas, "abcd"):
        for (b, m, a), (lam, vel) in curves.items():
            if b == beta:
                ax.plot(lam, vel, label=set_label(m, a), **style(m, a))
        for v in (1.0, 0.75):
            ax.axhline(v, color="grey", linewidth=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$\lambda/R$")
        ax.set_title(f"({letter}) $\\beta_{{swim}}$ = {beta:g}")
        ax.grid(True, which="both", alpha=0.2)
    axes[0].set_ylabel(r"$\omega/(k v_0)$, Eq. (24)")
    axes[-1].legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save(fig, f"{out}/fig3.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    main(sys.argv[1])
