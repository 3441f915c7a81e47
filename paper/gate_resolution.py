#!/usr/bin/env python3
"""The gate release study at several resolutions: which module's answer has converged.

    python3 paper/gate_resolution.py --out OUT_DIR DIR [DIR ...]

Each DIR holds a gate_release.csv (paper/gate_release.py). For each run name (best_dbc,
best_mdbc, best_ghost, walls_rest_dbc) the script tabulates, against dp, the gel passed under
the gate at 0.5 s and 1 s (fractions of the fill), the tip at 1 s and 3 s, and the tip's lead
of DBC over the run at 3 s, and draws them (OUT/gate_resolution.md, OUT/gate_resolution.png).
A quantity that no longer moves as dp shrinks has converged; one that still moves has not.
What accuracy costs: each run's tip at 3 s against that of the finest run of --reference
(default best_mdbc; a self-convergence reference, not a measurement), against its wall time,
in the table's "vs ref" column and the figure's last panel, which shows only the runs made on
the reference run's device (wall times compare only there).
Needs matplotlib.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ORDER = ("best_dbc", "best_mdbc", "best_ghost", "walls_rest_dbc")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--reference", default="best_mdbc",
                    help="the run whose finest dp is the reference tip at 3 s (default best_mdbc)")
    ap.add_argument("dirs", nargs="+")
    a = ap.parse_args()
    rows = []
    for d in a.dirs:
        for r in csv.DictReader(open(os.path.join(d, "gate_release.csv"))):
            r["dir"] = d
            r.setdefault("device", "?")
            rows.append(r)
    runs = [n for n in ORDER if any(r["run"] == n for r in rows)]
    runs += sorted({r["run"] for r in rows} - set(runs))
    label = {r["run"]: r["label"] for r in rows}
    os.makedirs(a.out, exist_ok=True)
    # The finest dp of the reference run; of two folders with the same dp, the first named.
    ref_rows = sorted((r for r in rows if r["run"] == a.reference), key=lambda r: float(r["dp_m"]))
    ref = (float(ref_rows[0]["tip_3s_m"]), float(ref_rows[0]["dp_m"])) if ref_rows else None
    err = lambda r: 100 * abs(float(r["tip_3s_m"]) - ref[0]) / ref[0] if ref else float("nan")  # noqa: E731
    ref_name = f"{label.get(a.reference, a.reference)} at {1000 * ref[1]:g} mm" if ref else "none"
    md = ["# The gate release study against resolution", "",
          "Made by `python3 paper/gate_resolution.py --out OUT " + " ".join(a.dirs) + "` from each folder's "
          "gate_release.csv. passed: gel past the gate's downstream face, fraction of the fill; tip: the leading "
          "edge, m from the back wall; lag: the tip's distance behind DBC's at the same dp, mm; "
          f"vs ref: the tip at 3 s against {ref_name}'s (a self-convergence reference, not a measurement).", "",
          "| run | dp (mm) | passed 0.5 s | passed 1 s | tip 1 s (m) | tip 3 s (m) | lag 3 s (mm) | wall s | "
          "device | vs ref (%) | folder |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    # A run resumed from a checkpoint: its wall time is estimated (paper/gate_release.py, run_wall_s).
    est = lambda r: "≈" if r.get("wall_estimated", "0") == "1" else ""  # noqa: E731
    wall = lambda r: "–" if float(r["wall_s"]) != float(r["wall_s"]) else f"{float(r['wall_s']):.1f}"  # noqa: E731
    fig, ax = plt.subplots(1, 4, figsize=(18, 4.2))
    for n in runs:
        rs = sorted((r for r in rows if r["run"] == n), key=lambda r: -float(r["dp_m"]))
        for r in rs:
            md.append(f"| {label[n]} | {1000 * float(r['dp_m']):g} | {float(r['passed_0.5s']):.3f} | "
                      f"{float(r['passed_1s']):.3f} | {float(r['tip_1s_m']):.3f} | {float(r['tip_3s_m']):.3f} | "
                      f"{1000 * float(r['lag_3s_m']):.0f} | {est(r)}{wall(r)} | {r['device']} | {err(r):.1f} | {r['dir']} |")
        dp = [1000 * float(r["dp_m"]) for r in rs]
        ls = "--" if n.startswith("walls_rest") else "-"
        for k, key in enumerate(("passed_0.5s", "passed_1s", "tip_3s_m")):
            ax[k].plot(dp, [float(r[key]) for r in rs], ls + "o", label=label[n])
        same = [r for r in rs if ref_rows and r["device"] == ref_rows[0]["device"]]
        ax[3].plot([float(r["wall_s"]) for r in same], [err(r) for r in same], ls + "o", label=label[n])
        for r in same:
            ax[3].annotate(f"{1000 * float(r['dp_m']):g}", (float(r["wall_s"]), err(r)), fontsize=7,
                           textcoords="offset points", xytext=(3, 3))
    for k, t in enumerate(("gel past the gate at 0.5 s (fraction)", "gel past the gate at 1 s (fraction)",
                           "tip at 3 s (m from the back wall)")):
        ax[k].set_xscale("log")
        dps = sorted({1000 * float(r["dp_m"]) for r in rows})
        ax[k].set_xticks(dps, [f"{v:g}" for v in dps])
        ax[k].minorticks_off()
        ax[k].set_xlabel("dp (mm)")
        ax[k].set_title(t)
        ax[k].invert_xaxis()
    ax[3].set_xscale("log")
    ax[3].set_xlabel("wall time of the run (s; labels: dp in mm)")
    ax[3].set_title(f"tip at 3 s against {ref_name} (%)\nwall time on {ref_rows[0]['device'] if ref_rows else '?'}",
                    fontsize=9)
    ax[2].legend()
    fig.suptitle("the gate release study against resolution (finer to the right)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "gate_resolution.png"), dpi=120)
    if any(est(r) for r in rows):
        md += ["", "≈ resumed from a checkpoint: the wall time is the resumed part's seconds per step times all "
               "the run's steps (an estimate of an uninterrupted run's)."]
    md.append("")
    with open(os.path.join(a.out, "gate_resolution.md"), "w") as fh:
        fh.write("\n".join(md))
    print("\n".join(md))


if __name__ == "__main__":
    main()
