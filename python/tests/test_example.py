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


NOTEBOOK = EXAMPLE.parent / "notebook.py"


def test_the_notebook_runs_as_a_script_on_a_cli_run(tmp_path, cli_run):
    out = tmp_path / "out"
    import boidloop
    # The boidloop under test, wherever the notebook's working directory is.
    env = dict(os.environ, MPLBACKEND="Agg", MPLCONFIGDIR=str(tmp_path / "mpl"),
               BOIDLOOP_RUN=str(cli_run), BOIDLOOP_OUT=str(out),
               PYTHONPATH=str(pathlib.Path(boidloop.__file__).parents[1]))
    done = subprocess.run([sys.executable, str(NOTEBOOK)], env=env, check=True, timeout=120,
                          capture_output=True, text=True, cwd=tmp_path)
    assert "state:" in done.stdout and "new frames" in done.stdout
    assert (out / "run.png").read_bytes()[:4] == b"\x89PNG"
    assert "<img" in (out / "run.html").read_text()
    assert "boidloop.Simulation" in (out / "simulation.html").read_text()
    # 1 t_R more from the reference run's last frame (step 200): frames at 200, 250, ..., 400.
    more = boidloop.Trajectory(str(out / "more.gsd"))
    assert [more[k].step for k in range(len(more))] == [200, 250, 300, 350, 400]
