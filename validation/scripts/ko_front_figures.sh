#!/usr/bin/env bash
# Regenerate session 37's measured-series table of the boundary comparison
# (validation/results/boundaries/ko_front.md, .csv, .png) from the runs committed in
# validation/results/cpu-2026-12-25-s37/runs (this project's 2-core CPU machine, 2 threads; the
# variants laminar and alpha0.01 at 0.02 m too) and validation/results/gpu-2026-12-25-s37/runs
# (an NVIDIA H200). Nothing is simulated.
#
#   bash validation/scripts/ko_front_figures.sh [OUT]    (default: in place)
#
# `ctest -R validation.ko_front_report_regenerates` writes into a scratch OUT and checks that the
# committed .md and .csv come back to the byte. To make the table from new runs:
# validation/ko_front.sh. PYTHON: an interpreter with numpy and matplotlib (default: the first
# of /usr/bin/python3 and python3 that has them).
set -euo pipefail
OUT=${1:-}
case $OUT in "" | /*) ;; *) OUT=$PWD/$OUT ;; esac  # a relative OUT is the caller's
cd "$(dirname "$0")/../.."
C=validation/results/cpu-2026-12-25-s37/runs
G=validation/results/gpu-2026-12-25-s37/runs
OUT=${OUT:-validation/results/boundaries}
py=
for c in ${PYTHON:-} /usr/bin/python3 python3; do
  "$c" -c 'import numpy, matplotlib' 2> /dev/null && { py=$c; break; }
done
[ -n "$py" ] || { echo "ko_front_figures.sh: no python with numpy and matplotlib (set PYTHON)" >&2; exit 2; }
args=()
for m in dbc mdbc mdbc_ns mdbc_nsv ghost ghost_fs; do
  for n in 50 100; do args+=("$m:$n=$C/${m}_dp$n"); done
  for n in 200 400 800; do [ -d "$G/${m}_dp$n" ] && args+=("$m:$n=$G/${m}_dp$n"); done
done
# every module at 0.02 m without the artificial viscosity (laminar) and with half of it (alpha 0.01)
for v in laminar alpha0.01; do
  for m in dbc mdbc mdbc_ns mdbc_nsv ghost ghost_fs; do args+=("$m:50:$v=$C/${m}_${v}_dp50"); done
done
# the two runs the watchdog stopped behind mdbc_ns (L/400) and ghost_fs (L/800), again with Symplectic
args+=("mdbc_ns:400:symplectic=$G/mdbc_ns_symplectic_dp400" "ghost_fs:800:symplectic=$G/ghost_fs_symplectic_dp800")
"$py" validation/scripts/ko_front_report.py --out "$OUT" "${args[@]}" > /dev/null
