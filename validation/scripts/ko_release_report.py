#!/usr/bin/env python3
"""Front error of Koshizuka & Oka (1996) dam-break runs against both digitisations of the data.

    python3 ko_release_report.py --out DIR RUN_DIR[:LABEL] ...

Each RUN_DIR is a `breach run` of cases/dambreak2d_koshizuka.toml or
cases/dambreak2d_koshizuka_gate.toml (probes/front.csv, or probes/NAME.csv with --probe NAME:
another front probe, such as a line at another height). For each run it prints and writes
(DIR/ko_release.csv) the mean and largest relative error of the front, linearly interpolated in
time, at the measured times of
  - validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv (15 points, the issue's
    series and the metric of tests/validation/test_dambreak_koshizuka.cpp), and of
  - validation/data/KoshizukaOka1996_front_dimensionless_via_PySPH.csv (8 points after T = 0,
    t = T sqrt(L / (2 g)), x = Z L with L = 1 m),
and the signed error at each DualSPHysics point. Runs with a volume probe probes/passed.csv
(the water past the gate's downstream face, validation/scripts/ko_release_study.sh) add the
volume passed at PASSED_TIMES (m^2 per metre; the column holds 2). DIR/ko_release_front.png plots the fronts with
both series and the tank's end wall (x = 4 m); a label's ", dp ..." suffix draws the run dashed
in the colour of the same label without it. Needs numpy and matplotlib.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_series import read_csv  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data")
G = 9.81
L = 1.0
PASSED_TIMES = (0.2, 0.3, 0.5)  # s


def read_series(path):
    """The first two columns of a probe or reference CSV as an (n, 2) array (plot_series.py's reader)."""
    _, _, t, v, _ = read_csv(path)
    return np.column_stack([t, v])


def errors(t_run, x_run, t_ref, x_ref):
    x = np.interp(t_ref, t_run, x_run)
    return (x - x_ref) / x_ref


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--probe", default="front", help="the front probe to read (default: front)")
    ap.add_argument("runs", nargs="+", help="RUN_DIR[:LABEL]")
    a = ap.parse_args()
    dsph = read_series(os.path.join(DATA, "KoshizukaOka1996_front_L1m_via_DualSPHysics.csv"))
    pysph = read_series(os.path.join(DATA, "KoshizukaOka1996_front_dimensionless_via_PySPH.csv"))
    pysph = pysph[pysph[:, 0] > 0]
    t_py, x_py = pysph[:, 0] * np.sqrt(L / (2 * G)), pysph[:, 1] * L
    os.makedirs(a.out, exist_ok=True)
    fig, ax = plt.subplots(figsize=(9.5, 4.8))
    colours = {}  # one colour per release and wall module; a finer dp is dashed
    ax.plot(dsph[:, 0], dsph[:, 1], "ks", ms=5, label="K&O 1996 via DualSPHysics (issue's series)")
    ax.plot(t_py, x_py, "k^", mfc="none", ms=6, label="K&O 1996 via PySPH")
    ax.axhline(4.0, color="0.6", ls=":", lw=1)
    ax.text(0.01, 4.03, "end wall, x = 4 m", color="0.4", fontsize=8)
    rows = []
    print(f"{'run':34s} {'MRE dsph':>9s} {'max':>7s} {'MRE pysph':>10s} {'max':>7s}")
    for spec in a.runs:
        path, _, label = spec.partition(":")
        label = label or os.path.basename(path.rstrip("/"))
        front = read_series(os.path.join(path, "probes", a.probe + ".csv"))
        e_d = errors(front[:, 0], front[:, 1], dsph[:, 0], dsph[:, 1])
        e_p = errors(front[:, 0], front[:, 1], t_py, x_py)
        passed_csv = os.path.join(path, "probes", "passed.csv")
        passed = [float("nan")] * len(PASSED_TIMES)
        if os.path.exists(passed_csv):
            v = read_series(passed_csv)
            passed = list(np.interp(PASSED_TIMES, v[:, 0], v[:, 1]))
        rows.append([label, 100 * np.mean(abs(e_d)), 100 * np.max(abs(e_d)),
                     100 * np.mean(abs(e_p)), 100 * np.max(abs(e_p))] + list(100 * e_d) + passed)
        print(f"{label:34s} {rows[-1][1]:8.2f}% {rows[-1][2]:6.2f}% {rows[-1][3]:9.2f}% {rows[-1][4]:6.2f}%"
              + ("" if passed[0] != passed[0] else
                 "   passed the gate: " + ", ".join(f"{p:.3f} m^2 at {t:g} s" for p, t in zip(passed, PASSED_TIMES))))
        print("    signed error at each DualSPHysics point (%): " + " ".join(f"{v:+.1f}" for v in 100 * e_d))
        key, _, finer = label.partition(", dp ")
        colour = colours.setdefault(key, f"C{len(colours) % 10}")
        ax.plot(front[:, 0], front[:, 1], lw=1.2, color=colour, ls="--" if finer else "-", label=label)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("front x (m)")
    ax.set_xlim(0, 0.8)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_title("Koshizuka & Oka dam break: release and wall module (dp 0.02 m unless named)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "ko_release_front.png"), dpi=130)
    with open(os.path.join(a.out, "ko_release.csv"), "w", newline="") as f:
        f.write("# validation/scripts/ko_release_report.py: front relative error (%) against both digitisations of\n")
        f.write("# Koshizuka & Oka (1996); e_t<k>_pct = signed error at the k-th time of the DualSPHysics series\n")
        w = csv.writer(f)
        w.writerow(["run", "mre_dsph_pct", "max_dsph_pct", "mre_pysph_pct", "max_pysph_pct"]
                   + [f"e_t{k}_pct" for k in range(len(dsph))] + [f"passed_{t:g}s_m2" for t in PASSED_TIMES])
        for r in rows:
            w.writerow([r[0]] + ["" if v != v else f"{v:.3f}" for v in r[1:]])
    return 0


if __name__ == "__main__":
    sys.exit(main())
