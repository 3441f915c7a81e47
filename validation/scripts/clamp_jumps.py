#!/usr/bin/env python3
"""Fluid particles that jump between consecutive snapshots by far more than their velocity
explains (the wall-contact clamp's pushes): for each pair of snapshots, the particle with the
largest jump beyond 1.5 |v| dt, if it exceeds that by more than THRESH metres.

    clamp_jumps.py RUN_DIR [--thresh 1e-4]

RUN_DIR: a `breach run --out` directory whose snapshots were written every step or so
(output.snapshot_interval of about one dt). Reads snapshots/snap_*.h5 (id, code, position, velocity).
"""
import argparse
import glob
import os

import h5py
import numpy as np


def load(path):
    with h5py.File(path, "r") as f:
        order = np.argsort(f["id"][:])
        return (float(f.attrs["time"]), int(f.attrs["step"]), f["position"][:][order],
                f["velocity"][:][order], f["code"][:][order])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run_dir")
    ap.add_argument("--thresh", type=float, default=1e-4)
    a = ap.parse_args()
    files = sorted(glob.glob(os.path.join(a.run_dir, "snapshots", "snap_*.h5")))
    prev = None
    n = 0
    for path in files:
        cur = load(path)
        if prev is not None:
            t0, s0, x0, v0, _ = prev
            t1, s1, x1, _, c1 = cur
            fluid = c1 == 0
            jump = np.linalg.norm(x1 - x0, axis=1)
            jump[~fluid] = 0
            expected = np.linalg.norm(v0, axis=1) * (t1 - t0)
            k = int(np.argmax(jump - 1.5 * expected))
            if jump[k] > 1.5 * expected[k] + a.thresh:
                n += 1
                print(f"t = {t1:.5f} s ({s1 - s0} steps): id {k} moved {jump[k]:.2e} m, |v| dt {expected[k]:.2e} m, "
                      f"from {np.round(x0[k], 4)} to {np.round(x1[k], 4)}")
        prev = cur
    print(f"{n} of {len(files) - 1} snapshot intervals with such a jump")


if __name__ == "__main__":
    main()
