#!/usr/bin/env python3
"""Read one Breach snapshot (snap_NNNNN.h5) into numpy arrays.

    from read_snapshot import load
    s = load("runs/dambreak/snapshots/snap_00010.h5")
    s["position"]        # (N, 3) float32, m
    s["time"], s["step"]  # file attributes: float (s), int

    python3 read_snapshot.py snap_00010.h5     # prints a summary

Datasets: position (N x 3, m), velocity (N x 3, m/s), density (N, kg/m^3), pressure (N, Pa),
code (N, int32: 0 fluid, 1 fixed wall, 2+b body b, -1 out), id (N, uint32).
Needs h5py and numpy (Debian: python3-h5py).
"""
import sys

import h5py
import numpy as np


def load(path):
    """Return a dict: every dataset as a numpy array, plus 'time' and 'step' (attributes)
    and 'units' (dataset name -> units string, where the dataset has one)."""
    out = {}
    units = {}
    with h5py.File(path, "r") as f:
        for name, ds in f.items():
            if not isinstance(ds, h5py.Dataset):
                continue
            out[name] = ds[()]
            if "units" in ds.attrs:
                u = ds.attrs["units"]
                units[name] = u.decode() if isinstance(u, bytes) else str(u)
        out["time"] = float(f.attrs["time"])
        out["step"] = int(f.attrs["step"])
    out["units"] = units
    return out


def summary(s):
    n = len(s["id"]) if "id" in s else 0
    lines = [f"time = {s['time']:.9g} s, step = {s['step']}, {n} particles"]
    if "code" in s and n:
        codes, counts = np.unique(s["code"], return_counts=True)
        names = {0: "fluid", 1: "fixed wall", -1: "out"}
        parts = [f"{names.get(int(c), f'body {int(c) - 2}')}: {k}" for c, k in zip(codes, counts)]
        lines.append("codes: " + ", ".join(parts))
    for name in ("position", "velocity", "density", "pressure"):
        if name not in s or not n:
            continue
        a = np.asarray(s[name], dtype=np.float64)
        u = s["units"].get(name, "")
        if a.ndim == 2:
            lo, hi = a.min(axis=0), a.max(axis=0)
            rng = ", ".join(f"[{l:.6g}, {h:.6g}]" for l, h in zip(lo, hi))
            lines.append(f"{name} ({u}): {a.shape[0]} x {a.shape[1]}, per component {rng}")
        else:
            lines.append(f"{name} ({u}): min {a.min():.6g}, mean {a.mean():.6g}, max {a.max():.6g}")
        bad = int(np.count_nonzero(~np.isfinite(a)))
        if bad:
            lines.append(f"  WARNING: {bad} non-finite value(s) in {name}")
    if "velocity" in s and "code" in s and n:
        fluid = np.asarray(s["code"]) == 0
        if fluid.any():
            speed = np.linalg.norm(np.asarray(s["velocity"], dtype=np.float64)[fluid], axis=1)
            lines.append(f"fluid speed (m/s): mean {speed.mean():.6g}, max {speed.max():.6g}")
    return "\n".join(lines)


def main(argv):
    if len(argv) != 2:
        print(f"usage: {argv[0]} snap_NNNNN.h5", file=sys.stderr)
        return 2
    print(argv[1])
    print(summary(load(argv[1])))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
