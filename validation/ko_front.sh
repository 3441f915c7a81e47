#!/usr/bin/env bash
# Breach: the measured series of the boundary comparison. The Koshizuka & Oka (1996) 2D dam
# break (cases/dambreak2d_koshizuka.toml, issue 2's scene and metric) behind each boundary
# module, at several resolutions, against the measured fronts in validation/data/, with what
# each run cost:
#   bash validation/ko_front.sh [BUILD_DIR] [RUNS_DIR]
# Writes validation/results/boundaries/ko_front.md, .csv and .png (OUT= for another folder),
# which validation/boundaries.sh includes. Runs already complete in RUNS_DIR (default
# runs/ko_front) are kept; a run the watchdog stops (exit 1, summary.json written) is kept and
# reported over the times before its stop. Environment:
#   KO_RUNS  "module:N[:variant] ..." with dp = 1 m / N (default: the six modules of
#            validation/module_sets.sh at N = 50, the CI test's dp = 0.02 m, and 100,
#            DualSPHysics' own 0.01 m). A variant changes one more setting from the scene's:
#            symplectic (physics.integrator), laminar (the laminar viscosity of water in place
#            of the artificial one), alpha0.01 (artificial_alpha 0.01 in place of 0.02),
#            bf0 (the artificial viscosity's wall pairs removed: viscosity_bound_factor 0);
#            with the wall-shear model (physics.wall_shear = "log-law", boundaries/wall_shear):
#            loglaw (at water's nu), loglaw_lab (at the laboratory's Reynolds number: water's nu
#            at L = 0.146 m, Koshizuka & Oka's column, scaled to L = 1 m), loglaw_symplectic
#            (with the Symplectic step), loglaw_bf0 (without the artificial viscosity's wall pairs)
#   RERUN_STOPPED  1: run again the runs the watchdog stopped (after a solver change); by
#            default a stopped run is a result and is kept
#   BACKEND  cpu (default) or cuda; the runs go one at a time, so that their wall times compare
#   OMP_NUM_THREADS  the CPU's threads (the report names them)
#   REPORT   0: the runs only (a device machine without numpy)
# On this project's 2-core CPU machine the default set takes about 25 minutes (N = 50: about
# 30 s a run, N = 100: about 3.5 min a run, 2 threads).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${1:-build}/breach
R=${2:-runs/ko_front}
BACKEND=${BACKEND:-cpu}
OUT=${OUT:-validation/results/boundaries}
PY=${PYTHON:-python3}
DEFAULT_RUNS=""
for n in 50 100; do for m in dbc mdbc mdbc_ns mdbc_nsv ghost ghost_fs; do DEFAULT_RUNS+="$m:$n "; done; done
KO_RUNS=${KO_RUNS:-$DEFAULT_RUNS}
mkdir -p "$R" "$OUT"
source validation/module_sets.sh
variant_sets() {  # the --set arguments of a variant, in VARIANT_SETS
  case $1 in
    "") VARIANT_SETS=() ;;
    symplectic) VARIANT_SETS=(--set physics.integrator=symplectic) ;;
    laminar) VARIANT_SETS=(--set physics.viscosity=laminar) ;;
    alpha0.01) VARIANT_SETS=(--set physics.artificial_alpha=0.01) ;;
    loglaw) VARIANT_SETS=(--set physics.wall_shear=log-law) ;;
    # the laboratory's Reynolds number in the law of the wall: water's nu at L = 0.146 m
    # (Koshizuka & Oka's column) scaled to L = 1 m, nu (1 / 0.146)^1.5 = 1.79e-5 m^2/s
    loglaw_lab) VARIANT_SETS=(--set physics.wall_shear=log-law --set material.0.viscosity=0.01792) ;;
    loglaw_symplectic) VARIANT_SETS=(--set physics.wall_shear=log-law --set physics.integrator=symplectic) ;;
    loglaw_bf0) VARIANT_SETS=(--set physics.wall_shear=log-law --set physics.viscosity_bound_factor=0) ;;
    bf0) VARIANT_SETS=(--set physics.viscosity_bound_factor=0) ;;
    *) echo "ko_front.sh: unknown variant '$1' (symplectic, laminar, alpha0.01, loglaw, loglaw_lab, loglaw_symplectic, loglaw_bf0, bf0)" >&2; exit 2 ;;
  esac
}
args=()
for spec in $KO_RUNS; do
  IFS=: read -r m n v <<< "$spec"
  variant_sets "$v"
  name="$R/${m}${v:+_$v}_dp$n"
  args+=("$m:$n${v:+:$v}=$name")
  if [ -f "$name/summary.json" ]; then
    completed=$($PY -c "import json; print(json.load(open('$name/summary.json'))['completed'])")
    if [ "$completed" = True ] || [ "${RERUN_STOPPED:-0}" != 1 ]; then
      echo "== $spec: done already (completed: $completed)"; continue
    fi
  fi
  module_sets "$m"
  echo "== $spec"
  rm -rf "$name"
  rc=0
  "$B" run cases/dambreak2d_koshizuka.toml --backend "$BACKEND" --out "$name" \
    --set run.dp="$($PY -c "print(repr(1 / $n))")" --set output.snapshot_interval=0 \
    --set 'probe.2={kind="tip", name="tip", start=[0.0,0.0,0.0], end=[4.0,0.0,0.1]}' \
    "${MODULE_SETS[@]}" "${VARIANT_SETS[@]}" > "$name.log" 2>&1 || rc=$?
  # The watchdog's stop (exit 1, with summary.json written) is a result; anything else fails.
  if [ $rc = 1 ] && [ -f "$name/summary.json" ]; then
    echo "   stopped by the watchdog (rc 1), kept: $name.log"
  elif [ $rc != 0 ]; then
    tail -n 5 "$name.log" >&2; exit 1
  fi
  tail -n 1 "$name.log"
done
[ "${REPORT:-1}" = 1 ] && $PY validation/scripts/ko_front_report.py --out "$OUT" "${args[@]}"
true
