#!/usr/bin/env python3
"""Sum an Nsight Compute CSV (ncu --csv --metrics gpu__time_duration.sum) by kernel.

Usage: ncu_kernel_table.py NCU.csv [--steps N]

Prints one row per kernel name (template arguments shortened): launches, total
microseconds, share of the total and, with --steps, microseconds per step. Lines before the
CSV header (the program's own output) are skipped.
"""
import argparse
import csv
import io
import re
import sys


def short_name(name: str) -> str:
    """'void breach::for_each_kernel<passes::Gather<breach::Real4>>(int, T1)' -> 'Gather<Real4>'
    (the launched pass, namespaces dropped); other kernels keep their function name."""
    name = re.sub(r"^void\s+", "", name)
    name = re.sub(r"\b(breach|passes|detail|cub|thrust|cuda_cub|core)::", "", name)
    head, lt, rest = name.partition("<")
    if lt and head.endswith("_kernel") and head.startswith("for_each"):
        depth, inner = 1, []
        for ch in rest:
            depth += ch == "<"
            depth -= ch == ">"
            if depth == 0:
                break
            inner.append(ch)
        return "".join(inner).replace(" ", "")[:60]
    return head.split("(")[0][:60]


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("csv")
    ap.add_argument("--steps", type=float, default=0)
    a = ap.parse_args()
    text = open(a.csv, errors="replace").read().splitlines()
    start = next((k for k, line in enumerate(text) if line.startswith('"ID"')), None)
    if start is None:
        print(f"{a.csv}: no ncu CSV header", file=sys.stderr)
        return 1
    rows = csv.DictReader(io.StringIO("\n".join(text[start:])))
    total = {}
    count = {}
    for r in rows:
        if r.get("Metric Name") != "gpu__time_duration.sum":
            continue
        unit = r.get("Metric Unit", "ns")
        v = float(r["Metric Value"].replace(",", ""))
        v *= {"ns": 1e-3, "nsecond": 1e-3, "us": 1.0, "usecond": 1.0, "ms": 1e3, "msecond": 1e3}.get(unit, 1e-3)
        k = short_name(r["Kernel Name"])
        total[k] = total.get(k, 0.0) + v
        count[k] = count.get(k, 0) + 1
    s = sum(total.values())
    print(f"{'kernel':40s} {'launches':>8s} {'us':>10s} {'share':>7s}" + ("  us/step" if a.steps else ""))
    for k in sorted(total, key=total.get, reverse=True):
        line = f"{k:40s} {count[k]:8d} {total[k]:10.1f} {100 * total[k] / s:6.1f}%"
        if a.steps:
            line += f" {total[k] / a.steps:8.2f}"
        print(line)
    print(f"{'total':40s} {sum(count.values()):8d} {s:10.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
