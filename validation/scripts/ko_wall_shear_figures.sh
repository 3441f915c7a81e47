#!/usr/bin/env bash
# Regenerate session 38's wall-shear table (validation/results/gpu-2026-12-25-s38/ko_wall_shear.md,
# .csv): the Koshizuka & Oka front with and without physics.wall_shear = "log-law", paired at the
# same dp behind the same module on the same device. Nothing is simulated. The runs:
#   validation/results/cpu-2026-12-25-s38/runs   this project's 2-core CPU machine (2 threads),
#       L/50 and L/100 with the model; their partners without it are session 37's
#       (validation/results/cpu-2026-12-25-s37/runs, the same machine)
#   validation/results/gpu-2026-12-25-s38/runs   an NVIDIA H200 (call.sh), L/200 and L/400 both
#       ways, L/800 with the model; its partners at L/800 are session 37's H200 runs
#       (validation/results/gpu-2026-12-25-s37/runs) and, for DBC with Symplectic, none (the
#       DBC L/800 run without the model with plain Verlet stopped; see the README)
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
# the L/100 runs with the model shared this machine's two cores with a CUDA build
for m in dbc mdbc; do args+=("$m L/100=$C/${m}_loglaw_dp100,$C7/${m}_dp100,shared"); done
for n in 200 400; do for m in dbc mdbc ghost; do args+=("$m L/$n=$G/${m}_loglaw_dp$n,$G/${m}_dp$n"); done; done
args+=("dbc L/400, lab Re=$G/dbc_loglaw_lab_dp400,$G/dbc_dp400" "mdbc L/400, lab Re=$G/mdbc_loglaw_lab_dp400,$G/mdbc_dp400")
for m in mdbc ghost; do args+=("$m L/800=$G/${m}_loglaw_dp800,$G7/${m}_dp800"); done
"$py" validation/scripts/ko_wall_shear_report.py --out "$OUT" "${args[@]}" > /dev/null
