#!/usr/bin/env bash
# Session 29, device call 1: the build of 09aa8dd (session 28's last commit: the fused
# pressure rounded as written, not yet run on a device) and issue 5's and issue 2's GPU points
# in one call on one card. Carry .device-carry-packed made by `bash .ci/device-pack build-cuda`.
# Stages (results in /tmp/call1, packed into $OUT/call1.tgz after each), most wanted first:
#  1. the gpu tests but the whole-run CpuGpuRun (CudaFusedPasses failed on 4 of 5 scenes
#     before the rounding fix);
#  2. the issue 5 rows, 300 steps after 30, two rounds, and the gates with run.cuda_lanes=4;
#  3. CpuGpuRun.GateFrontAgreesWithinOnePercent (issue 2; the CPU run on the host's 16 cores);
#  4. each effect on and off (breach bench --only effects: dsph_107k with one option changed);
#  5. the CPU backend's OpenMP speed-up, dsph_107k, 1 .. 16 threads;
#  6. the scaling series 0.1 M .. 10 M, 100 steps;
#  7. whole runs of the DualSPHysics case to t = 0.4 s, 107 k and 1 M, DBC and mDBC.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
nproc > $R/nproc.txt
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=200 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
grep -E "^\[  (PASSED|FAILED) |FAILED  \]|tests ran" $R/gpu_tests.log | head -n 20
snap; echo "== t=$SECONDS rows"
ROWS=dsph_107k,dsph_107k_mdbc,dsph_107k_mdbc_predictor,dsph_107k_ghost,dsph_1m,dsph_1m_mdbc,dsph_1m_mdbc_predictor,carbopol_gate_300k_mdbc,water_gate_300k_mdbc
for r in 1 2; do
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only $ROWS --csv $R/rows_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc,water_gate_300k_mdbc \
    --set run.cuda_lanes=4 --csv $R/lanes4_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  snap
done
echo "== t=$SECONDS whole-run front test"
BREACH_TEST_OUT=$R WHOLE_TIMEOUT=300 STAGES=W bash .ci/device-check
cp /tmp/check/gpu_whole.log $R/ 2>/dev/null
grep -E "gate front|OK \]|FAILED" $R/gpu_whole.log | head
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
    echo "whole dp=$dp $b rc=$? $(grep -oE '"(particles|wall_seconds|steps|particle_steps_per_second)": [0-9.e+]*' /tmp/whole_${b}_$dp/summary.json | tr '\n' ' ')"
    cp /tmp/whole_${b}_$dp/summary.json $R/whole/summary_${b}_$dp.json
  done
done 2>&1 | tee $R/whole/log.txt
snap; echo "== t=$SECONDS done"
