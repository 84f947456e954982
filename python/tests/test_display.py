"""Notebook display: _repr_png_ and _repr_html_ of a Simulation and of a Run."""

import base64
import re

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

import boidloop  # noqa: E402

PNG = b"\x89PNG\r\n\x1a\n"


def png_size(data):
    assert data[:8] == PNG
    return int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")


def test_a_simulation_shows_a_small_snapshot():
    sim = boidloop.Simulation(boidloop.Params(n_boids=100, n_nodes=80), seed=4)
    data = sim._repr_png_()
    assert png_size(data) == (240, 240)
    assert 2000 < len(data) < 100_000
    html = sim._repr_html_()
    assert "n_boids, n_nodes" in html and "100, 80" in html
    (img,) = re.findall(r'src="data:image/png;base64,([^"]+)"', html)
    assert png_size(base64.b64decode(img)) == (240, 240)
    assert plt.get_fignums() == []  # drawn off pyplot: no figure left open


def test_a_run_shows_its_state_its_band_sums_and_its_labels(cli_run):
    run = boidloop.load_run(cli_run)
    assert png_size(run._repr_png_()) == (528, 240)
    html = run._repr_html_()
    c = run.summary["analysis"]["classification"]
    assert f"{c['flock']}, {c['boundary']}" in html
    assert "completed" in html and "<img" in html
    assert plt.get_fignums() == []


def test_html_escapes_what_it_shows(tmp_path):
    (tmp_path / "summary.json").write_text('{"status": "<b>x</b>"}')
    (tmp_path / "final_state.csv").write_text(
        "kind,x,y,vx,vy\nboid,0,0,1,0\n" + "".join(
            f"node,{x},{y},0,0\n" for x, y in ((1, 0), (0, 1), (-1, 0), (0, -1), (0.7, -0.7))))
    (tmp_path / "timeseries.csv").write_text("step,t,band_3_7,band_10_20\n0,0,0.1,0.1\n"
                                             "10,0.05,0.2,0.1\n")
    html = boidloop.load_run(tmp_path)._repr_html_()
    assert "<b>x</b>" not in html and "&lt;b&gt;x&lt;/b&gt;" in html
