#!/usr/bin/env python3
"""Enstrophy dissipation of the five models with no-slip and free-slip walls (the source's Fig. 3
for each wall rule): Qomega/dE against t/T, solid, and its part away from the walls
(Qomega - Qomega_wall)/dE, dashed, one panel per wall rule, from each run's energy log.

    etc/python bench/sloshing/plotWallRule.py N NOSLIP_WORK FREESLIP_WORK OUT.png

NOSLIP_WORK, FREESLIP_WORK: bench/sloshing/runModels.sh work folders with the runs
heaveSloshing2D-<model>-N<N> (energy logs of commit d6892aa or later, with Qomega_wall)."""
import pathlib
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

MODELS = ("standardSPH", "deltaSPH", "riemannSPH", "rhodSPH", "deltaStarSPH")
DE = 1000 * 0.1 * 0.05 * (0.057 * 2 * np.pi * 6.51) ** 2 / 2   # rho L H W (A Omega)^2 / 2, W = 1 m
T = 1 / 6.51


def columns(log):
    """The energy log as a dict of columns."""
    names = [line.split()[2:] for line in open(log) if line.startswith("# time")][0]
    data = np.loadtxt(log)
    return dict(zip(["time"] + names, data.T))


def main(n, noSlip, freeSlip, out):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, (title, work) in zip(axes, (("noSlip walls", noSlip), ("freeSlip walls", freeSlip))):
        for k, model in enumerate(MODELS):
            log = pathlib.Path(work) / f"heaveSloshing2D-{model}-N{n}" / "tutorials" / f"heaveSloshing2D-{model}" / \
                "postProcessing" / "energy" / "0" / "energy.dat"
            if not log.exists():
                continue
            c = columns(log)
            colour = f"C{k}"
            ax.plot(c["time"] / T, c["Qomega"] / DE, color=colour, label=f"{model} Qomega")
            ax.plot(c["time"] / T, (c["Qomega"] - c["Qomega_wall"]) / DE, color=colour, ls="--",
                    label=f"{model} away from walls")
        ax.set_title(f"{title}, N = {n}")
        ax.set_xlabel("t / T")
        ax.set_yscale("symlog", linthresh=1e-3)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("Qomega / dE")
    axes[1].legend(fontsize=7, loc="lower left")
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"Wrote {out}")


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
