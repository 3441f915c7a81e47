#!/usr/bin/env bash
# Breach: the gate release study in 2D (cases/gate2d_carbopol_study.toml), on a CPU.
#   bash paper/gate_release_2d.sh [BUILD_DIR] [RUNS_DIR]
# Runs the study's best setting behind each module in MODULES (default "dbc mdbc") at each dp
# in DPS (default "0.006 0.004 0.003" m; about 0.5, 1.5 and 3 min per run on 2 CPU cores), into
# RUNS_DIR/dp<mm>mm/best_<module> (runs with a summary.json are kept), then writes each dp's
# paper/gate_release.py report there and paper/gate_resolution.py's across them into OUT
# (default paper/results/gate-release-cpu-2d). Environment: BREACH, BACKEND (default cpu),
# MODULES, DPS, OUT, PYTHON.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BREACH:-${1:-build}/breach}
R=${2:-runs/gate_release_2d}
OUT=${OUT:-paper/results/gate-release-cpu-2d}
py=${PYTHON:-python3}
source validation/module_sets.sh
dirs=()
for dp in ${DPS:-0.006 0.004 0.003}; do
  d=$R/dp$($py -c "print(f'{1000 * $dp:g}'.replace('.', 'p'))")mm
  names=()
  for m in ${MODULES:-dbc mdbc}; do
    module_sets "$m"
    names+=(best_$m)
    [ -f "$d/best_$m/summary.json" ] && { echo "== $d/best_$m: done already"; continue; }
    echo "== $d/best_$m"
    mkdir -p "$d"
    "$B" run cases/gate2d_carbopol_study.toml --backend "${BACKEND:-cpu}" --out "$d/best_$m" \
      --set run.dp="$dp" --set output.snapshot_interval=0 "${MODULE_SETS[@]}" > "$d/best_$m.log" 2>&1
    tail -n 1 "$d/best_$m.log"
  done
  $py paper/gate_release.py --runs "$d" --out "$d" --runs-list "${names[@]}" > /dev/null
  dirs+=("$d")
done
$py paper/gate_resolution.py --out "$OUT" "${dirs[@]}"
