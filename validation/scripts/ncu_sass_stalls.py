#!/usr/bin/env python3
"""Where a kernel's warps wait, from Nsight Compute's SASS source page
(`ncu -i REP --page source --csv --print-source sass`, as .ci/device-kernel-sweep SOURCE=1
writes it; .csv or .csv.gz).

Usage: ncu_sass_stalls.py SASS.csv[.gz]

Prints the stall samples and executed warp instructions of the whole kernel and of its
reduction region (the first run of executed SHFL instructions: the lanes' reductions, with
the mask checks and loops the compiler puts around each shuffle), and the ten instructions with
the most samples.
"""
import csv
import gzip
import io
import sys


def main() -> int:
    path = sys.argv[1]
    raw = gzip.open(path, "rt", errors="replace").read() if path.endswith(".gz") else open(path, errors="replace").read()
    rows = list(csv.reader(io.StringIO(raw)))
    start = next(k for k, r in enumerate(rows) if r and r[0] == "Address")
    hdr, data = rows[start], [r for r in rows[start + 1:] if len(r) > 3]
    isrc = hdr.index("Source")
    ism = hdr.index("Warp Stall Sampling (All Samples)")
    iex = hdr.index("Instructions Executed")
    num = lambda r, i: int(float(r[i] or 0))
    tot_s = sum(num(r, ism) for r in data)
    tot_e = sum(num(r, iex) for r in data)
    print(f"{len(data)} SASS instructions, {tot_s} stall samples, {tot_e} warp instructions executed")
    # The reductions: the first run of executed SHFL instructions no more than 20 apart (the
    # compiler's slow paths for divergent warps sit at the kernel's end and do not count).
    shfl = [k for k, r in enumerate(data) if "SHFL" in r[isrc] and num(r, iex) > 0]
    if shfl:
        a = b = shfl[0]
        for k in shfl[1:]:
            if k - b > 20:
                break
            b = k
        s = sum(num(r, ism) for r in data[a:b + 1])
        e = sum(num(r, iex) for r in data[a:b + 1])
        n = sum(1 for k in shfl if a <= k <= b)
        print(f"reduction region (instructions {a}-{b}, {n} SHFL): {s / tot_s:.1%} of the samples, {e / tot_e:.1%} of the instructions")
    print("most sampled instructions:")
    for k in sorted(range(len(data)), key=lambda k: -num(data[k], ism))[:10]:
        r = data[k]
        print(f"  {k:5d} {num(r, ism) / tot_s:6.1%}  {r[isrc].strip()[:80]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
