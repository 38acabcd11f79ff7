#!/usr/bin/env python3
"""enstrophyNearWall.py CASE...: where the enstrophy power P_omega of a 2D sloshing run comes from.

Recomputes, from each written state <case>/<time>/particles.h5 (t > 0), the energy object's
P_omega = -sum_i rho0 (nu + nu_T,i) |<curl u>_i|^2 V_i (libsph/functionObjects/energyPowers.cpp):
the renormalised velocity gradient over all neighbours, wall particles with their no-slip ghost
velocity -sum_f u_f W / sum_f W (libsph/boundary/wallFill.cpp), nu_T,i as written. It splits the
sum between the fluid particles with a wall particle inside their support ("near wall") and the
others, and gives the laminar part (nu alone) of each. The written states sample P_omega; the
integral is estimated as the mean over the states times the last time, beside the energy log's
integrated Qomega and QV (postProcessing/energy/<t0>/energy.dat) for comparison.

    etc/python bench/sloshing/enstrophyNearWall.py CASE [CASE ...]

Needs numpy, scipy, h5py; rho0 and nu from constant/physicalProperties; 2D, hdx = 2."""
import pathlib
import re
import sys

import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "etc" / "plot"))
import sphCase  # noqa: E402

dE = 13.5897   # rho L H W (A Omega)^2 / 2 of tutorials/heaveSloshing2D (docs/results/heaveSloshing.md)


def properties(case):
    text = (case / "constant/physicalProperties").read_text()
    value = lambda key: float(re.search(rf"^\s*{key}\s+([0-9.eE+-]+)", text, re.M).group(1))
    return value("rho0"), value("nu")


def enstrophy_parts(path, rho0, nu):
    """(near wall, elsewhere, near wall laminar, elsewhere laminar) of P_omega [W] in one state."""
    d = sphCase.read_particles(str(path.parent))
    x, rho, m, u, fluid = d["position"], d["density"], d["mass"], d["velocity"], d["kind"] == 0
    nuT = d.get("eddyViscosity", np.zeros(len(x)))
    dx = float(d["dx"])
    if x.shape[1] != 2:
        raise SystemExit(f"{path}: the script is written for 2D states")
    V = m / rho
    I, J, rij, W, gf = sphCase.kernel_pairs(x, 2.0 * dx)       # grad_i W_ij = gf r_ij
    # no-slip ghost velocity of the wall particles
    wf = ~fluid[I] & fluid[J]
    sumW = np.zeros(len(x))
    sumUW = np.zeros((len(x), 2))
    np.add.at(sumW, I[wf], W[wf])
    np.add.at(sumUW, I[wf], W[wf][:, None] * u[J[wf]])
    uv = u.copy()
    uv[~fluid] = np.where(sumW[~fluid, None] > 0.0, -sumUW[~fluid] / np.maximum(sumW[~fluid, None], 1e-300), 0.0)
    gradWV = (V[J] * gf)[:, None] * rij
    M = np.zeros((len(x), 2, 2))
    S = np.zeros((len(x), 2, 2))
    np.add.at(M, I, -gradWV[:, :, None] * rij[:, None, :])
    np.add.at(S, I, (uv[J] - uv[I])[:, :, None] * gradWV[:, None, :])
    ok = (np.abs(np.linalg.det(M)) > 1e-10)[:, None, None]
    L = np.where(ok, np.linalg.inv(np.where(ok, M, np.eye(2))), np.eye(2))
    G = np.einsum("iab,icb->iac", S, L)                          # uSum L^T
    curl2 = (G[:, 1, 0] - G[:, 0, 1]) ** 2
    nearWall = np.zeros(len(x), bool)
    nearWall[I[fluid[I] & ~fluid[J]]] = True
    P = -rho0 * (nu + nuT) * curl2 * V
    Plam = -rho0 * nu * curl2 * V
    a, b = fluid & nearWall, fluid & ~nearWall
    return P[a].sum(), P[b].sum(), Plam[a].sum(), Plam[b].sum()


def main():
    for arg in sys.argv[1:]:
        case = pathlib.Path(arg)
        rho0, nu = properties(case)
        times = sorted((t.name for t in case.iterdir() if re.fullmatch(r"[0-9.]+", t.name) and float(t.name) > 0
                        and (t / "particles.h5").exists()), key=float)
        if not times:
            raise SystemExit(f"{case}: no written time with particles.h5")
        parts = np.array([enstrophy_parts(case / t / "particles.h5", rho0, nu) for t in times]).mean(axis=0) * float(times[-1])
        log = sorted(case.glob("postProcessing/energy/*/energy.dat"))[0]
        header = [l for l in log.read_text().splitlines() if l.startswith("# time")][0].split()[1:]
        last = np.loadtxt(log)[-1]
        col = {k: last[i] for i, k in enumerate(header)}
        total = parts[0] + parts[1]
        print(f"{case}: {len(times)} written states to t = {times[-1]}; /dE")
        print(f"  sampled Qomega {total / dE:+.4g}: near wall {parts[0] / dE:+.4g} ({100 * parts[0] / total:.1f} %), "
              f"elsewhere {parts[1] / dE:+.4g}; laminar part near wall {parts[2] / dE:+.3g}, elsewhere {parts[3] / dE:+.3g}")
        print(f"  energy log: Qomega {col['Qomega'] / dE:+.4g}, QV {col['QV'] / dE:+.4g}")


if __name__ == "__main__":
    main()
