#!/usr/bin/env python3
"""The size of the wall-shear model's force in the Koshizuka & Oka dam break, from snapshots.

    python3 ko_wall_shear_force.py RUN_DIR [--nu 1e-6]

For each snapshot of RUN_DIR (a run of cases/dambreak2d_koshizuka.toml, 2D, tank floor at z = 0 and
back wall at x = 0), an estimate that does not use Breach's pass: along the bed, in columns one dp
wide, the lowest fluid particle within 1.5 dp of the bed gives U = |u_x| and y = z (at least dp / 4),
and Spalding's law of the wall (kappa 0.41, B 5.2; solved by bisection here) gives tau_w = rho u_tau^2;
the bed's force per metre of depth is the sum of tau_w dp. The same along the back wall with
|u_z| and y = x. Printed beside it: the hydrostatic force that drives the collapse, rho g H^2 / 2
(H = 2 m), and the fluid's horizontal momentum. The point is the orders of magnitude.
Needs numpy, h5py and Python >= 3.11 (tomllib).
"""
import argparse
import glob
import math
import os
import sys
import tomllib

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from read_snapshot import load  # noqa: E402

KAPPA, B = 0.41, 5.2


def yplus(up):
    x = KAPPA * up
    return up + math.exp(-KAPPA * B) * (math.exp(x) - 1 - x - x * x / 2 - x ** 3 / 6)


def utau2(U, y, nu):
    re = U * y / nu
    if re <= 0:
        return 0.0
    lo, hi = 0.0, math.sqrt(re)  # u+ y+(u+) = Re_y; y+ >= u+, so the root is below sqrt(Re_y)
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mid * yplus(mid) < re else (lo, mid)
    up = 0.5 * (lo + hi)
    return (U / up) ** 2


def wall_force(along, across, u, dp, nu, rho=1000.0):
    f = 0.0
    for c in np.arange(dp / 2, along.max() + dp, dp):
        sel = (abs(along - c) < dp / 2) & (across < 1.5 * dp)
        if not sel.any():
            continue
        i = np.argmin(np.where(sel, across, np.inf))
        f += rho * utau2(abs(float(u[i])), max(float(across[i]), dp / 4), nu) * dp
    return f


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("run")
    ap.add_argument("--nu", type=float, default=1e-6, help="kinematic viscosity of the law, m^2/s")
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.run, "snapshots", "snap_*.h5")))
    if not files:
        sys.exit(f"ko_wall_shear_force.py: {a.run}: no snapshots")
    with open(os.path.join(a.run, "scene.toml"), "rb") as fh:  # the effective scene: its dp
        dp = float(tomllib.load(fh)["run"]["dp"])
    print("| t (s) | bed force (N/m) | back-wall force (N/m) | rho g H^2 / 2 (N/m) | horizontal momentum (N s/m) | front x (m) |")
    print("|---|---|---|---|---|---|")
    for f in files:
        s = load(f)
        m = s["code"] == 0
        x, z = s["position"][m, 0], s["position"][m, 2]
        u, w = s["velocity"][m, 0], s["velocity"][m, 2]
        if s["time"] == 0:
            continue
        fb = wall_force(x, z, u, dp, a.nu)
        fw = wall_force(z, x, w, dp, a.nu)
        mom = float((1000.0 * dp * dp * u).sum())
        print(f"| {s['time']:.2f} | {fb:.2f} | {fw:.2f} | {1000 * 9.81 * 2.0 ** 2 / 2:.0f} | {mom:.0f} | {x.max():.3f} |")


if __name__ == "__main__":
    main()
