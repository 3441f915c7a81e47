#!/usr/bin/env python3
"""Steady state of the SPH Poiseuille channel of cases/poiseuille2d_carbopol.toml, layer by layer.

    python3 validation/scripts/poiseuille_layer_model.py [--dp b/20 b/40 ...] [--profile b/40]

In the steady channel every particle layer (constant z) slides along x at its own speed u_k,
and the layers pass each other at every relative offset, so that, averaged over time, each
layer acts on another as a continuous line of particles (line density 1/dp). With that, the
discrete equations Breach solves reduce to one equation per layer, and this script solves them
exactly (Picard iteration on the viscosity, a direct solve per iteration):

  * SPH shear rate (the non-Newtonian StrainRatePass): du/dz_k = sum_l V (u_l - u_k) Wz(l - k),
    Wz the line integral of f (z_k - z_l) (f = dW/dr / r, Wendland C2, h = sqrt(2) dp);
  * the law's viscosity mu_k (Herschel-Bulkley with eta_max, the case's parameters);
  * the Morris term with the pair viscosity 2 mu_k mu_l / (mu_k + mu_l) (Breach's), a DBC wall
    layer entering with the fluid particle's mu and the velocity mirror v_i - v_b = beta v_i:
    beta = 2 ("midpoint", DualSPHysics') or 1 + d_b / d_i ("distance", Morris et al. 1997);
  * "normalised" divides the gradient and the Morris sum by their kernel moments
    (physics.viscous_moments; core/physics/interaction.h), which for the interior layers are the
    constants this script computes;
  * a body force of 0.2 g balances the viscous term.

It reproduces Breach's runs (b/10, midpoint, raw: 28.62 % against 28.63 % from `breach run`;
normalised + distance: 21.18 % against 21.18 %), and so shows which error each choice leaves at
resolutions a CPU cannot reach. The L2 error is over the fluid layers, relative to the exact
centreline speed (PHYSICS.md 12.1), as validation/scripts/poiseuille_report.py computes it, and
so are the two plug half-widths: the largest |z| of a layer at >= 97 % of the centreline speed,
and the yield surface fitted with the exact profile's shape. Needs numpy.
"""
import argparse

import numpy as np

TAU_Y, K, N_FLOW, ETA_MAX = 57.12, 15.35, 0.42, 1000.0
RHO, GX, B = 1000.0, 1.962, 0.05
G = RHO * GX


def law(rate):
    rate = np.maximum(rate, 1e-12)
    return np.minimum(ETA_MAX, TAU_Y / rate + K * rate ** (N_FLOW - 1))


def exact(z):
    y0 = TAU_Y / G
    c = (N_FLOW / (N_FLOW + 1)) * (G / K) ** (1 / N_FLOW)
    a = np.abs(z)
    up = c * (B - y0) ** ((N_FLOW + 1) / N_FLOW)
    return np.where(a <= y0, up, c * ((B - y0) ** ((N_FLOW + 1) / N_FLOW) - np.maximum(a - y0, 0) ** ((N_FLOW + 1) / N_FLOW)))


def wendland2d(q, h):
    a = 7 / (4 * np.pi * h * h)
    w = a * np.clip(1 - q / 2, 0, None) ** 4 * (2 * q + 1)
    dw = a * (-5 * q) * np.clip(1 - q / 2, 0, None) ** 3 / h
    return w, dw


def solve(n_layers, mirror="midpoint", moments="raw", layers_wall=3):
    dp = 2 * B / n_layers
    h = np.sqrt(2) * dp
    eta2 = 0.01 * h * h
    vol = dp * dp
    m = RHO * vol
    zf = -B + (np.arange(n_layers) + 0.5) * dp
    xs = np.linspace(-2 * h, 2 * h, 8001)
    dx = xs[1] - xs[0]
    wz, wm = {}, {}
    mom_g = mom_l = 0.0
    for k in range(-3, 4):
        if k == 0:
            continue
        dz = k * dp
        r = np.sqrt(xs ** 2 + dz ** 2)
        _, dw = wendland2d(r / h, h)
        f = np.where(r > 0, dw / np.maximum(r, 1e-30), 0)
        wz[k] = np.sum(f * (-dz)) * dx / dp
        wm[k] = np.sum(f * r * r / (r * r + eta2)) * dx / dp
        mom_g += -vol * np.sum(f * r * r) * dx / dp / 2
        mom_l += -vol * np.sum(f * r * r * r * r / (r * r + eta2)) * dx / dp / 2
    # the particle's own layer adds to the moments too, as a discrete row (it moves as one)
    r = dp * np.array([i for i in range(-3, 4) if i != 0], float)
    r = r[np.abs(r) < 2 * h]
    _, dw = wendland2d(np.abs(r) / h, h)
    f = dw / np.abs(r)
    mom_g += -vol * np.sum(f * r * r) / 2
    mom_l += -vol * np.sum(f * r * r * r * r / (r * r + eta2)) / 2
    cg = 1 / mom_g if moments == "normalised" else 1.0
    cl = 1 / mom_l if moments == "normalised" else 1.0

    def beta(i, j):
        if mirror == "midpoint":
            return 2.0
        di = (i + 0.5) * dp if i < n_layers // 2 else (n_layers - i - 0.5) * dp
        dj = (-j - 0.5) * dp if j < 0 else (j - n_layers + 0.5) * dp
        return 1 + dj / max(di, 0.5 * dp)

    u = 0.5 * exact(zf)
    for it in range(5000):
        s = np.zeros(n_layers)
        for i in range(n_layers):
            for k in wz:
                j = i + k
                s[i] += vol * ((u[j] - u[i]) if 0 <= j < n_layers else -beta(i, j) * u[i]) * wz[k]
        rate = np.abs(s) * cg
        mu = law(rate)
        a = np.zeros((n_layers, n_layers))
        for i in range(n_layers):
            for k in wm:
                j = i + k
                c = m * 2 / RHO ** 2 * wm[k] * cl
                if 0 <= j < n_layers:
                    mp = 2 * mu[i] * mu[j] / (mu[i] + mu[j])
                    a[i, i] += c * mp
                    a[i, j] -= c * mp
                else:
                    a[i, i] += c * mu[i] * beta(i, j)
        unew = np.linalg.solve(a, np.full(n_layers, -GX))
        du = np.max(np.abs(unew - u))
        u = 0.7 * u + 0.3 * unew
        if du < 1e-10:
            break
    ue = exact(zf)
    uc = float(exact(np.array([0.0]))[0])
    l2 = np.sqrt(np.mean((u - ue) ** 2)) / uc
    # plug half-width as poiseuille_report.py: largest |z| of a layer at >= 97 % of the centre speed
    plug = np.max(np.abs(zf[u >= 0.97 * u.max()]))
    return dict(zf=zf, u=u, ue=ue, rate=rate, l2=l2, centre=u.max(), plug=plug, plug_fit=fitted_yield_surface(zf, u),
                moments=(mom_g, mom_l), dp=dp)


def fitted_yield_surface(z, u):
    """y0 of the best fit u = u_p - c (|z| - y0)_+^((n+1)/n) with the law's c (as poiseuille_report.py)."""
    c = N_FLOW / (N_FLOW + 1) * (G / K) ** (1 / N_FLOW)
    pw = (N_FLOW + 1) / N_FLOW
    az = np.abs(z)
    best, y_best = np.inf, 0.0
    for y in np.arange(0.0, az.max(), 1e-5):
        t = c * np.maximum(az - y, 0) ** pw
        r = float(np.sum((u + t - np.mean(u + t)) ** 2))
        if r < best:
            best, y_best = r, y
    return y_best


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--dp", nargs="*", default=["b/10", "b/20", "b/40", "b/80"])
    ap.add_argument("--profile", default=None, help="print the layer profile of this resolution (e.g. b/40)")
    a = ap.parse_args()
    print("exact centreline %.5f m/s, plug half-width tau_y/G %.1f mm" % (exact(np.array([0.0]))[0], 1e3 * TAU_Y / G))
    print("%-6s %-9s %-11s %8s %10s %9s %9s  %s" % ("dp", "mirror", "moments", "L2", "centre", "97 % (mm)", "fit (mm)",
                                                "kernel moments (gradient, Morris)"))
    for d in a.dp:
        n = 2 * int(d.split("/")[1])
        for mirror, moments in [("midpoint", "raw"), ("midpoint", "normalised"), ("distance", "raw"), ("distance", "normalised")]:
            r = solve(n, mirror, moments)
            print("%-6s %-9s %-11s %7.2f%% %10.5f %9.1f %9.1f  %.4f %.4f" % (d, mirror, moments, 100 * r["l2"], r["centre"],
                                                                   1e3 * r["plug"], 1e3 * r["plug_fit"], *r["moments"]))
    if a.profile:
        n = 2 * int(a.profile.split("/")[1])
        for mirror, moments in [("midpoint", "raw"), ("distance", "normalised")]:
            r = solve(n, mirror, moments)
            print("\n%s, %s mirror, %s moments: z (mm), u, exact u, SPH rate" % (a.profile, mirror, moments))
            for z, u, ue, g in zip(r["zf"], r["u"], r["ue"], r["rate"]):
                if z > 0:
                    print("%7.2f %.5f %.5f %.3f" % (1e3 * z, u, ue, g))


if __name__ == "__main__":
    main()
