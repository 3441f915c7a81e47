#!/usr/bin/env bash
# Regenerate session 36's report on the Koshizuka & Oka front in context
# (validation/results/cpu-2026-12-25-s36/ko_context.md, .csv, _front.png) from the runs committed
# beside it and in validation/results/gpu-2026-12-25-s36/runs. Nothing is simulated.
#
#   bash validation/scripts/ko_context_figures.sh [OUT]    (default: in place)
#
# `ctest -R validation.ko_context_report_regenerates` writes into a scratch OUT and checks that the
# committed .md and .csv come back to the byte. PYTHON: an interpreter with numpy and matplotlib
# (default: the first of /usr/bin/python3 and python3 that has them).
set -euo pipefail
OUT=${1:-}
case $OUT in "" | /*) ;; *) OUT=$PWD/$OUT ;; esac  # a relative OUT is the caller's
cd "$(dirname "$0")/../.."
C=validation/results/cpu-2026-12-25-s36/runs
G=validation/results/gpu-2026-12-25-s36/runs
OUT=${OUT:-validation/results/cpu-2026-12-25-s36}
py=
for c in ${PYTHON:-} /usr/bin/python3 python3; do
  "$c" -c 'import numpy, matplotlib' 2> /dev/null && { py=$c; break; }
done
[ -n "$py" ] || { echo "ko_context_figures.sh: no python with numpy and matplotlib (set PYTHON)" >&2; exit 2; }
"$py" validation/scripts/ko_context_report.py --out "$OUT" \
  $C/L1_dbc $C/L1_dbc_dp100 $G/L1_dbc_dp200 $G/L1_dbc_dp400 $G/L1_dbc_dp800 $G/L1_dbc_filter_dp800 $G/L1_dbc_symplectic_dp800 \
  $C/L1_mdbc $G/L1_mdbc_dp200 $G/L1_mdbc_dp400 $G/L1_mdbc_dp800 \
  $C/lab146_lam_mdbc $C/lab146_lam_mdbc_dp100 $G/lab146_lam_mdbc_dp200 $G/lab146_lam_mdbc_dp400 $G/lab146_lam_mdbc_dp800 \
  $C/lab146_sps_mdbc $G/lab146_sps_mdbc_dp400 \
  $C/mm57_lam_mdbc $C/mm57_lam_mdbc_dp100 $G/mm57_lam_mdbc_dp400 $G/mm57_lam_mdbc_dp800 \
  $C/mm57_sps_mdbc $G/mm57_sps_mdbc_dp400 $C/L1_dbc_g95 > /dev/null
