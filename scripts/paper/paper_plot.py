"""What the plotting scripts of `boidloop paper` share: reading its CSV tables, the line styles of
the paper's Figs. 3 and 4, and writing a PNG atomically (a temporary name, then a rename)."""

import csv
import os

import matplotlib

matplotlib.use("Agg")  # no display: the figures are files
import matplotlib.pyplot as plt  # noqa: E402


def read_table(path):
    """The rows of a CSV table as dicts of strings; exits with a message naming a missing file."""
    if not os.path.isfile(path):
        raise SystemExit(f"{path}: missing (run `boidloop paper` to write it)")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    """A cell as a float ("nan", "inf" and "-inf" included)."""
    return float(text)


# The line of each (mass ratio, alpha_bend) set in Figs. 3 and 4, as the paper's caption gives
# them: orange solid, red dot-dashed and maroon solid of increasing thickness for mass ratio 3,
# 10 and 25 at alpha_bend = 1e-3; thin cyan and thick blue dotted for alpha_bend = 1e-2 and 1e-4
# at mass ratio 10.
STYLES = {
    (3.0, 1e-3): dict(color="orange", linestyle="-", linewidth=1.0),
    (10.0, 1e-3): dict(color="red", linestyle="-.", linewidth=1.8),
    (25.0, 1e-3): dict(color="maroon", linestyle="-", linewidth=2.6),
    (10.0, 1e-2): dict(color="c", linestyle=":", linewidth=1.2),
    (10.0, 1e-4): dict(color="blue", linestyle=":", linewidth=2.6),
}


def style(mass_ratio, alpha_bend):
    """The line style of a set; grey for any other."""
    for (m, a), s in STYLES.items():
        if abs(m - mass_ratio) < 1e-9 * m and abs(a - alpha_bend) < 1e-9 * a:
            return s
    return dict(color="grey", linestyle="-", linewidth=1.0)


def set_label(mass_ratio, alpha_bend):
    return f"$M_n/M_b$ = {mass_ratio:g}, $\\alpha_{{bend}}$ = {alpha_bend:.0e}"


def save(fig, path, dpi=110):
    """Writes `fig` to `path` through path.tmp and a rename, so no half-written PNG is left."""
    tmp = path + ".tmp"
    try:
        fig.savefig(tmp, dpi=dpi, format="png")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    plt.close(fig)
