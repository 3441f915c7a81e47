#!/usr/bin/env python3
"""What the wall-shear model changes in the Koshizuka & Oka front: runs with and without it, paired.

    python3 ko_wall_shear_report.py --out DIR LABEL=RUN_WITH,RUN_WITHOUT[,shared] ...

Each pair is two `breach run`s of cases/dambreak2d_koshizuka.toml at the same dp, behind the same
wall module on the same device, one with physics.wall_shear = "log-law" (boundaries/wall_shear)
and one without (validation/ko_front.sh makes both: variants loglaw, loglaw_lab,
loglaw_symplectic). For each pair: the front's mean (largest) relative error against the issue's
series (validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv, at all 15 measured
times: issue 2's metric) with and without the model, the same for the tip probe, the largest
shift of the front between the two runs over the run (m, at the probe times both have, front at
most 3.9 m, before the tank's end wall), and the wall time with the model over the wall time
without (not given for a pair marked `shared`: a run made while the machine did other work). Writes DIR/ko_wall_shear.md and DIR/ko_wall_shear.csv. Needs numpy.
"""
import argparse
import csv
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ko_context_report as kc  # noqa: E402
import ko_front_report as kf  # noqa: E402


def load(path):
    if not os.path.exists(os.path.join(path, "summary.json")):
        sys.exit(f"ko_wall_shear_report.py: {path}: no summary.json")
    with open(os.path.join(path, "summary.json")) as f:
        sm = json.load(f)
    info = kc.run_info(path)
    if info["stopped"]:
        sys.exit(f"ko_wall_shear_report.py: {path}: the run was stopped; pairs compare complete runs")
    front = np.genfromtxt(os.path.join(path, "probes", "front.csv"), delimiter=",", names=True)
    return {"sm": sm, "info": info, "front": kc.probe_TZ(path, "front", info), "tip": kc.probe_TZ(path, "tip", info),
            "x": (front["time_s"], front["front_x_m"])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("pairs", nargs="+", help="LABEL=RUN_WITH,RUN_WITHOUT[,shared]")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    S = kc.load_series()
    md = ["| run | dp (m) | particles | front error, with / without (%) | tip error, with / without (%) | "
          "largest front shift (mm) | wall s, with / without | wall time ratio | device |",
          "|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for item in a.pairs:
        label, paths = item.split("=", 1)
        paths = paths.split(",")
        shared = paths[2:] == ["shared"]  # the machine was shared with other work: no wall-time ratio
        w, wo = (load(p) for p in paths[:2])
        if w["sm"].get("device") != wo["sm"].get("device") or w["info"]["dp"] != wo["info"]["dp"]:
            sys.exit(f"ko_wall_shear_report.py: {label}: the two runs differ in device or dp")
        if "wall_shear:log-law" not in w["sm"].get("active_effects", []) or \
                "wall_shear:log-law" in wo["sm"].get("active_effects", []):
            sys.exit(f"ko_wall_shear_report.py: {label}: the first run must have the model and the second not")
        ef = [kf.mre(S, "dsph", *r["front"])[:2] for r in (w, wo)]
        et = [kf.mre(S, "dsph", *r["tip"])[:2] for r in (w, wo)]
        (t1, x1), (t0, x0) = w["x"], wo["x"]
        # the probes write at the first step past each 5 ms: the run without the model is read at
        # the times of the run with it (linear interpolation, inside its span)
        inside = t1 <= t0[-1]
        t1, x1 = t1[inside], x1[inside]
        x0 = np.interp(t1, t0, x0)
        keep = (x1 <= 3.9) & (x0 <= 3.9)
        shift = x1[keep] - x0[keep]
        k = int(np.argmax(abs(shift)))
        t_shift = t1[keep][k]
        wall = [float(r["sm"]["wall_seconds"]) for r in (w, wo)]
        md.append(f"| {label} | {w['info']['dp']:.5g} | {w['sm']['particles']['total']:,} | "
                  f"{ef[0][0]:.2f} ({ef[0][1]:.1f}) / {ef[1][0]:.2f} ({ef[1][1]:.1f}) | "
                  f"{et[0][0]:.2f} / {et[1][0]:.2f} | {1000 * shift[k]:+.1f} at t = {t_shift:.3f} s | "
                  f"{wall[0]:.1f} / {wall[1]:.1f} | {'– (shared)' if shared else f'{wall[0] / wall[1]:.2f}'} | "
                  f"{w['sm'].get('device', '?')} |")
        rows.append([label, w["info"]["dp"], w["sm"]["particles"]["total"], ef[0][0], ef[0][1], ef[1][0], ef[1][1],
                     et[0][0], et[1][0], shift[k], t_shift, wall[0], wall[1], float("nan") if shared else wall[0] / wall[1],
                     w["sm"].get("device", "?")])
    md += ["", "Front error: the mean relative error of the scene's front probe (3 cm above the bed) against the "
           "issue's series at its 15 times (issue 2 asks <= 5 %), the largest in brackets; tip: the tip probe's mean "
           "relative error. Largest front shift: the front with the model minus the front without it, the largest in "
           "magnitude over the probe times (every 5 ms; the run without the model interpolated to the other's) at which both fronts are at most 3.9 m (before the end wall). "
           "Wall time ratio: with the model over without, on the same machine; '– (shared)' where the run with the "
           "model shared the machine with other work (its wall time is not its own).",
           ""]
    with open(os.path.join(a.out, "ko_wall_shear.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(a.out, "ko_wall_shear.csv"), "w", newline="") as f:
        cw = csv.writer(f, lineterminator="\n")
        cw.writerow(["run", "dp_m", "particles", "front_mre_with_pct", "front_max_with_pct", "front_mre_without_pct",
                     "front_max_without_pct", "tip_mre_with_pct", "tip_mre_without_pct", "largest_shift_m",
                     "largest_shift_time_s", "wall_s_with", "wall_s_without", "wall_ratio", "device"])
        for r in rows:
            cw.writerow([f"{v:.6g}" if isinstance(v, float) else v for v in r])
    print("\n".join(md))


if __name__ == "__main__":
    main()
