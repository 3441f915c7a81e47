#!/usr/bin/env python3
"""Tables from `breach bench` CSV files (.ci/device-ab, .ci/device-perf): ms per step of each
row per file, each module's cost per step against DBC (dsph_* rows), particle-steps per second
and the cost per particle-step of a scaling series.

    bench_ab_table.py FILE.csv ...            one column per file (ms per step)
    bench_ab_table.py --ratios FILE.csv ...   dsph_*_mdbc and dsph_*_ghost over dsph_* per file
    bench_ab_table.py --scaling FILE.csv      ns per particle-step, against the series' best

A --ratios file may hold only the module rows (e.g. a run with --set physics.boundary_update=
predictor): --dbc FILE.csv names the file whose dsph_107k and dsph_1m rows are the baseline.
Reads the CSV as written (benchmark, particles, steps, wall_s, particle_steps_per_s, ms_per_step, ...).
"""
import argparse
import csv
import os


def read(path):
    with open(path, newline="") as f:
        return {r["benchmark"]: r for r in csv.DictReader(f) if not r.get("error")}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("files", nargs="+")
    ap.add_argument("--ratios", action="store_true")
    ap.add_argument("--scaling", action="store_true")
    ap.add_argument("--dbc", help="file with the DBC baseline rows for --ratios")
    a = ap.parse_args()
    tables = [(os.path.relpath(p), read(p)) for p in a.files]
    if a.scaling:
        for name, t in tables:
            ns = {k: float(r["ms_per_step"]) * 1e6 / int(r["particles"]) for k, r in t.items()}
            best = min(ns.values())
            print(f"{name}")
            for k, r in t.items():
                print(f"  {k:24s} {int(r['particles']):>9d}  {float(r['particle_steps_per_s']):.3g} particle-steps/s"
                      f"  {ns[k]:.2f} ns per particle-step  {ns[k] / best:.3f} x the best")
        return
    if a.ratios:
        base = read(a.dbc) if a.dbc else None
        for name, t in tables:
            b = base or t
            out = []
            for k in sorted(t):
                for res in ("107k", "1m"):
                    ref = f"dsph_{res}"
                    if k.startswith(ref + "_") and ref in b:
                        out.append(f"{k} {float(t[k]['ms_per_step']) / float(b[ref]['ms_per_step']):.3f}x")
            print(f"{name}: " + ", ".join(out))
        return
    rows = []
    for _, t in tables:
        rows += [k for k in t if k not in rows]
    print("ms per step | " + " | ".join(n for n, _ in tables))
    for k in rows:
        print(f"{k} | " + " | ".join(f"{float(t[k]['ms_per_step']):.3f}" if k in t else "-" for _, t in tables))


if __name__ == "__main__":
    main()
