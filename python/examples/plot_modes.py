#!/usr/bin/python3
"""Runs the default model (Table I, rotating start) and plots the boundary's Fourier amplitudes
A_m(t) / R for a few modes, as in Fig. 4 of the paper.

    PYTHONPATH=build/release/python /usr/bin/python3 python/examples/plot_modes.py --out modes.png
"""

import argparse
import sys

import matplotlib
import matplotlib.pyplot as plt

import boidloop


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="modes.png", help="the figure (PNG)")
    parser.add_argument("--t-max", type=float, default=boidloop.Params().t_max,
                        help="end time in t_R (default: the model's, %(default)s)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--modes", type=int, nargs="+", default=[2, 3, 5, 10, 15],
                        help="the m of each curve (at most 40)")
    args = parser.parse_args()

    sim = boidloop.Simulation(boidloop.Params(t_max=args.t_max), seed=args.seed)
    if sys.stdout.isatty():
        sim.run(progress=lambda done, total: print(f"\r{done}/{total} steps", end="", flush=True))
        print()
    else:
        sim.run()
    ts = sim.timeseries()  # A_m / R of every sample: ts["amplitude"][:, m]

    fig, ax = plt.subplots(figsize=(6, 4), constrained_layout=True)
    for m in args.modes:
        ax.semilogy(ts["t"], ts["amplitude"][:, m], label=f"m = {m}")
    # The loop starts as an exact circle (A_m ~ 1e-16 at t = 0); the growth is what matters.
    ax.set_ylim(bottom=1e-5)
    ax.set_xlabel("t / t_R")
    ax.set_ylabel("A_m / R")
    c = boidloop.classify(sim)
    ax.set_title(f"default model, seed {args.seed}: {c['flock']}, {c['boundary']}")
    ax.legend(fontsize="small")
    fig.savefig(args.out, dpi=120)
    print(f"{args.out}: {matplotlib.get_backend()}")


if __name__ == "__main__":
    main()
