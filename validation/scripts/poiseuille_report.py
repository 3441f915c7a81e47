#!/usr/bin/env python3
"""Steady plane Poiseuille profiles of Breach runs against PHYSICS.md 12.1.

    python3 poiseuille_report.py --out DIR RUN_DIR[:LABEL] ...

Each RUN_DIR is a `breach run` output of cases/poiseuille2d_{carbopol,powerlaw,newtonian}.toml
(or a --set variant); its scene.toml gives the law, the body force and dp. For the last
snapshot of each run it prints the L2 error of u(z) over the fluid particles against the
exact Herschel-Bulkley / power-law / Newtonian profile (relative to the exact centreline
speed), the centreline speed and, with a yield stress, the plug half-width (largest |z| of
a particle layer at >= 97 % of the layer-mean centreline speed, and the yield surface fitted
to every layer with the exact profile's shape: fitted_yield_surface) against tau_y / G. It also
prints the L2 error of the previous snapshot, so a reader sees whether the run was steady,
the fluid's density range and the closest two fluid particles (in dp: particles pairing up
show there); the history adds the scatter of u within the sheared zone's particle layers. --history also writes DIR/poiseuille_history.csv, every snapshot of every run.
Writes DIR/poiseuille_profiles.png and DIR/poiseuille_summary.csv. Needs numpy, h5py,
matplotlib and tomllib (Python >= 3.11) or tomli.
"""
import argparse
import glob
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from read_snapshot import load  # noqa: E402

try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib


def exact_profile(z, law, G, b):
    tau_y = law.get("tau_y", 0.0)
    if law.get("rheology", "newtonian") == "newtonian":
        K, n = law["viscosity"], 1.0
    else:
        K, n = law["K"], law["n"]
    y0 = tau_y / G
    c = n / (n + 1) * (G / K) ** (1 / n)
    e = (n + 1) / n
    y = np.abs(z)
    return np.where(y <= y0, c * (b - y0) ** e, c * ((b - y0) ** e - np.maximum(y - y0, 0) ** e)), y0


def min_spacing(x, scene):
    """Smallest distance between two fluid particles (periodic along x; all pairs, these
    channels hold a few thousand): particles pairing up (the tensile instability) show as a
    spacing well below dp."""
    lo, hi = scene["domain"]["min"], scene["domain"]["max"]
    per = np.array([hi[a] - lo[a] if "xyz"[a] in scene["domain"].get("periodic", []) else 0.0 for a in range(3)])
    best = np.inf
    for k in range(0, len(x), 512):
        d = x[k:k + 512, None, :] - x[None, :, :]
        d -= per * np.round(d / np.where(per > 0, per, 1.0))
        r2 = (d ** 2).sum(-1)
        r2[r2 == 0] = np.inf  # the particle itself
        best = min(best, float(r2.min()))
    return float(np.sqrt(best))


def fitted_yield_surface(means, dp, law, G):
    """The plug half-width y0 that fits the layer means best with the exact profile's shape.

    In the sheared zone u = u_p - c (|z| - y0)^((n+1)/n), c = n/(n+1) (G/K)^(1/n)
    (PHYSICS.md 12.1). With c and the exponent from the law, u_p and y0 are fitted to every
    layer's mean speed by least squares (u_p in closed form for each y0 of a 1e-5 m grid). This
    reads the yield surface from the whole profile's kinematics rather than from one threshold:
    the 97 %-of-centreline half-width above reads 35.6 mm on the exact profile itself sampled at
    b/40 (36.2 at b/20), 6.5 mm beyond tau_y / G = 29.1 mm, because the exact profile leaves the
    plug as (|z| - y0)^3.38; this fit gives 29.11 mm on it at every resolution."""
    n, K = law.get("n", 1.0), law["K"]
    c = n / (n + 1) * (G / K) ** (1 / n)
    pw = (n + 1) / n
    zs = np.array([abs(k) * 0.5 * dp for k in means])
    us = np.array(list(means.values()))
    best, y_best = np.inf, 0.0
    for y in np.arange(0.0, zs.max(), 1e-5):
        t = c * np.maximum(zs - y, 0) ** pw
        up = np.mean(us + t)
        r = float(np.sum((us + t - up) ** 2))
        if r < best:
            best, y_best = r, y
    return y_best


def analyse(run, every=False):
    scene = tomllib.load(open(os.path.join(run, "scene.toml"), "rb"))
    law = scene["material"][0]
    G = law["density"] * scene["physics"]["gravity"][0]
    b = scene["fluid"][0]["max"][2]
    dp = scene["run"]["dp"]
    snaps = sorted(glob.glob(os.path.join(run, "snapshots", "snap_*.h5")))
    rows = []
    for path in (snaps if every else snaps[-2:]):
        s = load(path)
        f = s["code"] == 0
        z = s["position"][f, 2].astype(float)
        u = s["velocity"][f, 0].astype(float)
        ue, y0 = exact_profile(z, law, G, b)
        uc_exact = float(exact_profile(np.array([0.0]), law, G, b)[0][0])
        l2 = float(np.sqrt(np.mean((u - ue) ** 2)) / uc_exact)
        layers = {}
        for zi, ui in zip(np.round(z / (0.5 * dp)).astype(int), u):
            layers.setdefault(zi, []).append(ui)
        means = {k: np.mean(v) for k, v in layers.items()}
        uc = max(means.values())
        plug = max(abs(k) * 0.5 * dp for k, m in means.items() if m >= 0.97 * uc)
        plug_fit = fitted_yield_surface(means, dp, law, G) if y0 > 0 else 0.0
        rho = s["density"][f].astype(float)
        # Scatter of u within the particle layers of the sheared zone (|z| > tau_y / G): 0 in
        # an ordered steady flow, the first sign of the layers breaking up.
        sheared = [np.std(v) for k, v in layers.items() if abs(k) * 0.5 * dp > y0 and len(v) > 1]
        u_scatter = float(np.mean(sheared)) if sheared else 0.0
        rows.append(dict(time=float(s["time"]), l2=l2, uc=uc, uc_exact=uc_exact, plug=plug, plug_fit=plug_fit, y0=y0, z=z, u=u,
                         rho_min=float(rho.min()), rho_max=float(rho.max()), u_scatter=u_scatter,
                         spacing=min_spacing(s["position"][f].astype(float), scene) / dp))
    return scene, law, G, b, dp, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--history", action="store_true", help="every snapshot's row in DIR/poiseuille_history.csv")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.history:
        hist = ["run,time_s,l2_of_centreline,centreline_m_per_s,fluid_density_min,fluid_density_max,"
                "closest_particles_dp,sheared_layer_u_scatter_m_per_s"]
        for spec in a.runs:
            run, _, label = spec.partition(":")
            label = label or os.path.basename(run.rstrip("/"))
            for r in analyse(run, every=True)[-1]:
                hist.append(f"{label},{r['time']:.3f},{r['l2']:.5f},{r['uc']:.5f},{r['rho_min']:.2f},{r['rho_max']:.2f},"
                            f"{r['spacing']:.3f},{r['u_scatter']:.3e}")
        open(os.path.join(a.out, "poiseuille_history.csv"), "w").write("\n".join(hist) + "\n")
        import matplotlib  # noqa: PLC0415
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt  # noqa: PLC0415
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        series = {}
        for line in hist[1:]:
            c = line.split(",")
            series.setdefault(c[0], []).append((float(c[1]), float(c[2]), float(c[7])))
        for label, rows in series.items():
            t, l2, sc = map(np.array, zip(*rows))
            ax1.plot(t, 100 * l2, ".-", ms=3, label=label)
            ax2.semilogy(t[sc > 0], sc[sc > 0], ".-", ms=3, label=label)
        ax1.axhline(3, color="k", lw=0.5, ls="--")
        ax1.set_ylim(0, 20)
        ax1.set_xlabel("t (s)")
        ax1.set_ylabel("L2 error (% of exact centreline speed)")
        ax2.set_xlabel("t (s)")
        ax2.set_ylabel("scatter of u within sheared layers (m/s)")
        ax1.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(a.out, "poiseuille_history.png"), dpi=120)
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(a.runs), figsize=(4 * len(a.runs), 4), squeeze=False)
    lines = ["run,law,shear_rate,viscous_form,dp_m,time_s,l2_of_centreline,l2_previous_snapshot,"
             "centreline_m_per_s,exact_centreline_m_per_s,plug_half_width_m,tau_y_over_G_m,"
             "fluid_density_min,fluid_density_max,closest_particles_dp,fitted_yield_surface_m"]
    for ax, spec in zip(axes[0], a.runs):
        run, _, label = spec.partition(":")
        scene, law, G, b, dp, rows = analyse(run)
        last, prev = rows[-1], rows[0]
        ph = scene["physics"]
        sr, vf = ph.get("shear_rate", "sph"), ph.get("viscous_form", "morris")
        label = label or os.path.basename(run.rstrip("/"))
        print(f"{label}: {law.get('rheology', 'newtonian')} {sr}/{vf} dp={dp} t={last['time']:.2f} s: L2 {last['l2']:.4f} "
              f"(previous snapshot {prev['l2']:.4f} at t={prev['time']:.2f} s), centreline {last['uc']:.5f} vs "
              f"{last['uc_exact']:.5f} m/s" + (f", plug half-width {last['plug']:.4f} m (fitted yield surface "
                                                 f"{last['plug_fit']:.4f} m) vs tau_y/G {last['y0']:.4f} m"
                                                 if last["y0"] > 0 else "")
              + f"; fluid density {last['rho_min']:.1f}..{last['rho_max']:.1f} kg/m^3, closest particles "
                f"{last['spacing']:.2f} dp")
        lines.append(f"{label},{law.get('rheology', 'newtonian')},{sr},{vf},{dp},{last['time']:.4f},{last['l2']:.5f},{prev['l2']:.5f},"
                     f"{last['uc']:.6f},{last['uc_exact']:.6f},{last['plug']:.5f},{last['y0']:.5f},"
                     f"{last['rho_min']:.2f},{last['rho_max']:.2f},{last['spacing']:.3f},{last['plug_fit']:.5f}")
        zz = np.linspace(-b, b, 401)
        ax.plot(last["u"], last["z"], ".", ms=2, label=f"Breach t={last['time']:.1f} s")
        ax.plot(exact_profile(zz, law, G, b)[0], zz, "k-", lw=1, label="exact (PHYSICS.md 12.1)")
        ax.set_title(f"{label}\nL2 {100 * last['l2']:.1f} %", fontsize=9)
        ax.set_xlabel("u (m/s)")
        ax.set_ylabel("z (m)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "poiseuille_profiles.png"), dpi=120)
    open(os.path.join(a.out, "poiseuille_summary.csv"), "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
