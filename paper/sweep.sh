#!/usr/bin/env bash
# Breach: the study's settings sweep (Chadanowicz et al. 2025), with each boundary module.
#   bash paper/sweep.sh [BUILD_DIR] [RUNS_DIR]
# Starts from cases/gate3d_carbopol_study.toml (the study's best setting on the estimated
# geometry) and changes one option at a time, as the study's table of settings did, for each
# module in MODULES (default "dbc mdbc ghost"; validation/module_sets.sh). Runs complete in
# RUNS_DIR (default runs/paper_sweep) are skipped, so an interrupted sweep continues where it
# stopped. Then paper/sweep_report.py writes the table and figures into OUT (default
# paper/results/sweep), and paper/gate_release.py the gate's share of the early flow.
# Environment: BREACH (the executable; default BUILD_DIR/breach), BACKEND (cpu | cuda |
# auto, default auto), DP (default 0.004 m, the paper's; the CPU affords 0.02 in 3 s of
# simulated time per minute of wall time), T_END (default the scene's 3 s), FRONT_Z (the front
# probe's height, default max(1 cm, 1.5 dp)), ROWS (a subset of
# the rows below; walls_rest runs behind DBC only), MODULES, CHECK=1 (only `breach check` every run: what the ctest
# paper_sweep_scenes does), PYTHON.
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BREACH:-${1:-build}/breach}
R=${2:-runs/paper_sweep}
BACKEND=${BACKEND:-auto}
DP=${DP:-0.004}
OUT=${OUT:-paper/results/sweep}
MODULES=${MODULES:-dbc mdbc ghost}
SCENE=cases/gate3d_carbopol_study.toml
# The front probe's line: 1 cm above the bed (the scene's), at least 1.5 dp (FRONT_Z overrides).
FRONT_Z=${FRONT_Z:-$(awk -v dp="$DP" 'BEGIN { z = 1.5 * dp; print (z > 0.01 ? z : 0.01) }')}
source validation/module_sets.sh

# The rows: NAME, then the --set overrides that make it from the best setting. The study's
# own errors (front / sensor 1 / sensor 2, mean relative, against its measurements) are in
# paper/sweep_report.py beside each name.
row_sets() {
  case $1 in
    best) ROW_SETS=() ;;
    fda) ROW_SETS=(--set physics.shear_rate=fda) ;;
    # The same with the rate DualSPHysics' NN fork hands the law from its FDA estimate (its
    # |II_D| where the SPH route has sqrt(II_D); physics.fda_rate, cases/README.md).
    fda_dsph) ROW_SETS=(--set physics.shear_rate=fda --set physics.fda_rate=dualsphysics-nn) ;;
    # DualSPHysics' NN v5.0 with ViscoTreatment 1 computes no apparent viscosity: the law is
    # ignored and the Monaghan term takes alpha from the phase's "visco", which holds K / rho
    # (15.35 / 1000). Breach refuses artificial viscosity with a law, so this row is what the
    # study's run computed: a Newtonian fluid with artificial viscosity alone (paper/README.md).
    artificial) ROW_SETS=(--set 'material.0={name="carbopol", density=1000.0, viscosity=0.0}'
                          --set physics.viscosity=artificial --set physics.artificial_alpha=0.01535) ;;
    cubic) ROW_SETS=(--set physics.kernel=cubic) ;;
    symplectic) ROW_SETS=(--set physics.integrator=symplectic) ;;
    # The best setting with every wall at rest in the viscous terms and the velocity gradient,
    # as DualSPHysics' NN fork v5.0 computes all of the study's runs (physics.wall_viscous_velocity,
    # cases/README.md): the rising gate drags no gel. The study's question about the gate. Only
    # behind walls whose velocity the viscous terms mirror: DBC here (row_modules).
    walls_rest) ROW_SETS=(--set physics.wall_viscous_velocity=rest) ;;
    *) echo "paper/sweep.sh: unknown row '$1'" >&2; exit 2 ;;
  esac
}
# The modules a row runs behind (default all).
row_modules() {
  case $1 in
    walls_rest) echo dbc ;;
    *) echo "$MODULES" ;;
  esac
}
ROWS=${ROWS:-best fda fda_dsph artificial cubic symplectic walls_rest}

status=0
for m in $MODULES; do
  for row in $ROWS; do
    case " $(row_modules "$row") " in *" $m "*) ;; *) continue ;; esac
    name=${row}_$m
    module_sets "$m"
    row_sets "$row"
    common=(--set run.dp="$DP" --set run.checkpoint_interval=0.5 --set output.snapshot_interval=0
            --set "probe.0.start=[0.34,0.15,$FRONT_Z]" --set "probe.0.end=[1.5,0.15,$FRONT_Z]"
            "${MODULE_SETS[@]}" "${ROW_SETS[@]}")
    [ -n "${T_END:-}" ] && common+=(--set run.t_end="$T_END")
    if [ "${CHECK:-0}" = 1 ]; then
      "$B" check "$SCENE" "${common[@]}" > /dev/null || { echo "== $name: check FAILED"; status=1; }
      continue
    fi
    mkdir -p "$R"
    if [ -f "$R/$name/summary.json" ] && ${PYTHON:-python3} -c \
      "import json,sys; sys.exit(0 if json.load(open('$R/$name/summary.json'))['completed'] else 1)"; then
      echo "== $name: done already"; continue
    fi
    echo "== $name"
    rm -f "$R/$name.failed"
    if [ -f "$R/$name/checkpoint.h5" ]; then  # an interrupted run continues from its checkpoint
      "$B" run --resume "$R/$name" --backend "$BACKEND" >> "$R/$name.log" 2>&1 \
        || { echo "== $name FAILED (log: $R/$name.log)"; touch "$R/$name.failed"; status=1; }
    else
      "$B" run "$SCENE" --backend "$BACKEND" --out "$R/$name" "${common[@]}" > "$R/$name.log" 2>&1 \
        || { echo "== $name FAILED (log: $R/$name.log)"; touch "$R/$name.failed"; status=1; }
    fi
    tail -n 2 "$R/$name.log"
  done
done
[ "${CHECK:-0}" = 1 ] && exit $status
${PYTHON:-python3} paper/sweep_report.py --runs "$R" --out "$OUT" --modules $MODULES --rows $ROWS
# The gate's share of the early flow (paper/gate_release.py), from the best rows and walls_rest
# of the runs that have the scene's volume probe (session 34 on).
if [ -f "$R/best_dbc/probes/passed_gate.csv" ]; then
  ${PYTHON:-python3} paper/gate_release.py --runs "$R" --out "$OUT" > /dev/null || status=1
fi
exit $status
