#!/usr/bin/env bash
# Session 29, device call 2: the wall-contact clamp folded into the Symplectic step (its wall
# found by the second force pass, the constraint applied by the corrector's kernel; commit
# after 2af3de1) against call 1's build. Carry .device-carry-packed made by
#   bash .ci/device-pack build-cuda c0=/tmp/c0
# with breach = this session's build and breach_c0 = 09aa8dd (call 1's). Stages (results in
# /tmp/call2, packed into $OUT/call2.tgz after each):
#  1. the gpu tests but the whole-run CpuGpuRun (their mDBC and ghost cases run the new clamp);
#  2. breach against breach_c0 in turns, two rounds, 300 steps after 30: the issue 5 rows;
#  3. the gates with run.cuda_lanes=4 (auto gives 2); mDBC at 107 k with other module-pass lanes
#     and with the step overlap;
#  4. Nsight Compute's kernel tables of dsph_107k_mdbc and the Carbopol gate (SLIM=1 stops here);
#  5. issue 5's other points with this build, as call 1 did for 09aa8dd: each effect on and off,
#     the CPU backend's OpenMP speed-up (1 .. 16 threads), the scaling series, whole runs;
#  6. MdbcPass's stall samples by SASS instruction at 107 k (.ci/device-kernel-sweep SOURCE=1).
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call2
snap() { tar czf $OUT/call2.tgz -C /tmp call2; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=200 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
grep -E "^\[  (PASSED|FAILED) |FAILED  \]|tests ran" $R/gpu_tests.log | head -n 20
snap; echo "== t=$SECONDS ab rows"
ROWS=dsph_107k,dsph_107k_mdbc,dsph_107k_mdbc_predictor,dsph_107k_ghost,dsph_1m,dsph_1m_mdbc,dsph_1m_mdbc_predictor,carbopol_gate_300k_mdbc,water_gate_300k_mdbc
ROUNDS=2 BENCHES=$ROWS TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS lanes"
for r in 1 2; do
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc,water_gate_300k_mdbc \
    --set run.cuda_lanes=4 --csv $R/lanes4_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done
snap; echo "== t=$SECONDS mdbc settings"
# Behind mDBC walls at 107 k: the module pass's lanes (auto gives 4) and the step overlap (auto:
# off behind mDBC), with both update schedules; two rounds in turns.
for r in 1 2; do
  for s in run.cuda_boundary_lanes=2 run.cuda_boundary_lanes=8 run.step_overlap=on; do
    $B/breach bench --backend cuda --steps 300 --warmup 30 --only dsph_107k_mdbc,dsph_107k_mdbc_predictor \
      --set $s --csv $R/mdbc_${s#run.}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp" | sed "s|^|$s |"
  done
done
snap; echo "== t=$SECONDS kernel tables"
KERNEL_ROWS="dsph_107k_mdbc carbopol_gate_300k_mdbc" STAGES=K bash .ci/device-check
cp /tmp/check/ncu_*.csv $R/ 2>/dev/null
# SLIM=1 (a card other than an H100, for the A/B alone): stop here.
[ "${SLIM:-0}" = 1 ] && { snap; echo "== t=$SECONDS done (slim)"; exit 0; }
snap; echo "== t=$SECONDS effects"
timeout 120 $B/breach bench --backend cuda --steps 300 --warmup 30 --only effects --csv $R/effects.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
snap; echo "== t=$SECONDS openmp"
for t in 1 2 4 8 16; do
  OMP_NUM_THREADS=$t OMP_PROC_BIND=close OMP_PLACES=cores timeout 60 $B/breach bench --backend cpu \
    --only dsph_107k --steps 10 --warmup 2 --csv $R/omp_$t.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done
snap; echo "== t=$SECONDS scaling"
timeout 150 $B/breach bench --backend cuda --steps 100 --warmup 30 --only scaling --csv $R/scaling.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
snap; echo "== t=$SECONDS whole runs"
mkdir -p $R/whole
for dp in 0.011 0.0047; do
  for b in dbc mdbc; do
    timeout 60 $B/breach run cases/dambreak3d_dsph.toml --backend cuda --set run.dp=$dp --set run.t_end=0.4 \
      --set output.snapshot_interval=0 --set physics.boundary=$b --out /tmp/whole_${b}_$dp > /dev/null 2>&1
    echo "whole dp=$dp $b rc=$? $(grep -oE '"(wall_seconds|steps|particle_steps_per_second|contacts)": [0-9.e+]*' /tmp/whole_${b}_$dp/summary.json | tr '\n' ' ')"
    cp /tmp/whole_${b}_$dp/summary.json $R/whole/summary_${b}_$dp.json
  done
done 2>&1 | tee $R/whole/log.txt
snap; echo "== t=$SECONDS MdbcPass stalls"
timeout 120 env KERNEL=MdbcPass BENCH=dsph_107k_mdbc SWEEP=def SOURCE=1 bash .ci/device-kernel-sweep > $R/sweep.log 2>&1
echo "sweep rc=$?"; tail -n 5 $R/sweep.log
mkdir -p $R/sweep; cp /tmp/kernel_sweep/*.csv /tmp/kernel_sweep/*.txt $R/sweep/ 2>/dev/null
gzip -f $R/sweep/source_sass.csv 2>/dev/null; rm -f $OUT/kernel_sweep.tgz  # no .ncu-rep comes back
snap; echo "== t=$SECONDS done"
