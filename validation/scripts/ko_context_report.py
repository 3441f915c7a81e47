#!/usr/bin/env python3
"""Issue 2's Koshizuka & Oka front in context: the reference series against each other, and runs against all of them.

    python3 ko_context_report.py --out DIR RUN_DIR ...

All five series are compared in the dimensionless form T = t sqrt(2 g / L), Z = x / L (L the
column's width, the column 2 L high):
  - dsph : validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv, the issue's series
           (L = 1 m), the metric of tests/validation/test_dambreak_koshizuka.cpp;
  - ko   : the Koshizuka & Oka measured front as PySPH digitised it;
  - mps  : Koshizuka & Oka's own MPS computation of that front (PySPH's digitisation);
  - mm1, mm2 : Martin & Moyce's (1952) measured fronts for the same shape (n^2 = 2) with
           a = 1.125 and 2.25 in (PySPH's digitisation).
Table 1 compares each series with the issue's at the issue's times that lie in the other's range
(linear interpolation of the other). Table 2 gives, for each run (a `breach run` of
cases/dambreak2d_koshizuka.toml, possibly scaled to another L with --set, as
validation/scripts/ko_context_study.sh does), the mean and largest relative error of its front
(probes/front.csv, the test's line probe; and probes/tip.csv when there) at each series' times
within the run's range; points of a series beyond the tank's end wall (Z > 4) are left out, except
for the issue's series, whose metric keeps all 15 (its last point, Z = 4.132, lies beyond the wall).
Each run's L, dp, viscous term, wall module and g come from its DIR/scene.toml, its time
stepping from its summary.json. The clock is T = t sqrt(2 G / L) with G = 9.81 m/s^2 for every
run, so that a run with another gravity (L1_dbc_g95, 5 % too weak) shows what a gravity error
inside the solver would do to the comparison.

Writes DIR/ko_context.md, DIR/ko_context.csv and DIR/ko_context_front.png. Needs numpy,
matplotlib and Python >= 3.11 (tomllib).
"""
import argparse
import csv
import json
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_series import read_csv  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
G = 9.81
END_WALL_Z = 4.0

# key: (file, label, is the series)
SERIES = {
    "dsph": ("KoshizukaOka1996_front_L1m_via_DualSPHysics.csv", "K&O 1996 via DualSPHysics (issue's series)"),
    "ko": ("KoshizukaOka1996_front_dimensionless_via_PySPH.csv", "K&O 1996 measured, via PySPH"),
    "mps": ("KoshizukaOka1996_MPS_front_dimensionless_via_PySPH.csv", "K&O 1996 MPS computation, via PySPH"),
    "mm1": ("MartinMoyce1952_front_n2_2_a1p125in_via_PySPH.csv", "Martin & Moyce 1952, a = 1.125 in"),
    "mm2": ("MartinMoyce1952_front_n2_2_a2p25in_via_PySPH.csv", "Martin & Moyce 1952, a = 2.25 in"),
}


def load_series():
    """Each series as (T, Z) arrays; the issue's is converted from (t, x) at L = 1 m."""
    out = {}
    for key, (name, _) in SERIES.items():
        _, _, t, v, _ = read_csv(os.path.join(DATA, name))
        t, v = np.asarray(t, float), np.asarray(v, float)
        if key == "dsph":
            t = t * np.sqrt(2 * G / 1.0)
        keep = t > 0  # the T = 0 rows are the column at rest
        out[key] = (t[keep], v[keep])
    return out


def rel_errors(t_ref, z_ref, t_other, z_other):
    """(other - ref) / ref at the reference times inside the other's range."""
    m = (t_ref >= t_other[0]) & (t_ref <= t_other[-1])
    return m, (np.interp(t_ref[m], t_other, z_other) - z_ref[m]) / z_ref[m]


def run_info(path):
    with open(os.path.join(path, "scene.toml"), "rb") as f:
        sc = tomllib.load(f)
    ph = sc.get("physics", {})
    L = float(sc["fluid"][0]["max"][0]) - float(sc["fluid"][0]["min"][0])
    g = abs(float(ph.get("gravity", [0, 0, -G])[2]))
    mu = float(sc["material"][0].get("viscosity", 1e-3))
    rho = float(sc["material"][0].get("density", 1000.0))
    visc = ph.get("viscosity", "artificial")
    info = {"L": L, "g": g, "dp": float(sc["run"]["dp"]), "viscosity": visc,
            "boundary": ph.get("boundary", "dbc"), "alpha": float(ph.get("artificial_alpha", 0.01))}
    # Re of the column, sqrt(g L) L / nu, only where the laminar viscosity is the viscous term.
    info["Re"] = np.sqrt(g * L) * L / (mu / rho) if visc.startswith("laminar") else float("nan")
    with open(os.path.join(path, "summary.json")) as f:
        sm = json.load(f)
    info["wall_s"] = float(sm.get("wall_seconds", float("nan")))
    info["device"] = sm.get("device", "?") if sm.get("backend") == "cuda" else "CPU"
    info["fluid"] = int(sm.get("particles", {}).get("fluid", 0))
    info["stopped"] = "" if sm.get("completed", True) else sm.get("error", "stopped")
    # time stepping as the run reports it (its active effects hold the defaults the scene left
    # out: the integrator, and the Verlet filter that mDBC walls switch on)
    eff = dict(e.split(":", 1) for e in sm.get("active_effects", []) if ":" in e)
    info["stepping"] = eff.get("integrator", "?")
    if "verlet_filter" in eff:
        info["stepping"] += f", filter {float(eff['verlet_filter']):g}"
    return info


def probe_TZ(path, probe, info):
    p = os.path.join(path, "probes", probe + ".csv")
    if not os.path.exists(p):
        return None
    _, _, t, v, _ = read_csv(p)
    t, v = np.asarray(t, float), np.asarray(v, float)
    return t * np.sqrt(2 * G / info["L"]), v / info["L"]


def fmt(x, d=1):
    return "–" if x != x else f"{x:.{d}f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+", help="RUN_DIR")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    S = load_series()
    Td, Zd = S["dsph"]
    md = ["# Koshizuka & Oka front (issue 2) in context", "",
          "Written by `validation/scripts/ko_context_report.py` (run by `validation/scripts/ko_context_study.sh`).",
          "T = t sqrt(2 g / L), Z = x / L; relative errors in %, linear interpolation in T.", "",
          "## 1. The series against the issue's", "",
          "Each series at the issue's times inside its own range (a signed error per point, "
          "then the mean of |error|).", "",
          "| series | points | MRE | max | signed error at each used point of the issue's series |",
          "|---|---|---|---|---|"]
    rows = []
    for key in ("ko", "mps", "mm1", "mm2"):
        T, Z = S[key]
        m, e = rel_errors(Td, Zd, T, Z)
        md.append(f"| {SERIES[key][1]} | {m.sum()} | {fmt(100 * abs(e).mean())} | {fmt(100 * abs(e).max())} | "
                  + " ".join(f"{v:+.0f}" for v in 100 * e) + " |")
        rows.append(["series", key, "", "", int(m.sum()), 100 * abs(e).mean(), 100 * abs(e).max()])
    md += ["", "(A positive error: that series is ahead of the issue's.)", "",
           "## 2. The runs against each series", "",
           "MRE (max) of the front, % over the points of each series inside the run's range "
           f"(Z <= {END_WALL_Z:g}, the tank's end wall, except the issue's series, all 15 points as the test). "
           "Re = sqrt(g L) L / ν with water's ν where the viscous term is laminar; the artificial "
           "viscosity's runs are the same at any L.", "",
           "| run | L (m) | dp (m) | fluid particles | viscous term | time stepping | walls | Re | probe | issue's series | K&O measured | "
           "K&O MPS | M&M 1.125 in | M&M 2.25 in | wall s, machine |",
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    fig, (ax, axc) = plt.subplots(1, 2, figsize=(15, 5.2), gridspec_kw={"width_ratios": [1.6, 1]})
    marks = {"dsph": "ks", "ko": "k^", "mps": "kx", "mm1": "bo", "mm2": "rd"}
    for key, (T, Z) in S.items():
        ax.plot(T, Z, marks[key], mfc="none", ms=6, label=SERIES[key][1])
    counts, stopped, conv = {}, [], {}
    counts_done = False  # the points used are counted on the first complete run
    for i, path in enumerate(a.runs):
        name = os.path.basename(path.rstrip("/"))
        info = run_info(path)
        if abs(info["g"] - G) > 1e-9:
            name += f" (g = {info['g']:g} m/s²)"
        visc = info["viscosity"] + (f" α {info['alpha']:g}" if info["viscosity"] == "artificial" else "")
        for probe in ("front", "tip"):
            tz = probe_TZ(path, probe, info)
            if tz is None:
                continue
            T, Z = tz
            cells, vals = [], []
            for key in ("dsph", "ko", "mps", "mm1", "mm2"):
                Tr, Zr = S[key]
                keep = np.ones_like(Tr, bool) if key == "dsph" else Zr <= END_WALL_Z
                m, e = rel_errors(Tr[keep], Zr[keep], T, Z)
                if key == "dsph" and m.sum() != len(Tr) and not info["stopped"]:
                    raise SystemExit(f"{path}: the run does not cover the issue's {len(Tr)} times")
                if info["stopped"]:  # a run that stopped early: say over how many points
                    cells.append(f"{fmt(100 * abs(e).mean()) if len(e) else '–'} ({int(m.sum())} pts)")
                    vals += [100 * abs(e).mean() if len(e) else float("nan"), float("nan")]
                    continue
                mre, mx = (100 * abs(e).mean(), 100 * abs(e).max()) if len(e) else (float("nan"),) * 2
                cells.append(f"{fmt(mre)} ({fmt(mx)})")
                if not counts_done:
                    counts[key] = int(m.sum())
                vals += [mre, mx]
            re = "–" if info["Re"] != info["Re"] else f"{info['Re']:.2g}"
            md.append(f"| {name} | {info['L']:g} | {info['dp']:.5g} | {info['fluid']:,} | {visc} | {info['stepping']} | {info['boundary']} | "
                      f"{re} | {probe} | " + " | ".join(cells) + f" | {fmt(info['wall_s'], 0)} {info['device']} |")
            if probe == "front":
                if info["stopped"]:
                    stopped.append(f"- {name} stopped at T = {T[-1]:.2f} (t = {T[-1] / np.sqrt(2 * G / info['L']):.3f} s): "
                                   f"{info['stopped'].split(';')[0]}; its errors are the mean over the points before that.")
                elif abs(info["g"] - G) <= 1e-9:  # the resolution table: the nominal gravity only
                    conv.setdefault((info["L"], visc, info["stepping"], info["boundary"]), []).append((info["dp"] / info["L"], vals[0]))
            rows.append(["run", name, probe, info["L"], info["dp"]] + vals + [info["wall_s"]])
            counts_done = counts_done or bool(counts)
            if probe == "front":  # the first run (the CI test's) stands out; the rest in one legend entry
                ax.plot(T, Z, color="C3" if i == 0 else "C0", lw=1.6 if i == 0 else 0.7, alpha=1 if i == 0 else 0.5,
                        zorder=3 if i == 0 else 2,
                        label=f"Breach {name} (line probe)" if i == 0 else
                        (f"Breach, the other {len(a.runs) - 1} runs" if i == 1 else None))
    if counts:
        md += ["", "Points used per series (the first complete run; every complete run here covers the same T range): "
               + ", ".join(f"{SERIES[k][1]} {n}" for k, n in counts.items()) + "."]
    md += [""] + stopped + ["", "Wall seconds: CPU = this project's 2-core CPU machine (2 OpenMP threads); "
                               "a GPU's name where the run was on the CUDA backend.", ""]
    md += ["## 3. The issue's metric against resolution", "",
           "MRE (%) of the line probe against the issue's series, for each L, viscous term and wall module "
           "with its complete runs (a single dp where there is one).", "", "| L (m) | viscous term | time stepping | walls | dp / L : MRE |",
           "|---|---|---|---|---|"]
    for (L, visc, stepping, wall), pts in conv.items():
        pts.sort(reverse=True)
        md.append(f"| {L:g} | {visc} | {stepping} | {wall} | " + ", ".join(f"1/{1 / r:.0f}: {v:.2f}" for r, v in pts) + " |")
        axc.plot([r for r, _ in pts], [v for _, v in pts], "o-" if len(pts) > 1 else "s",
                 label=f"L {L:g} m, {visc}, {wall}" + ("" if stepping == "verlet" else f", {stepping}"))
    axc.axhline(5.0, color="k", ls="--", lw=1)
    axc.text(1 / 700, 5.15, "issue's 5 %", fontsize=8)
    axc.set_xscale("log")
    axc.set_xlabel("dp / L")
    axc.set_ylabel("MRE against the issue's series (%)")
    axc.set_ylim(0, 12)
    axc.grid(alpha=0.3, which="both")
    axc.legend(fontsize=7)
    axc.set_title("the issue's metric with resolution (line probe)")
    md.append("")
    ax.axhline(END_WALL_Z, color="0.6", ls=":", lw=1)
    ax.set_xlim(0, 3.6)
    ax.set_ylim(1, 4.5)
    ax.set_xlabel("T = t sqrt(2g/L)")
    ax.set_ylabel("Z = x / L")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("Dam-break front, column 2L x L: reference series and Breach runs")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "ko_context_front.png"), dpi=130)
    with open(os.path.join(a.out, "ko_context.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(a.out, "ko_context.csv"), "w", newline="") as f:
        f.write("# validation/scripts/ko_context_report.py: series rows: kind,key,,,points,mre_pct,max_pct;\n")
        f.write("# run rows: kind,name,probe,L_m,dp_m, then mre/max (%) against dsph,ko,mps,mm1,mm2, then wall_s\n")
        w = csv.writer(f)
        for r in rows:
            w.writerow([v if isinstance(v, str) else ("" if v != v else f"{v:.4g}") for v in r])
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
