# %% [markdown]
# # A run of boidloop in a notebook
#
# A percent-format notebook: each `# %%` starts a cell (Jupyter with jupytext, VS Code and
# Spyder open it as one), and `python3 notebook.py` runs it whole as a script, as the tests do.
# It reads a run directory written by `boidloop run` (`make run` writes `runs/default`), draws
# it in the paper's style, and goes on from its last frame in Python.
#
#     BOIDLOOP_RUN=runs/default BOIDLOOP_OUT=out PYTHONPATH=build/release/python \
#         MPLBACKEND=Agg /usr/bin/python3 python/examples/notebook.py
#
# Units: lengths in R, velocities in v0, times in t_R.

# %%
import os
import pathlib

import matplotlib.pyplot as plt

import boidloop
import boidloop.plot

RUN = os.environ.get("BOIDLOOP_RUN", "runs/default")
OUT = pathlib.Path(os.environ.get("BOIDLOOP_OUT", "."))
OUT.mkdir(parents=True, exist_ok=True)

try:
    from IPython.display import display
except ImportError:  # run as a script: keep what a notebook would show, as HTML files
    def display(obj):
        (OUT / f"{type(obj).__name__.lower()}.html").write_text(obj._repr_html_())

# %% [markdown]
# ## The run as its files hold it
# `load_run` reads `summary.json` at once; the tables and the trajectory when first used.

# %%
run = boidloop.load_run(RUN)
display(run)  # its last state beside its band sums, with its labels

analysis = run.summary["analysis"]
print("state:", analysis["classification"]["flock"], analysis["classification"]["boundary"])
for band in ("3_7", "10_20"):
    g = analysis[f"growth_{band}"]
    print(f"growth m = {band}:", f"{g['gamma_tR']:.3f} per t_R" if g["growth"] else g["reason"])

ts = run.timeseries  # timeseries.csv as a structured array, one field per column
print(len(ts), "samples to t =", ts["t"][-1], "t_R; polarization at the end:",
      ts["polarization"][-1])

# %% [markdown]
# ## Fig. 1 and Fig. 4 of the paper, for this run
# `run.frames` is the trajectory through gsd.hoomd: each frame is read when indexed.

# %%
fig, (left, right) = plt.subplots(1, 2, figsize=(9, 4), constrained_layout=True)
boidloop.plot.snapshot(left, run.frames[-1])
boidloop.plot.band_sums(right, run)
fig.savefig(OUT / "run.png", dpi=100)

# %% [markdown]
# ## Going on from the last frame in Python
# The trajectory holds exact doubles, so this continues the run bit for bit. The callback sees
# the simulation every 50 steps; the new frames go to their own GSD file.

# %%
sim = boidloop.Simulation.from_gsd(run.path("trajectory"), params=run.params)
polarization = []
sim.run(sim.time + 1.0, trajectory=OUT / "more.gsd", every=50,
        callback=lambda s: polarization.append(boidloop.observables(s)["polarization"]))
print(f"t = {sim.time:.2f} t_R, polarization every 50 steps:",
      " ".join(f"{p:.3f}" for p in polarization))
display(sim)

more = boidloop.Trajectory(str(OUT / "more.gsd"))
print(len(more), "new frames, the last at t =", more.time(-1), "t_R")
