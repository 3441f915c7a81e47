#!/usr/bin/env python3
"""The cost per step of each boundary module against DBC, from one `.ci/device-boundary-cost`
call (issue 6: mDBC <= 1.3x and ghost <= 1.5x DBC on the 3D dam break, from `breach bench`
and from `breach run` summaries of the same call).

    python3 validation/scripts/boundary_cost_table.py DIR [--bench dsph_107k]

DIR holds bench_rN.csv (`breach bench --csv`) and run_MODULE_dpDP_rN/summary.json. For each
round: the bench row's ms per step per module and its ratio to the DBC row of the same round;
each whole run's wall seconds per step (summary.json: wall_seconds / steps, the flow's own
time steps and list rebuilds) and its ratio to the DBC run of the same round and dp. Then the
median and the largest ratio over the rounds, which is what the limits are held against.
"""
import argparse
import csv
import glob
import json
import os
import re
import statistics

MODULES = ["dbc", "mdbc", "ghost"]
LIMIT = {"mdbc": 1.3, "ghost": 1.5}


def bench_rows(path):
    with open(path) as f:
        return {r["benchmark"]: float(r["ms_per_step"]) for r in csv.DictReader(f) if not r.get("error")}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("dir")
    ap.add_argument("--bench", default="dsph_107k", help="the DBC bench row (the modules' rows add _mdbc, _ghost)")
    a = ap.parse_args()
    gpu = open(os.path.join(a.dir, "gpu.txt")).read().strip().splitlines()[-1] if os.path.exists(
        os.path.join(a.dir, "gpu.txt")) else "?"
    rounds = sorted(int(m.group(1)) for p in glob.glob(os.path.join(a.dir, "bench_r*.csv"))
                    if (m := re.search(r"bench_r(\d+)\.csv$", p)))
    dps = sorted({m.group(1) for p in glob.glob(os.path.join(a.dir, "run_dbc_dp*_r*"))
                  if (m := re.search(r"run_dbc_dp([0-9.]+)_r\d+$", p))})
    print(f"Device: {gpu}. Bench row {a.bench} (300 steps from rest); whole runs of cases/dambreak3d_dsph.toml.\n")
    head = ["round"] + [f"bench {m} ms" for m in MODULES]
    for dp in dps:
        head += [f"run dp {dp} {m} ms/step" for m in MODULES]
    print("| " + " | ".join(head) + " |")
    print("|" + "---|" * len(head))
    ratios = {}
    for r in rounds:
        b = bench_rows(os.path.join(a.dir, f"bench_r{r}.csv"))
        cells = [str(r)]
        base = b.get(a.bench)
        for m in MODULES:
            name = a.bench if m == "dbc" else f"{a.bench}_{m}"
            v = b.get(name)
            if v is None:
                cells.append("-")
                continue
            x = v / base if base else float("nan")
            ratios.setdefault(("bench", m), []).append(x)
            cells.append(f"{v:.3f}" + ("" if m == "dbc" else f" ({x:.2f}x)"))
        for dp in dps:
            per = {}
            for m in MODULES:
                p = os.path.join(a.dir, f"run_{m}_dp{dp}_r{r}", "summary.json")
                if os.path.exists(p):
                    j = json.load(open(p))
                    if j.get("steps"):
                        per[m] = 1e3 * j["wall_seconds"] / j["steps"]
            for m in MODULES:
                if m not in per:
                    cells.append("-")
                    continue
                x = per[m] / per["dbc"] if "dbc" in per else float("nan")
                ratios.setdefault((f"run {dp}", m), []).append(x)
                cells.append(f"{per[m]:.3f}" + ("" if m == "dbc" else f" ({x:.2f}x)"))
        print("| " + " | ".join(cells) + " |")
    print()
    for (src, m), xs in sorted(ratios.items()):
        if m == "dbc":
            continue
        lim = LIMIT.get(m)
        print(f"{src:>12} {m:>5}: median {statistics.median(xs):.3f}x, largest {max(xs):.3f}x over {len(xs)} rounds"
              + (f" (issue 6: <= {lim}x: {'holds' if max(xs) <= lim else 'median only' if statistics.median(xs) <= lim else 'missed'})" if lim else ""))


if __name__ == "__main__":
    main()
