#!/usr/bin/env python3
"""Front series of the 3D water gate against a reference series, as CpuGpuRun compares them
(tests/gpu/test_cpu_gpu_agreement.cpp): the relative difference |f - f_ref| / f_ref at each
probe time once the reference front has left the gate (f_ref >= 0.36 m), its worst value and
time, and its mean.

Usage: gate_front_compare.py REF.csv OTHER.csv [OTHER.csv ...]
(front.csv as `breach run` writes it under probes/, or the gate_front_*.csv the test keeps.)
"""
import csv
import sys


def read(path):
    t, v = [], []
    for row in csv.reader(l for l in open(path) if not l.startswith("#")):
        try:
            t.append(float(row[0]))
            v.append(float(row[1]))
        except (ValueError, IndexError):
            pass  # the header
    return t, v


def main() -> int:
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    t_ref, ref = read(sys.argv[1])
    print(f"reference {sys.argv[1]}: {len(ref)} probe times")
    for path in sys.argv[2:]:
        _, other = read(path)
        n = min(len(ref), len(other))
        diffs = [(abs(ref[k] - other[k]) / ref[k], t_ref[k]) for k in range(n) if ref[k] >= 0.36]
        worst, t_worst = max(diffs) if diffs else (0.0, 0.0)
        mean = sum(d for d, _ in diffs) / max(len(diffs), 1)
        lead = sum(1 for k in range(n) if ref[k] >= 0.36 and other[k] > ref[k])
        print(f"{path}: worst {100 * worst:.3f} % at t = {t_worst:.3f} s, mean {100 * mean:.3f} % "
              f"over {len(diffs)} of {n} times; ahead of the reference at {lead} of them")
    return 0


if __name__ == "__main__":
    sys.exit(main())
