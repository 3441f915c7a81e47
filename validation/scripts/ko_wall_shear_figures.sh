#!/usr/bin/env bash
# Regenerate session 38's wall-shear table (validation/results/gpu-2026-12-25-s38/ko_wall_shear.md,
# .csv): the Koshizuka & Oka front with and without physics.wall_shear = "log-law", paired at the
# same dp behind the same module on the same device. Nothing is simulated. The runs:
#   validation/results/cpu-2026-12-25-s38/runs   this project's 2-core CPU machine (2 threads),
#       L/50 and L/100 with the model; their partners without it are session 37's
#       (validation/results/cpu-2026-12-25-s37/runs, the same machine), but for dbc_bf0_dp50
#   validation/results/gpu-2026-12-25-s38/runs   one NVIDIA H200 call (call.sh, the third), L/200
#       and L/400 both ways
#   validation/results/gpu-2026-12-25-s38/runs_7bc0f78   L/800 with the model, made by the
#       session's first version of the model (commit 7bc0f78: a partly wetted patch passed on its
#       whole stress above S = 0.1, so these runs had more friction than the model has now);
#       partners: session 37's H200 runs (validation/results/gpu-2026-12-25-s37/runs)
#
#   bash validation/scripts/ko_wall_shear_figures.sh [OUT]    (default: validation/results/gpu-2026-12-25-s38)
#
# `ctest -R validation.ko_wall_shear_report_regenerates` checks that the committed .md and .csv come
# back to the byte. PYTHON: an interpreter with numpy (default: /usr/bin/python3 or python3).
set -euo pipefail
OUT=${1:-}
case $OUT in "" | /*) ;; *) OUT=$PWD/$OUT ;; esac  # a relative OUT is the caller's
cd "$(dirname "$0")/../.."
C=validation/results/cpu-2026-12-25-s38/runs
C7=validation/results/cpu-2026-12-25-s37/runs
G=validation/results/gpu-2026-12-25-s38/runs
G1=validation/results/gpu-2026-12-25-s38/runs_7bc0f78
G7=validation/results/gpu-2026-12-25-s37/runs
OUT=${OUT:-validation/results/gpu-2026-12-25-s38}
py=
for c in ${PYTHON:-} /usr/bin/python3 python3; do
  "$c" -c 'import numpy, matplotlib' 2> /dev/null && { py=$c; break; }
done
[ -n "$py" ] || { echo "ko_wall_shear_figures.sh: no python with numpy and matplotlib (set PYTHON)" >&2; exit 2; }
args=()
for m in dbc mdbc ghost; do args+=("$m L/50=$C/${m}_loglaw_dp50,$C7/${m}_dp50"); done
args+=("dbc L/50, lab Re=$C/dbc_loglaw_lab_dp50,$C7/dbc_dp50" "mdbc L/50, lab Re=$C/mdbc_loglaw_lab_dp50,$C7/mdbc_dp50")
args+=("dbc L/50, no AV wall pairs=$C/dbc_loglaw_bf0_dp50,$C/dbc_bf0_dp50")
for m in dbc mdbc; do args+=("$m L/100=$C/${m}_loglaw_dp100,$C7/${m}_dp100"); done
# L/200 and L/400: the third call's runs of the present model where they exist, else the first
# version's (the table says which)
for n in 200 400; do
  for m in dbc mdbc ghost; do
    if [ -d "$G/${m}_loglaw_dp$n" ]; then args+=("$m L/$n=$G/${m}_loglaw_dp$n,$G/${m}_dp$n")
    else args+=("$m L/$n (7bc0f78)=$G1/${m}_loglaw_dp$n,$G1/${m}_dp$n"); fi
  done
done
for m in dbc mdbc; do args+=("$m L/400, lab Re (7bc0f78)=$G1/${m}_loglaw_lab_dp400,$G1/${m}_dp400"); done
for m in mdbc ghost; do args+=("$m L/800 (7bc0f78)=$G1/${m}_loglaw_dp800,$G7/${m}_dp800"); done
"$py" validation/scripts/ko_wall_shear_report.py --out "$OUT" "${args[@]}" > /dev/null
