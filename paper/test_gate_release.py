#!/usr/bin/env python3
"""Checks paper/gate_release.py's split of a tip's lag on made-up runs whose answer is known.

    python3 paper/test_gate_release.py

A base run releases gel at a steady rate and its tip follows the released volume. Against it:
  late   the same run 0.2 s later (the gate holds the gel back): the whole lag is the release's;
  brake  the same release, the tip 10 % shorter at every released volume: the whole lag is the
         channel's, none the release's.
The brake run is also written as resumed from a checkpoint at step 6 of 10 with 2 s of wall time
in the resumed part: its wall time must read as the whole run's estimate, 5 s, marked estimated.
Exits 1 with the differences if the script's table says otherwise (ctest
paper.gate_release_splits_a_delay_and_a_brake).
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
N_FLUID, DP = 1000, 0.01
FILL = N_FLUID * DP ** 3


def write_run(root, name, t, passed_fraction, tip, resumed=None):
    d = os.path.join(root, name)
    os.makedirs(os.path.join(d, "probes"))
    summary = {"particles": {"fluid": N_FLUID}, "dp_m": DP, "wall_seconds": 1.0, "steps": 10, "device": "synthetic"}
    if resumed:  # (step resumed from, wall seconds of the resumed part)
        summary.update(resumed_from_step=resumed[0], resumed_from_time_s=0.5, wall_seconds=resumed[1])
    json.dump(summary, open(os.path.join(d, "summary.json"), "w"))
    for fname, col, v in (("passed_gate", "volume_m3", passed_fraction * FILL), ("tip", "tip_x_m", tip)):
        with open(os.path.join(d, "probes", fname + ".csv"), "w") as f:
            f.write(f"time_s,{col}\n")
            for a, b in zip(t, v):
                f.write(f"{a:.6f},{b:.9g}\n")


def main():
    t = np.linspace(0, 3, 601)
    frac = lambda s: np.clip(0.3 * s, 0, 1)  # noqa: E731: steady release, 30 % a second
    tip_of = lambda f: 0.34 + 1.0 * f  # noqa: E731: the base run's tip at a released fraction
    with tempfile.TemporaryDirectory() as root:
        write_run(root, "best_dbc", t, frac(t), tip_of(frac(t)))
        write_run(root, "late", t, frac(t - 0.2), tip_of(frac(t - 0.2)))
        write_run(root, "brake", t, frac(t), 0.34 + 0.9 * (tip_of(frac(t)) - 0.34), resumed=(6, 2.0))
        out = os.path.join(root, "out")
        subprocess.run([sys.executable, os.path.join(HERE, "gate_release.py"), "--runs", root, "--out", out,
                        "--runs-list", "best_dbc", "late", "brake"], check=True, stdout=subprocess.DEVNULL)
        rows = {r["run"]: r for r in csv.DictReader(open(os.path.join(out, "gate_release.csv")))}
    bad = []
    for run, want, estimated in (("late", 1.0, "0"), ("brake", 5.0, "1")):
        if abs(float(rows[run]["wall_s"]) - want) > 1e-9 or rows[run]["wall_estimated"] != estimated:
            bad.append(f"{run}: wall {rows[run]['wall_s']} s (estimated {rows[run]['wall_estimated']}), "
                       f"expected {want} s ({estimated})")
    for time in (1.0, 2.0, 3.0):
        g = lambda run, k: float(rows[run][f"{k}_{time:g}s_m"])  # noqa: E731
        lag_late = tip_of(frac(time - 0.2)) - tip_of(frac(time))
        lag_brake = -0.1 * (tip_of(frac(time)) - 0.34)
        for run, k, want in (("late", "lag", lag_late), ("late", "release", lag_late), ("late", "channel", 0.0),
                             ("brake", "lag", lag_brake), ("brake", "release", 0.0), ("brake", "channel", lag_brake)):
            if abs(g(run, k) - want) > 2e-3:  # m; the probes' 5 ms sampling
                bad.append(f"{run} {k} at {time:g} s: {g(run, k):.4f} m, expected {want:.4f} m")
    print("\n".join(bad) if bad else "gate_release: a delay goes to the release, a brake to the channel")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
