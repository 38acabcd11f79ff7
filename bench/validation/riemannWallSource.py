#!/usr/bin/env python3
"""Where the Riemann density diffusion Theta^rho changes the fluid volume, in a written state.

Recomputes, from <case>/<time>/particles.h5 of a riemannSPH or rhodSPH hydrostatic run (van Leer
limiter, the sphFoam default), the term of libsph/terms/riemannFluxes.hpp:
    Theta^rho_i = (rho_i / Z) sum_j (p_R - p_L) |grad_i W_ij| V_j,   Z = rho0 c0,
with the MUSCL jump of libsph/terms/slopeLimiter.hpp, the renormalised density gradient of
libsph/operators/renormalisation.cpp (all neighbours), and a wall particle taking the fluid
particle's gradient. Among fluid particles the pair flux is antisymmetric, so only fluid-wall pairs
change the volume sum_i m_i / rho_i; the script prints that change, d/dt sum m_i / rho_i, split by
the wall particle's place: the floor, and the side walls in bands of height.

    etc/python bench/validation/riemannWallSource.py CASE [CASE ...] [--c0 31.3] [--rho0 1000]

Every written time except 0 is one sample; the table gives the mean over the samples and their
standard deviation. A negative number is a volume source (density taken out of the fluid).
Needs numpy, scipy, h5py (and etc/plot/sphCase.py). The side walls are the wall particles left of x = 0 or right of the
fluid's largest x (tutorials/hydrostatic2D: the tank is 0 <= x <= 2).
"""
import argparse
import os
import re

import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "etc", "plot"))
import sphCase  # noqa: E402


def van_leer(theta):
    return np.where(theta <= 0.0, 0.0, 2.0 * np.maximum(theta, 0.0) / (1.0 + np.abs(theta)))


def wall_pair_volume_rates(path, c0, rho0):
    """(wall x, wall y, d/dt of the fluid volume from each fluid-wall pair) of one state."""
    d = sphCase.read_particles(os.path.dirname(path))
    x, rho, m, p, fluid = d['position'], d['density'], d['mass'], d['pressure'], d['kind'] == 0
    dx = float(d['dx'])
    if x.shape[1] != 2:
        raise SystemExit(f"{path}: the script is written for 2D states")
    V = m / rho
    I, J, rij, _, gf = sphCase.kernel_pairs(x, 2.0 * dx)      # hdx = 2 in tutorials/hydrostatic2D
    gradWV = (V[J] * gf)[:, None] * rij
    M = np.zeros((len(x), 2, 2))
    S = np.zeros((len(x), 2))
    np.add.at(M, I, -gradWV[:, :, None] * rij[:, None, :])
    np.add.at(S, I, (rho[J] - rho[I])[:, None] * gradWV)
    G = np.zeros((len(x), 2))
    G[fluid] = np.linalg.solve(M[fluid], S[fluid][:, :, None])[:, :, 0]
    keep = fluid[I] & ~fluid[J]       # fluid i, wall j: the wall takes i's gradient
    I, J, rij, gf = I[keep], J[keep], rij[keep], gf[keep]
    d = p[J] - p[I]
    a = -c0 ** 2 * np.einsum('ij,ij->i', G[I], rij)           # grad p_i . r_ji
    with np.errstate(divide='ignore', invalid='ignore'):
        theta = np.where(d != 0.0, 2.0 * a / d - 1.0, 0.0)
    jump = np.where(d != 0.0, d * np.maximum(0.0, 1.0 - van_leer(theta)), 0.0)
    drho = rho[I] / (rho0 * c0) * jump * np.abs(gf) * np.linalg.norm(rij, axis=1) * V[J]
    dvol = -m[I] / rho[I] ** 2 * drho
    return x[J, 0], x[J, 1], dvol, x[fluid, 0].max()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('cases', nargs='+')
    ap.add_argument('--c0', type=float, default=31.3)
    ap.add_argument('--rho0', type=float, default=1000.0)
    args = ap.parse_args()
    edges = np.round(np.arange(-0.2, 1.21, 0.1), 10)
    for case in args.cases:
        times = sorted((t for t in os.listdir(case) if re.fullmatch(r'[0-9.e+-]+', t) and float(t) > 0
                        and os.path.isfile(os.path.join(case, t, 'particles.h5'))), key=float)
        if not times:
            raise SystemExit(f"{case}: no written time with particles.h5")
        rows = {}
        for t in times:
            wx, wy, dvol, xmax = wall_pair_volume_rates(os.path.join(case, t, 'particles.h5'), args.c0, args.rho0)
            side = (wx < 0.0) | (wx > xmax)
            rows.setdefault('floor', []).append(dvol[~side].sum())
            for lo, hi in zip(edges[:-1], edges[1:]):
                s = side & (wy >= lo) & (wy < hi)
                rows.setdefault(f'side walls, y in [{lo:.1f}, {hi:.1f})', []).append(dvol[s].sum())
            rows.setdefault('all fluid-wall pairs', []).append(dvol.sum())
        print(f"{case}: {len(times)} written states; d/dt sum m/rho from Theta^rho [m^2/s], mean (sd)")
        for k, v in rows.items():
            if any(v):
                print(f"  {k:34s} {np.mean(v):+.2e} ({np.std(v):.1e})")


if __name__ == '__main__':
    main()
