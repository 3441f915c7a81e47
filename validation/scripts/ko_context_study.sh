#!/usr/bin/env bash
# Issue 2 in context: Breach's Koshizuka & Oka (1996) front against the paper's own MPS
# computation and against Martin & Moyce's (1952) measured fronts of the same column shape, and
# the same dam break at the laboratory's scale with water's own viscosity (a Reynolds number the
# 1 m column with artificial viscosity does not have). A study, not a calibration: every setting
# below is fixed in advance and no run is chosen to fit the data.
#
# Runs (2D, on the CPU; cases/dambreak2d_koshizuka.toml scaled with --set, so that only the
# lengths, dp, t_end and the probe interval change, by Froude scaling):
#   L1_dbc, L1_mdbc      the issue's scene (L = 1 m, artificial viscosity 0.02), DBC and mDBC walls
#   lab146_lam_mdbc      L = 0.146 m, laminar viscosity of water (1e-3 Pa s), mDBC (no-slip) walls
#   lab146_sps_mdbc      the same with laminar+SPS
#   mm57_lam_mdbc        L = 0.05715 m (Martin & Moyce's a = 2.25 in), laminar, mDBC
#   mm57_sps_mdbc        the same with laminar+SPS
# each at dp = L/50 (the CI test's 0.02 m at L = 1); FINE=1 adds L1_dbc, lab146_lam_mdbc and
# mm57_lam_mdbc at dp = L/100 (DualSPHysics' own 0.01 m; about 5 min each on 2 threads).
# Every run has the CI test's front probe (a line 0.03 L above the bed) and a tip probe.
#
# Usage: [FINE=1] [RUNS="NAME:L:N:VARIANT ..."] [BACKEND=cuda] [REPORT=0]
#        bash validation/scripts/ko_context_study.sh [BUILD_DIR] [RUN_DIR] [OUT_DIR]
#   (defaults build, runs/ko_context, RUN_DIR/report; session 36's report is in
#   validation/results/cpu-2026-12-25-s36/); runs that already have a summary.json are kept.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
runs=${2:-runs/ko_context}
out=${3:-$runs/report}
py=${PYTHON:-python3}
mkdir -p "$runs"
labels=()
# run NAME S N [--set ...]: the scene at column width S m (1 = the issue's) and dp = S/N.
run() {
  local name=$1 s=$2 n=$3; shift 3
  labels+=("$runs/$name")
  [ -f "$runs/$name/summary.json" ] && return 0
  rm -rf "$runs/$name"
  local -a scale
  mapfile -t scale < <($py - "$s" "$n" <<'PY'
import sys
s, n = float(sys.argv[1]), float(sys.argv[2])
v = lambda *a: "[" + ",".join(repr(round(x * s, 12)) for x in a) + "]"
for kv in (f"run.dp={round(s / n, 12)!r}", f"run.t_end={round(0.8 * s ** 0.5, 12)!r}",
           f"output.probe_interval={round(0.005 * s ** 0.5, 12)!r}",
           f"domain.min={v(-0.1, 0, -0.1)}", f"domain.max={v(4.1, 0, 3.1)}",
           f"wall.0.max={v(4, 0, 3)}", f"fluid.0.max={v(1, 0, 2)}",
           f"probe.0.start={v(0.02, 0, 0.03)}", f"probe.0.end={v(4, 0, 0.03)}",
           f"probe.1.point={v(0.02, 0, 0.2)}",
           "probe.2={kind=\"tip\", name=\"tip\", start=[0.0,0.0,0.0], end=" + v(4, 0, 0.1) + "}"):
    print("--set"); print(kv)
PY
)
  # A run the watchdog stops exits 1 with its summary.json written (completed: false): the report
  # gives its errors over the points before the stop, and the other runs go on.
  local rc=0
  "$build/breach" run cases/dambreak2d_koshizuka.toml --backend "${BACKEND:-cpu}" --out "$runs/$name" \
    --set output.snapshot_interval=0 "${scale[@]}" "$@" > "$runs/$name.log" 2>&1 || rc=$?
  [ $rc = 0 ] || [ $rc = 1 -a -f "$runs/$name/summary.json" ] || { tail -n 5 "$runs/$name.log" >&2; exit $rc; }
  [ $rc = 0 ] || echo "$name: stopped by the watchdog (rc 1), kept"
  tail -n 1 "$runs/$name.log"
}
# The variants: viscous term and wall module.
declare -A variant=(
  [art_dbc]=""
  [art_mdbc]="--set physics.boundary=mdbc"
  [lam_mdbc]="--set physics.viscosity=laminar --set physics.boundary=mdbc"
  [sps_mdbc]="--set physics.viscosity=laminar+sps --set physics.boundary=mdbc"
  # the issue's scene with a Robert-Asselin filter on its Verlet steps, or with Symplectic
  # (session 36: at dp = L/800 the plain Verlet run behind DBC walls stopped in tension at 0.43 s)
  [art_dbc_filter]="--set physics.verlet_filter=0.1"
  [art_dbc_symplectic]="--set physics.integrator=symplectic"
  # the issue's scene with gravity 5 % too weak: what the CI test's check against the MPS front
  # would see of a gravity error inside the solver (the report's clock keeps g = 9.81)
  [art_dbc_g95]="--set physics.gravity=[0,0,-9.3195]"
)
default="L1_dbc:1:50:art_dbc L1_mdbc:1:50:art_mdbc lab146_lam_mdbc:0.146:50:lam_mdbc
  lab146_sps_mdbc:0.146:50:sps_mdbc mm57_lam_mdbc:0.05715:50:lam_mdbc mm57_sps_mdbc:0.05715:50:sps_mdbc"
default+=" L1_dbc_g95:1:50:art_dbc_g95"
[ "${FINE:-0}" = 1 ] && default+=" L1_dbc_dp100:1:100:art_dbc lab146_lam_mdbc_dp100:0.146:100:lam_mdbc
  mm57_lam_mdbc_dp100:0.05715:100:lam_mdbc"
# RUNS="NAME:L:N:VARIANT ..." replaces the list (the device call of session 36 runs finer dp).
for spec in ${RUNS:-$default}; do
  IFS=: read -r name s n v <<< "$spec"
  [ -n "${variant[$v]+set}" ] || { echo "unknown variant '$v' in '$spec'" >&2; exit 2; }
  # shellcheck disable=SC2086
  run "$name" "$s" "$n" ${variant[$v]}
done
[ "${REPORT:-1}" = 1 ] && $py validation/scripts/ko_context_report.py --out "$out" "${labels[@]}"
true
