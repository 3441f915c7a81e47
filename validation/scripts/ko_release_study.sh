#!/usr/bin/env bash
# Issue 2: how much the Koshizuka & Oka (1996) front error depends on how the column is released
# and on the wall module, on a CPU (about 8 runs of 30-70 s at dp = 0.02 m on 2 threads).
#
# The measured series (validation/data/KoshizukaOka1996_front_L1m_via_DualSPHysics.csv) comes
# from a laboratory column released by removing a plate whose speed the paper does not give.
# cases/dambreak2d_koshizuka.toml releases the column at once, as DualSPHysics' own validation
# case does; cases/dambreak2d_koshizuka_gate.toml lifts a DBC gate at a constant speed V. This
# runs the instant release with each wall module (dbc, mdbc, ghost) and the gate at
# V = 1.5, 3, 6, 12 and 24 m/s with DBC (at the 1 m column's scale; the lab column was 0.146 m,
# so 3 m/s here is 1.15 m/s there by Froude scaling), then writes the report.
# A sensitivity study of the release, not a calibration: no run here is chosen to fit the data.
#
# Usage: bash validation/scripts/ko_release_study.sh [BUILD_DIR] [RUN_DIR] [OUT_DIR]
#   (defaults build, runs/ko_release, RUN_DIR/report; session 16's report is in
#   validation/results/cpu-2026-12-21/ko_release, session 34's in cpu-2026-12-25/ko_release_mdbc_gate);
#   runs that already have a summary.json are kept. FINE=1 adds the instant release (DBC and
#   mDBC) and the gate at 3 and 6 m/s at dp = 0.01 m (DualSPHysics' own dp; about 5 min each on 2 threads).
#   INSTANT_MODULES (default "dbc mdbc ghost"), GATE_MODULES (the gate's and the walls' module,
#   default dbc), SPEEDS (default "1.5 3 6 12 24"), FINE_INSTANT_MODULES (default "dbc mdbc")
#   and FINE_SPEEDS (default "3 6") choose the runs (session 34: the gate behind mDBC walls).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-runs/ko_release}
out=${3:-$runs/report}
py=${PYTHON:-python3}
mkdir -p "$runs"
run() {  # name scene --set...
  local name=$1 scene=$2; shift 2
  [ -f "$runs/$name/summary.json" ] && return 0
  rm -rf "$runs/$name"
  "$build/breach" run "$scene" --backend cpu --out "$runs/$name" "$@" > "$runs/$name.log" 2>&1
  tail -n 1 "$runs/$name.log"
}
gate() {  # name V --set...: the gate scene lifted at V m/s, stopped 3 m up
  local name=$1 v=$2; shift 2
  run "$name" cases/dambreak2d_koshizuka_gate.toml --set "body.0.motion.0.velocity=[0,0,$v]" \
    --set body.0.motion.0.stop=$($py -c "print(3.0 / $v)") "${passed[@]/#probe.N/probe.1}" "$@"
}
# The water past the gate's downstream face (x = 1.04 m; a volume probe, m^2 per metre),
# probe 1 of the gate scene and probe 2 of the instant one (runs before session 34 lack it).
passed=(--set probe.N.kind=volume --set probe.N.name=passed --set "probe.N.start=[1.05,0.0,-0.1]"
        --set "probe.N.end=[4.1,0.0,6.0]")
labels=()
for b in ${INSTANT_MODULES:-dbc mdbc ghost}; do
  run instant_$b cases/dambreak2d_koshizuka.toml --set physics.boundary=$b "${passed[@]/#probe.N/probe.2}"
  labels+=("$runs/instant_$b:instant release, $b")
done
for b in ${GATE_MODULES:-dbc}; do
  for v in ${SPEEDS:-1.5 3 6 12 24}; do
    gate gate_${v}_$b $v --set physics.boundary=$b
    labels+=("$runs/gate_${v}_$b:gate at $v m/s, $b")
  done
done
if [ "${FINE:-0}" = 1 ]; then
  for b in ${FINE_INSTANT_MODULES:-dbc mdbc}; do
    run instant_${b}_dp10 cases/dambreak2d_koshizuka.toml --set run.dp=0.01 --set physics.boundary=$b \
      "${passed[@]/#probe.N/probe.2}"
    labels+=("$runs/instant_${b}_dp10:instant release, $b, dp 0.01 m")
  done
  for b in ${GATE_MODULES:-dbc}; do
    for v in ${FINE_SPEEDS:-3 6}; do
      gate gate_${v}_${b}_dp10 $v --set run.dp=0.01 --set physics.boundary=$b
      labels+=("$runs/gate_${v}_${b}_dp10:gate at $v m/s, $b, dp 0.01 m")
    done
  done
fi
$py validation/scripts/ko_release_report.py --out "$out" "${labels[@]}"
