#!/usr/bin/env bash
# Breach: the 3D hydrostatic tank of issue 6 against resolution, per boundary module:
#   bash validation/tank_resolution.sh [BUILD_DIR] [RUNS_DIR]
# The report's tank (cases/hydrostatic3d.toml: 0.2 m of water, Fourtakas diffusion, c0 from
# coefsound) at dp = 10 and 5 mm, with a footprint of 15 x 15 dp instead of 0.3 x 0.3 m so that
# a CPU affords it, to t = 0.5 s (the bed row's error is steady from 0.25 s: hydro_series.py).
# Writes validation/results/boundaries/tank_resolution.md (and .csv), which
# validation/boundaries.sh includes. Runs already complete in RUNS_DIR (default
# runs/tank_resolution) are kept. Environment:
#   TANK_RUNS  "module:dp_mm ..." (default: every module at 10 mm; mdbc and ghost also at 5 mm;
#              the 5 mm runs first, the longest start first)
#   JOBS       runs side by side, each with OMP_NUM_THREADS=1 (default: the number of cores,
#              at most 2); BACKEND=cuda runs them one at a time on the GPU.
# On this project's 2-core CPU machine the default set takes about an hour (10 mm: ~7 min a
# run, 5 mm: ~35 min a run, two at a time).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}/breach
R=${2:-runs/tank_resolution}
BACKEND=${BACKEND:-cpu}
OUT=validation/results/boundaries
TANK_RUNS=${TANK_RUNS:-"mdbc:5 ghost:5 dbc:10 mdbc:10 mdbc_ns:10 mdbc_nsv:10 ghost:10 ghost_fs:10"}
JOBS=${JOBS:-$(( $(nproc) < 2 ? $(nproc) : 2 ))}
[ "$BACKEND" = cuda ] && JOBS=1
mkdir -p "$R" "$OUT"
one() {  # module dp_mm
  local m=$1 mm=$2 name="$R/$1_$2mm"
  if [ -f "$name/summary.json" ] && ${PYTHON:-python3} -c "import json,sys; sys.exit(0 if json.load(open('$name/summary.json'))['completed'] else 1)"; then
    echo "== $m $mm mm: done already"; return; fi
  local dp half
  dp=$(${PYTHON:-python3} -c "print($mm/1000)"); half=$(${PYTHON:-python3} -c "print(15*$mm/1000)")
  source validation/module_sets.sh && module_sets "$m"
  echo "== $m $mm mm"
  rm -rf "$name"
  OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} "$B" run cases/hydrostatic3d.toml --backend "$BACKEND" --out "$name" \
    --set run.dp="$dp" --set "wall.0.max=[$half,$half,0.3]" --set "fluid.0.max=[$half,$half,0.2]" \
    --set run.t_end=0.5 --set output.snapshot_interval=0.125 "${MODULE_SETS[@]}" > "$name.log" 2>&1 \
    || { echo "== $m $mm mm FAILED (log: $name.log)"; tail -n 5 "$name.log"; return 1; }
}
export -f one; export B R BACKEND PYTHON
printf '%s\n' $TANK_RUNS | tr ':' ' ' | xargs -P "$JOBS" -L 1 bash -c 'one "$@"' _
${PYTHON:-python3} validation/scripts/tank_resolution.py --out "$OUT" \
  $(for r in $TANK_RUNS; do printf '%s ' "$r=$R/${r%%:*}_${r##*:}mm"; done)
