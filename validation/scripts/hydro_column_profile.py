#!/usr/bin/env python3
"""Pressure error and density by layer in the central columns of a hydrostatic tank run.

    python3 validation/scripts/hydro_column_profile.py RUN_DIR DP HALF_WIDTH [H]

RUN_DIR: a `breach run` directory with snapshots; DP: particle spacing (m); HALF_WIDTH: half
the fluid footprint (m), the tank's centre being at (HALF_WIDTH, HALF_WIDTH); H: still-water
height (m, default 0.2, cases/hydrostatic3d.toml). For the first and last snapshot it prints,
per layer k = round(z / DP - 1/2) of the fluid particles within 0.2 HALF_WIDTH of the centre
in x and y, the mean height, the error (p - rho0 g (H - z)) / (rho0 g H) and the mean density.
rho0 = 1000 kg/m^3, g = 9.81 m/s^2 (the scene's defaults).
"""
import glob
import sys

import h5py
import numpy as np


def main():
    run, dp, half = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    H = float(sys.argv[4]) if len(sys.argv) > 4 else 0.2
    g, rho0 = 9.81, 1000.0
    files = sorted(glob.glob(run + "/snapshots/*.h5"))
    for f in (files[0], files[-1]):
        with h5py.File(f) as h:
            fluid = h["code"][:] == 0
            x, p, rho = h["position"][:][fluid], h["pressure"][:][fluid], h["density"][:][fluid]
            t = h.attrs["time"]
        centre = (np.abs(x[:, 0] - half) < 0.2 * half) & (np.abs(x[:, 1] - half) < 0.2 * half)
        x, p, rho = x[centre], p[centre], rho[centre]
        k = np.round(x[:, 2] / dp - 0.5).astype(int)
        n = k.max() + 1
        print(f"{f.split('/')[-1]}  t = {t:.4f} s  highest fluid z = {x[:, 2].max():.5f} m")
        for layer in sorted({0, 1, 2, n // 4, n // 2, 3 * n // 4, n - 2, n - 1}):
            m = k == layer
            z = x[m, 2].mean()
            err = (p[m].mean() - rho0 * g * (H - z)) / (rho0 * g * H)
            print(f"  layer {layer:3d}  z = {z:.5f} m  error {100 * err:+.3f} %  rho {rho[m].mean():.4f} kg/m^3")


if __name__ == "__main__":
    main()
