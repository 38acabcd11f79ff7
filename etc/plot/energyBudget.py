"""Plots of energyBudget (utilities/energyBudget): run by the utility with etc/python.

energyBudget.py OUT.png [--period T] energyBudget.dat
    the normalised budget of one case: EK, EP, WNF, QV, Qomega, QN, QNresidual, Qtotal over dE
energyBudget.py OUT.png --compare A.dat labelA B.dat labelB ...
    Qomega/dE and Qtotal/dE of several cases in one figure
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from sphCase import read_dat  # noqa: E402


def single(out, path, period):
    d = read_dat(path)
    t = d["time"] / period if period else d["time"]
    fig, ax = plt.subplots(figsize=(8, 5))
    for name, style in (("EK/dE", "-"), ("EP/dE", "-"), ("WNF/dE", "-"), ("QV/dE", "--"), ("Qomega/dE", "--"),
                        ("QN/dE", ":"), ("QNresidual/dE", "-."), ("Qtotal/dE", "-")):
        ax.plot(t, d[name], style, label=name)
    ax.set_xlabel("t / T" if period else "t [s]")
    ax.set_ylabel("energy / dE")
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=2, fontsize=8)
    ax.set_title("energy budget (dissipations negative)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def compare(out, pairs):
    fig, ax = plt.subplots(figsize=(8, 5))
    for k, (path, label) in enumerate(pairs):
        d = read_dat(path)
        colour = "C%d" % k
        ax.plot(d["time"], d["Qomega/dE"], "--", color=colour, label=label + " Qomega/dE")
        ax.plot(d["time"], d["Qtotal/dE"], "-", color=colour, label=label + " Qtotal/dE")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("dissipated energy / dE")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main(argv):
    out, rest = argv[0], argv[1:]
    if rest and rest[0] == "--compare":
        items = rest[1:]
        if not items or len(items) % 2:
            sys.exit("energyBudget.py: --compare needs pairs of file and label")
        compare(out, list(zip(items[0::2], items[1::2])))
        return
    period = None
    if rest and rest[0] == "--period":
        period = float(rest[1])
        rest = rest[2:]
    single(out, rest[0], period)


if __name__ == "__main__":
    main(sys.argv[1:])
