"""python/examples/plot_modes.py runs and writes its figure."""

import os
import pathlib
import subprocess
import sys

EXAMPLE = pathlib.Path(__file__).resolve().parents[1] / "examples" / "plot_modes.py"


def test_plot_modes_writes_a_png(tmp_path):
    out = tmp_path / "modes.png"
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"))
    subprocess.run([sys.executable, str(EXAMPLE), "--out", str(out), "--t-max", "5"], env=env,
                   check=True, timeout=120)
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    # IHDR: 6 x 4 inches at 120 dpi.
    assert (int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")) == (720, 480)
    assert len(data) > 10000  # axes, labels and five curves, not an empty canvas
