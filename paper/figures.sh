#!/usr/bin/env bash
# Breach paper/: regenerate every committed table and figure under paper/results from the runs
# committed beside them (their probes and summaries). Nothing is simulated; about 20 s.
#
#   bash paper/figures.sh [OUT]
#
# OUT (default paper/results, i.e. in place) receives the same tree: OUT/<result>/... with each
# report's .md, .csv and .png. `ctest -R paper.figures` writes into a scratch OUT and checks that
# every committed .md and .csv comes back to the byte (the .png files depend on matplotlib's
# version and are not compared). To make a report from new runs, see paper/README.md: sweep.sh
# and gate_release_2d.sh call the same scripts.
# PYTHON: an interpreter with numpy and matplotlib (default: the first of /usr/bin/python3 and
# python3 that has them).
set -euo pipefail
OUT=${1:-paper/results}
case $OUT in /*) ;; *) [ -n "${1:-}" ] && OUT=$PWD/$OUT ;; esac  # a relative OUT is the caller's
cd "$(dirname "$0")/.."
R=paper/results
py=
for c in ${PYTHON:-} /usr/bin/python3 python3; do
  "$c" -c 'import numpy, matplotlib' 2> /dev/null && { py=$c; break; }
done
[ -n "$py" ] || { echo "paper/figures.sh: no python with numpy and matplotlib (set PYTHON)" >&2; exit 2; }
q() { "$py" "$@" > /dev/null; }

# The study's settings sweep (paper/sweep.sh): at 20 mm on the CPU, at 4 mm on an H100, and
# session 32's first pass on an H200 (fronts only: its runs predate the height-probe fix).
q paper/sweep_report.py --runs "$R/sweep-cpu-dp20mm/runs" --out "$OUT/sweep-cpu-dp20mm"
q paper/sweep_report.py --runs "$R/sweep-gpu-2026-12-24-s33/runs" --out "$OUT/sweep-gpu-2026-12-24-s33"
q paper/sweep_report.py --fronts-only --runs "$R/sweep-gpu-h200-2026-12-24/runs" --out "$OUT/sweep-gpu-h200-2026-12-24"

# The gate's share of the early flow (paper/gate_release.py) and its resolution study
# (paper/gate_resolution.py): 3D at 20 mm on the CPU and at 4-2 mm on an H100.
C=gate-release-cpu-dp20mm
q paper/sweep_report.py --runs "$R/$C/runs" --out "$OUT/$C" --rows best walls_rest
q paper/gate_release.py --runs "$R/$C/runs" --out "$OUT/$C"
G=gate-release-gpu-2026-12-25
for d in dp4mm dp3mm dp2p5mm; do
  q paper/sweep_report.py --runs "$R/$G/$d/runs" --out "$OUT/$G/$d" --rows best walls_rest
  q paper/gate_release.py --runs "$R/$G/$d/runs" --out "$OUT/$G/$d"
done
q paper/sweep_report.py --runs "$R/$G/dp2mm/runs" --out "$OUT/$G/dp2mm" --rows best --modules dbc
q paper/gate_release.py --runs "$R/$G/dp2mm/runs" --out "$OUT/$G/dp2mm" --runs-list best_dbc
q paper/gate_resolution.py --out "$OUT/$G" "$R/$C" "$R/$G/dp4mm" "$R/$G/dp3mm" "$R/$G/dp2p5mm" "$R/$G/dp2mm"

# The same in 2D on the CPU (paper/gate_release_2d.sh keeps its runs beside the reports).
D=gate-release-cpu-2d
for d in dp6mm dp4mm dp3mm dp2mm; do
  q paper/gate_release.py --runs "$R/$D/$d" --out "$OUT/$D/$d" --runs-list best_dbc best_mdbc
done
q paper/gate_release.py --runs "$R/$D/dp1p5mm" --out "$OUT/$D/dp1p5mm" --runs-list best_dbc
q paper/gate_resolution.py --out "$OUT/$D" "$R/$D/dp6mm" "$R/$D/dp4mm" "$R/$D/dp3mm" "$R/$D/dp2mm" "$R/$D/dp1p5mm"
echo "paper/figures.sh: the reports of $R regenerated under $OUT"
