#!/usr/bin/env bash
# Session 28, device call 1: issue 5's and issue 2's GPU points in one call on one card, and an
# A/B of this session's change. Carry .device-carry-packed made by
#   bash .ci/device-pack build-cuda c0=/tmp/c0
# with (both CMAKE_CUDA_ARCHITECTURES=90-real)
#   breach     64a8237: the EOS pressure written by the kernels that write densities (no
#              PressurePass before most force passes), and the list's drift maxima taken in
#              the Symplectic corrector's kernel behind DBC walls (SolverSetup::fused_passes)
#   breach_c0  4bfdd3b, session 27's last commit (run.node_lists on, run.step_overlap auto)
# Stages (results in /tmp/call1, packed into $OUT/call1.tgz after each; check.tgz and ab.tgz
# beside it; no Nsight Compute report is kept), most wanted first:
#  1. the gpu tests but the whole-run CpuGpuRun (CudaStepOverlap and CudaFusedPasses have not
#     run on a device yet);
#  2. breach against breach_c0 in turns, two rounds, 300 steps after 30: the issue 5 rows;
#  3. CpuGpuRun.GateFrontAgreesWithinOnePercent (the CPU run on the host's 16 cores);
#  4. the Carbopol and water gates with run.cuda_lanes=4 (auto gives 2), and the mDBC rows
#     with run.step_overlap on (auto: off behind mDBC);
#  5. the scaling series 0.1 M .. 10 M, 100 steps, twice;
#  6. whole runs of the DualSPHysics case to t = 0.4 s, 107 k and 1 M, DBC and mDBC;
#  7. Nsight Compute's kernel tables of the 107 k case with DBC and mDBC walls.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=200 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
grep -E "^\[  (PASSED|FAILED) |FAILED  \]|tests ran" $R/gpu_tests.log | head -n 20
snap; echo "== t=$SECONDS ab rows"
ROWS=dsph_107k,dsph_107k_mdbc,dsph_107k_ghost,dsph_1m,dsph_1m_mdbc,carbopol_gate_300k_mdbc,water_gate_300k_mdbc
ROUNDS=2 BENCHES=$ROWS TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS whole-run front test"
BREACH_TEST_OUT=$R WHOLE_TIMEOUT=400 STAGES=W bash .ci/device-check
cp /tmp/check/gpu_whole.log $R/ 2>/dev/null
grep -E "gate front|OK \]|FAILED" $R/gpu_whole.log | head
snap; echo "== t=$SECONDS lanes and overlap"
for r in 1 2; do
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc,water_gate_300k_mdbc \
    --set run.cuda_lanes=4 --csv $R/lanes4_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only dsph_107k_mdbc,water_gate_300k_mdbc,carbopol_gate_300k_mdbc \
    --set run.step_overlap=on --csv $R/overlap_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done
snap; echo "== t=$SECONDS scaling"
for r in 1 2; do
  timeout 150 $B/breach bench --backend cuda --steps 100 --warmup 30 --only scaling --csv $R/scaling_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  snap
done
echo "== t=$SECONDS whole runs"
mkdir -p $R/whole
for dp in 0.011 0.0047; do
  for b in dbc mdbc; do
    timeout 60 $B/breach run cases/dambreak3d_dsph.toml --backend cuda --set run.dp=$dp --set run.t_end=0.4 \
      --set output.snapshot_interval=0 --set physics.boundary=$b --out /tmp/whole_${b}_$dp > /dev/null 2>&1
    echo "whole dp=$dp $b rc=$? $(grep -oE '"(particles|wall_seconds|steps|queued|redone|particle_steps_per_second)": [0-9.e+]*' /tmp/whole_${b}_$dp/summary.json | tr '\n' ' ')"
    cp /tmp/whole_${b}_$dp/summary.json $R/whole/summary_${b}_$dp.json
  done
done 2>&1 | tee $R/whole/log.txt
snap; echo "== t=$SECONDS kernel tables"
KERNEL_ROWS="dsph_107k dsph_107k_mdbc" STAGES=K bash .ci/device-check
cp /tmp/check/ncu_*.csv $R/ 2>/dev/null
snap; echo "== t=$SECONDS done"
