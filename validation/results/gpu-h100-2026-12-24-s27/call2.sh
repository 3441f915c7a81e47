#!/usr/bin/env bash
# Session 27, device call 2 (asks for an H100: call 1 got an H200). Carry .device-carry-packed made by
#   bash .ci/device-pack build-cuda c1=/tmp/c1_27
# with
#   breach     73ad03e: this session's build with run.node_lists = "on" by default, the strain-rate
#              walk's fluid part without the per-pair wall choices, and run.step_overlap
#   breach_c1  call 1's build (c27cc42)
# Stages (results in /tmp/call2, packed into $OUT/call2.tgz after each; check.tgz, ab.tgz,
# kernel_sweep.tgz beside it):
#  1. run.step_overlap off and on: bench rows, and whole runs of the DualSPHysics case at
#     107 k to 0.4 s (DBC, mDBC);
#  2. CpuGpuRun.GateFrontAgreesWithinOnePercent, the whole-run CPU-GPU front test (the CPU
#     run on the host's 16 cores);
#  3. breach against breach_c1, two rounds, node lists on in both: the gates and the
#     DualSPHysics case at 107 k with DBC and mDBC;
#  4. the Carbopol gate with run.cuda_lanes 1, 2 and 4 (auto: 2);
#  5. the scaling series, twice, with run.step_overlap on;
#  6. where StrainRatePass's and ForcePass's warps wait on the Carbopol gate (ncu source counters).
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call2
snap() { tar czf $OUT/call2.tgz -C /tmp call2; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS step overlap"
mkdir -p $R/overlap
for r in 1 2; do
  for o in off on; do
    $B/breach bench --backend cuda --steps 300 --warmup 30 \
      --only dsph_107k,dsph_107k_mdbc,scaling_0.1m,carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_1m \
      --set run.step_overlap=$o --csv $R/overlap/bench_${o}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
    for b in dbc mdbc; do
      timeout 60 $B/breach run cases/dambreak3d_dsph.toml --backend cuda --set run.dp=0.011 --set run.t_end=0.4 \
        --set output.snapshot_interval=0 --set physics.boundary=$b --set run.step_overlap=$o \
        --out /tmp/ov_${b}_${o}_r$r > /dev/null 2>&1
      echo "whole $b overlap=$o r$r rc=$? $(grep -oE '"(wall_seconds|steps|queued|redone|particle_steps_per_second)": [0-9.e+]*' /tmp/ov_${b}_${o}_r$r/summary.json | tr '\n' ' ')"
      cp /tmp/ov_${b}_${o}_r$r/summary.json $R/overlap/summary_${b}_${o}_r$r.json
    done
  done
done 2>&1 | tee $R/overlap/log.txt
snap; echo "== t=$SECONDS whole-run front test"
BREACH_TEST_OUT=$R WHOLE_TIMEOUT=400 STAGES=W bash .ci/device-check
cp /tmp/check/gpu_whole.log $R/ 2>/dev/null
grep -E "gate front|OK \]|FAILED" $R/gpu_whole.log
snap; echo "== t=$SECONDS ab rows"
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_107k,dsph_107k_mdbc SETS="run.node_lists=on" TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS lanes"
for r in 1 2; do
  for l in 1 2 4; do
    echo "cuda_lanes=$l round $r"
    $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc --set run.cuda_lanes=$l \
      --csv $R/lanes_${l}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  done
done
snap; echo "== t=$SECONDS scaling"
for r in 1 2; do
  timeout 150 $B/breach bench --backend cuda --steps 100 --warmup 30 --only scaling --set run.step_overlap=on --csv $R/scaling_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  snap
done
echo "== t=$SECONDS stalls"
for k in StrainRatePass ForcePass; do
  KERNEL=$k BENCH=carbopol_gate_300k_mdbc SOURCE=1 COUNT=10 timeout 100 bash .ci/device-kernel-sweep > $R/sweep_$k.log 2>&1
  echo "sweep $k rc=$?"; tail -n 5 $R/sweep_$k.log
  mkdir -p $R/sweep_$k && cp /tmp/kernel_sweep/* $R/sweep_$k/ 2>/dev/null; rm -rf /tmp/kernel_sweep
  snap
done
echo "== t=$SECONDS done"
