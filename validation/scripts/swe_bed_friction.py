#!/usr/bin/env python3
"""How much could a turbulent bed friction slow a laboratory dam-break front? A shallow-water estimate.

    python3 swe_bed_friction.py [--out FILE.md]

Issue 2's measured Koshizuka & Oka front lags every inviscid computation of the same dam break
(K&O's own MPS, Breach's SPH) by 9-18 % after its first point (at the first, T = 0.41, it is ahead). An SPH run does not resolve a turbulent bed boundary
layer, so one question is whether the laboratory bed's friction could make that lag. This script
answers it in the simplest model that has both: the 1D shallow-water equations (dry bed, a wall
at x = 0, the column 2L high and L wide), HLL fluxes on a uniform grid, with and without a bed
shear stress tau_b = rho (f / 8) u |u|, where f is the Darcy factor of a smooth wide channel
(hydraulic radius h): the larger of the laminar 96 / Re and Blasius' 0.316 Re^-1/4, Re = 4 |u| h
/ nu, water's nu = 1e-6 m^2/s. No parameter is fitted. The friction is applied implicitly.

It prints, for each column width L and front threshold (the depth that counts as the front, a
fraction of L), the friction's change of the front Z = x/L at T = t sqrt(2g/L), relative and
absolute, beside the lag of the two measured digitisations behind K&O's MPS computation at the
same T (all from validation/data/). The channel is 6 L long with an open end, so that no front
reaches it (Ritter's tip is at Z = 1 + 2 T). Caveats: shallow water is hydrostatic and its front
runs far ahead of the real collapse (Z = 3.9 at T = 1.43 against the MPS front's 2.0), so the
relative and the absolute change give different shares of the lag; a steady-flow friction factor
is applied to an unsteady, thinning tip, whose Re is near the laminar-Blasius crossing (Re ~ 2000);
the time step keeps |u| + c below 0.4 dx/dt, so the dry front's u + 2c is at most 0.8; and the
first-order scheme has not converged in the grid (the second table).
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ko_context_report as kc  # noqa: E402

G = 9.81


def front(L, nu, friction, thr, per_L=1000, T_end=1.7, T_out=None):
    """The front Z(T) of the shallow-water dam break at the times T_out, per_L cells per L."""
    nx = 6 * per_L
    dx = 6.0 * L / nx
    x = (np.arange(nx) + 0.5) * dx
    h = np.where(x < L, 2.0 * L, 0.0)
    hu = np.zeros(nx)
    eps = 1e-6 * L
    t, t_end, out, k = 0.0, T_end / np.sqrt(2 * G / L), [], 0
    T_out = np.asarray(T_out)

    def vel(hh, qq):
        return np.where(hh > eps, qq / np.maximum(hh, eps), 0.0)

    while t < t_end and k < len(T_out):
        u = vel(h, hu)
        dt = 0.4 * dx / np.max(np.abs(u) + np.sqrt(G * h) + 1e-12)
        hl, ql = np.concatenate(([h[0]], h)), np.concatenate(([-hu[0]], hu))  # reflective wall at 0
        hr, qr = np.concatenate((h, [h[-1]])), np.concatenate((hu, [hu[-1]]))
        ul, ur = vel(hl, ql), vel(hr, qr)
        cl, cr = np.sqrt(G * hl), np.sqrt(G * hr)
        sl = np.where(hl > eps, np.minimum(ul - cl, np.where(hr > eps, ur - cr, ul - cl)), ur - 2 * cr)
        sr = np.where(hr > eps, np.maximum(ur + cr, np.where(hl > eps, ul + cl, ur + cr)), ul + 2 * cl)
        sl, sr = np.minimum(sl, 0.0), np.maximum(sr, 0.0)
        d = sr - sl
        ok = d > 1e-12
        d = np.where(ok, d, 1.0)
        f1 = np.where(ok, (sr * ql - sl * qr + sl * sr * (hr - hl)) / d, 0.0)
        f2 = np.where(ok, (sr * (ql * ul + 0.5 * G * hl ** 2) - sl * (qr * ur + 0.5 * G * hr ** 2)
                           + sl * sr * (qr - ql)) / d, 0.0)
        h = np.maximum(h - dt / dx * (f1[1:] - f1[:-1]), 0.0)
        hu = hu - dt / dx * (f2[1:] - f2[:-1])
        if friction:
            u = vel(h, hu)
            re = 4 * np.abs(u) * np.maximum(h, eps) / nu
            f = np.maximum(96 / np.maximum(re, 1e-9), 0.316 * np.maximum(re, 1.0) ** -0.25)
            hu = np.where(h > eps, hu / (1 + dt * f * np.abs(u) / (8 * np.maximum(h, eps))), 0.0)
        t += dt
        while k < len(T_out) and t * np.sqrt(2 * G / L) >= T_out[k]:
            wet = np.nonzero(h > thr * L)[0]
            out.append((x[wet[-1]] + 0.5 * dx) / L if len(wet) else 0.0)
            k += 1
    return np.array(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", help="write the table there as well")
    a = ap.parse_args()
    S = kc.load_series()
    Td, Zd = S["dsph"]
    Tm, Zm = S["mps"]
    Tk, Zk = S["ko"]
    T = Td[(Td >= 0.3) & (Td <= 1.7)]  # the measured times up to T = 1.7
    zm = np.interp(T, Tm, Zm)
    lags = [("the issue's series (K&O via DualSPHysics) vs MPS", np.interp(T, Td, Zd)),
            ("K&O measured via PySPH vs MPS", np.interp(T, Tk, Zk))]
    md = ["# A turbulent bed friction on the dam-break front: a shallow-water estimate", "",
          "Written by `python3 validation/scripts/swe_bed_friction.py` (its docstring has the model and its caveats).",
          "The change of the front Z = x/L that a smooth bed's friction (laminar 96/Re, Blasius 0.316 Re^-1/4, "
          "water) makes in the 1D shallow-water dam break, relative (%) and absolute (ΔZ, in brackets), at the issue's "
          "measured times T = t sqrt(2g/L); last rows: the two digitisations of the measured front against K&O's MPS "
          "computation at the same T, the same way.", "",
          "| L (m) | front threshold (depth / L) | " + " | ".join(f"T {v:.2f}" for v in T) + " |",
          "|---|---|" + "---|" * len(T)]
    for L in (1.0, 0.146, 0.05715, 0.02858):
        for thr in (1e-3, 1e-2):
            z0 = front(L, 1e-6, False, thr, T_out=T)
            z1 = front(L, 1e-6, True, thr, T_out=T)
            md.append(f"| {L:g} | {thr:g} | " + " | ".join(f"{100 * (b / a_ - 1):+.1f} % ({b - a_:+.2f})"
                                                          for a_, b in zip(z0, z1)) + " |")
    for name, z in lags:
        md.append(f"| {name} | | " + " | ".join(f"{100 * (v / m - 1):+.1f} % ({v - m:+.2f})" for v, m in zip(z, zm)) + " |")
    md += ["", "L = 0.146 m is the column width usually given for Koshizuka & Oka's experiment, 0.05715 and 0.02858 m "
           "Martin & Moyce's a = 2.25 and 1.125 in; L = 1 m is the issue's scene. Grid: 1000 cells per L.", "",
           "The grid (L = 0.146 m, threshold 0.001 L): the friction's change, and the frictionless front against "
           "Ritter's exact solution at the same depth (Z = 1 + T (2 - 3 sqrt(threshold / 2))), at the same T.", "",
           "| cells per L | friction's change | frictionless front vs Ritter |", "|---|---|---|"]
    for n in (250, 500, 1000):
        z0 = front(0.146, 1e-6, False, 1e-3, per_L=n, T_out=T)
        z1 = front(0.146, 1e-6, True, 1e-3, per_L=n, T_out=T)
        ritter = 1 + T * (2 - 3 * np.sqrt(1e-3 / 2))
        md.append(f"| {n} | " + " ".join(f"{v:+.1f}" for v in 100 * (z1 / z0 - 1)) + " % | "
                  + " ".join(f"{v:+.1f}" for v in 100 * (z0 / ritter - 1)) + " % |")
    md += ["", "The scheme is first order: the frictionless front approaches Ritter's slowly, and the friction's "
           "change still grows with the grid, so the table's values are not converged (the model's own limit is "
           "probably larger in magnitude).", ""]
    text = "\n".join(md)
    print(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
