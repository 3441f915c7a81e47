#!/usr/bin/env python3
"""The measured series of the boundary comparison: the Koshizuka & Oka front per module, with its cost.

    python3 ko_front_report.py --out DIR MODULE:N[:VARIANT]=RUN_DIR ...

Each RUN_DIR is a `breach run` of cases/dambreak2d_koshizuka.toml (L = 1 m) at dp = 1/N m behind
the wall module MODULE (validation/module_sets.sh), with one more setting changed where VARIANT
is given (validation/ko_front.sh, which makes them, names the variants), with
the scene's front probe (probes/front.csv: the kernel-sum threshold on a line 3 cm above the bed,
the CI test's) and a tip probe (probes/tip.csv). For each run, the mean and largest relative error
of the front against
  - the issue's series (validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv), at all
    15 measured times, the metric of tests/validation/test_dambreak_koshizuka.cpp;
  - the other measured fronts of validation/data/ (Koshizuka & Oka as PySPH digitised it; Martin
    & Moyce 1952, a = 1.125 and 2.25 in), at their times with Z <= 4 (the tank's end wall);
  - Koshizuka & Oka's own MPS computation (a computed curve, not a measurement);
in T = t sqrt(2 g / L), Z = x / L (ko_context_report.py's definitions and clock). Its cost is the
run's wall seconds, particle-steps per second, and its wall time over DBC's at the same dp on the
same device (the runs of one device are made one at a time, so their times compare).

Writes DIR/ko_front.md (a table for validation/boundaries.md), DIR/ko_front.csv and
DIR/ko_front.png. Needs numpy, matplotlib and Python >= 3.11.
"""
import argparse
import csv
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ko_context_report as kc  # noqa: E402

ORDER = ["dbc", "mdbc", "mdbc_ns", "mdbc_nsv", "ghost", "ghost_fs"]
MEASURED = ("ko", "mm1", "mm2")


def mre(S, key, T, Z):
    """(mean, max) relative error in % of the run's front (T, Z) at the series' times, and the count."""
    Tr, Zr = S[key]
    keep = np.ones_like(Tr, bool) if key == "dsph" else Zr <= kc.END_WALL_Z
    m, e = kc.rel_errors(Tr[keep], Zr[keep], T, Z)
    if not len(e):
        return float("nan"), float("nan"), 0
    return 100 * abs(e).mean(), 100 * abs(e).max(), int(m.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("runs", nargs="+", help="MODULE:N[:VARIANT]=RUN_DIR")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    S = kc.load_series()
    runs = []
    for item in a.runs:
        key, path = item.split("=", 1)
        mod, n, *variant = key.split(":")
        if not os.path.exists(os.path.join(path, "summary.json")):
            sys.exit(f"ko_front_report.py: {path}: no summary.json (did the run fail?)")
        info = kc.run_info(path)
        with open(os.path.join(path, "summary.json")) as f:
            sm = json.load(f)
        r = {"module": mod + "".join(f", {v}" for v in variant), "N": int(n), "path": path, "info": info,
             "particles": sm["particles"]["total"], "steps": int(sm["steps"]),
             "pss": float(sm["particle_steps_per_second"]), "device": sm.get("device", "?"),
             "wall_s": float(sm["wall_seconds"]), "t_end": float(sm["simulated_time_s"])}
        for probe in ("front", "tip"):
            r[probe] = kc.probe_TZ(path, probe, info)
        if r["front"] is None:
            sys.exit(f"ko_front_report.py: {path}: no probes/front.csv")
        T, Z = r["front"]
        r["err"] = {k: mre(S, k, T, Z) for k in ("dsph", "ko", "mm1", "mm2", "mps")}
        r["tip_err"] = mre(S, "dsph", *r["tip"]) if r["tip"] is not None else (float("nan"),) * 2 + (0,)
        if not info["stopped"] and r["err"]["dsph"][2] != len(S["dsph"][0]):
            sys.exit(f"ko_front_report.py: {path}: the run does not cover the issue's {len(S['dsph'][0])} times")
        runs.append(r)
    # one device's runs together (CPU first), then by dp, then the modules in their usual order
    devices = sorted({r["device"] for r in runs}, key=lambda d: (not d.startswith("CPU"), d))
    runs.sort(key=lambda r: (devices.index(r["device"]), r["N"], ORDER.index(r["module"]) if r["module"] in ORDER else 99))
    # DBC's run with the scene's settings is the reference; one the watchdog stopped is none (its
    # wall time is of part of the run)
    dbc_wall = {}
    for r in runs:
        if r["module"] == "dbc" and not r["info"]["stopped"]:
            if (r["device"], r["N"]) in dbc_wall:
                sys.exit(f"ko_front_report.py: two DBC runs at dp 1/{r['N']} on {r['device']}: which is the reference?")
            dbc_wall[(r["device"], r["N"])] = r["wall_s"]

    def cell(e, stopped):
        mean, mx, k = e
        if mean != mean:
            return "–"
        return f"{mean:.1f} ({k} pts)" if stopped else f"{mean:.1f} ({mx:.1f})"

    md = ["| module | dp (m) | particles | time stepping | front vs the issue's series | tip vs the issue's series | "
          "K&O measured, via PySPH | M&M 1.125 in | M&M 2.25 in | K&O's MPS (computed) | steps | wall s | wall time / DBC's | "
          "particle-steps/s | device |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    rows, notes = [], []
    for r in runs:
        info, st = r["info"], bool(r["info"]["stopped"])
        ref = dbc_wall.get((r["device"], r["N"]))
        ratio = r["wall_s"] / ref if ref and not st else float("nan")
        md.append(f"| {r['module']} | {info['dp']:.5g} | {r['particles']:,} | {info['stepping']} | "
                  + " | ".join(cell(r["err"][k], st) for k in ("dsph",)) + f" | {cell(r['tip_err'], st)} | "
                  + " | ".join(cell(r["err"][k], st) for k in ("ko", "mm1", "mm2", "mps"))
                  + f" | {r['steps']:,} | {r['wall_s']:.1f} | {'–' if ratio != ratio else f'{ratio:.2f}'} | "
                  f"{r['pss']:.3g} | {r['device']} |")
        if st:
            why = re.sub(r"(\d+\.\d+)", lambda x: f"{float(x.group(1)):g}", info["stopped"].split(";")[0])
            notes.append(f"- {r['module']} at dp {info['dp']:.5g} m stopped at t = {r['t_end']:.3f} s "
                         f"({why}); its errors are over the points before the stop, its wall time is not compared.")
        rows.append([r["module"], r["N"], info["dp"], r["particles"], r["steps"], info["stepping"]]
                    + [v for k in ("dsph", "ko", "mm1", "mm2", "mps") for v in r["err"][k][:2]]
                    + list(r["tip_err"][:2]) + [r["wall_s"], ratio, r["pss"], r["device"], r["t_end"] if st else ""])
    md += [""] + notes + ([""] if notes else [])
    md += ["Errors: mean relative error of the front in %, the largest in brackets (for a stopped run: the points it "
           "reached). The issue's series at all 15 measured times (issue 2 asks <= 5 %; the CI test's bound is 10.2 %, "
           "DualSPHysics' own case); the other series at their times with Z <= 4. K&O's MPS is a computation of the "
           "same instant release, not a measurement: it says how far a run is from another solver of the same "
           "idealised problem. Wall time / DBC's: over the wall time of DBC's run with the scene's settings at the same "
           "dp on the same device, the runs made one at a time; '–' where either run was stopped or DBC's was not "
           "made. Series: the issue's is Koshizuka & Oka's (1996) measured front as DualSPHysics ships it; "
           "M&M: Martin & Moyce (1952), column width a (validation/data/README.md). Front: the scene's line probe "
           "3 cm above the bed (the CI test's); tip: the furthest fluid particle with at least 3 fluid neighbours "
           "within 2 dp, in the lowest 0.1 m.", ""]
    # the table's ranges, per module over its complete runs, for a reader's first look
    summary = ["Over the complete runs of each module with the scene's settings (no variant; wall times against DBC's on the same device):", ""]
    for m in ORDER:
        done = [r for r in runs if r["module"] == m and not r["info"]["stopped"]]
        if not done:
            continue
        e = [r["err"]["dsph"][0] for r in done]
        p = [r["err"]["mps"][0] for r in done]
        px = [r["err"]["mps"][1] for r in done]
        w = [r["wall_s"] / dbc_wall[(r["device"], r["N"])] for r in done if (r["device"], r["N"]) in dbc_wall]
        stops = [f"1/{r['N']} ({r['t_end']:.2f} s)" for r in runs if r["module"] == m and r["info"]["stopped"]]
        summary.append(f"- {m}: {min(e):.1f}-{max(e):.1f} % against the issue's series at dp 1/{min(r['N'] for r in done)}"
                       f"-1/{max(r['N'] for r in done)} m; mean {min(p):.1f}-{max(p):.1f} % (largest point {max(px):.1f} %) "
                       f"from the MPS front" + (f"; wall time {min(w):.2f}-{max(w):.2f}x DBC's" if w and m != "dbc" else "")
                       + (f"; stopped by the watchdog at dp {', '.join(stops)}" if stops else "") + ".")
    md = summary + [""] + md

    fig, axes = plt.subplots(1, len(devices) + 1, figsize=(5.2 * (len(devices) + 1), 4.6))
    colours = {m: f"C{i}" for i, m in enumerate(ORDER)}
    for ax, dev in zip(axes, devices):
        for m in ORDER:
            pts = [(r["wall_s"], r["err"]["dsph"][0], r["N"]) for r in runs
                   if r["device"] == dev and r["module"] == m and not r["info"]["stopped"]]
            if not pts:
                continue
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color=colours[m], label=m)
            for w, e, n in pts:
                ax.annotate(f"1/{n}", (w, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.axhline(5.0, color="k", ls="--", lw=1)
        ax.text(0.02, 5.2, "issue 2: 5 %", fontsize=7, transform=ax.get_yaxis_transform())
        ax.set_xscale("log")
        ax.set_ylim(0, 12)
        ax.set_xlabel("wall seconds of the run")
        ax.set_ylabel("front vs the issue's series, MRE (%)")
        ax.set_title(f"accuracy and its cost: {dev} (complete runs, scene's settings)", fontsize=9)
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=7)
    ax = axes[-1]
    marks = {"dsph": "ks", "ko": "k^", "mm1": "bo", "mm2": "rd", "mps": "kx"}
    for key in ("dsph", "ko", "mm1", "mm2", "mps"):
        T, Z = S[key]
        ax.plot(T, Z, marks[key], mfc="none", ms=5, label=kc.SERIES[key][1])
    finest = {}
    for r in runs:
        if not r["info"]["stopped"] and r["N"] >= finest.get(r["module"], (0, None))[0]:
            finest[r["module"]] = (r["N"], r)
    for m in ORDER:
        if m in finest:
            n, r = finest[m]
            ax.plot(*r["front"], color=colours[m], lw=1, label=f"{m}, dp 1/{n} m")
    ax.axhline(kc.END_WALL_Z, color="0.6", ls=":", lw=1)
    ax.set_xlim(0, 3.6)
    ax.set_ylim(1, 4.5)
    ax.set_xlabel("T = t sqrt(2g/L)")
    ax.set_ylabel("Z = x / L")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6)
    ax.set_title("fronts: each module at its finest complete dp", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "ko_front.png"), dpi=130)
    with open(os.path.join(a.out, "ko_front.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(a.out, "ko_front.csv"), "w", newline="") as f:
        f.write("# validation/scripts/ko_front_report.py: the Koshizuka & Oka front per wall module; errors in %\n")
        w = csv.writer(f)
        w.writerow(["module", "N", "dp_m", "particles", "steps", "stepping", "mre_issue", "max_issue", "mre_ko_pysph",
                    "max_ko_pysph", "mre_mm_1p125in", "max_mm_1p125in", "mre_mm_2p25in", "max_mm_2p25in", "mre_mps",
                    "max_mps", "tip_mre_issue", "tip_max_issue", "wall_s", "wall_over_dbc", "particle_steps_per_s",
                    "device", "stopped_at_s"])
        for r in rows:
            w.writerow([v if isinstance(v, (str, int)) else ("" if v != v else f"{v:.4g}") for v in r])
    print("\n".join(md))
    return 0


if __name__ == "__main__":
    sys.exit(main())
