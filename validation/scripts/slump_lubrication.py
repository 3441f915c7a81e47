#!/usr/bin/env python3
"""The viscous slump of cases/slump2d_viscous.toml in the thin-film (lubrication) model,
started from the released rectangle itself instead of Huppert's similarity solution.

    h_t = (g / (3 nu)) d/dx (h^3 dh/dx),  h(x, 0) = H0 for x < L0, 0 beyond; no flux at x = 0.

Huppert (1982) x_N = 1.411 (g A^3 t / (3 nu))^(1/5) is this equation's similarity solution, which
a released column only approaches as t grows. The difference between the two at 1 s and 2 s is
the part of an SPH front's error against Huppert that the finite initial column explains (the
model still omits inertia and the non-thin early collapse). Finite volumes, explicit, on
dx = 4, 2, 1 mm; the front is the last cell with h > 1e-6 m (its outer face).

    python3 validation/scripts/slump_lubrication.py        # about 2 minutes on one core
"""
import argparse

import numpy as np


def front(dx, times, g=9.81, nu=0.01543, L0=0.30, H0=0.152, L=1.5):
    n = int(round(L / dx))
    x = (np.arange(n) + 0.5) * dx
    h = np.where(x < L0, H0, 0.0)
    k = g / (3 * nu)
    t, out, todo = 0.0, {}, sorted(times)
    while todo:
        dt = min(0.2 * dx * dx / (k * h.max() ** 3), todo[0] - t)  # explicit limit, margin 2.5
        q = -k * 0.5 * (h[1:] ** 3 + h[:-1] ** 3) * (h[1:] - h[:-1]) / dx  # flux at inner faces
        dh = np.zeros_like(h)
        dh[:-1] -= q
        dh[1:] += q
        h += dt / dx * dh
        t += dt
        if abs(t - todo[0]) < 1e-12:
            out[todo.pop(0)] = x[np.nonzero(h > 1e-6)[0][-1]] + 0.5 * dx
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dx", type=float, nargs="*", default=[0.004, 0.002, 0.001])
    ap.add_argument("--times", type=float, nargs="*", default=[1.0, 2.0], help="s (default 1 2)")
    a = ap.parse_args()
    g, nu, A = 9.81, 0.01543, 0.30 * 0.152
    times = sorted(a.times)
    hup = {t: 1.411 * (g * A**3 * t / (3 * nu)) ** 0.2 for t in times}
    print("| dx (mm) | " + " | ".join(f"front at {t:g} s (m) | vs Huppert" for t in times) + " |")
    print("|---|" + "---|---|" * len(times))
    for dx in a.dx:
        f = front(dx, times)
        print(f"| {dx * 1e3:g} | " + " | ".join(f"{f[t]:.4f} | {100 * (f[t] / hup[t] - 1):+.2f} %" for t in times) + " |")
    print("Huppert: " + ", ".join(f"{hup[t]:.4f} m at {t:g} s" for t in times))


if __name__ == "__main__":
    main()
