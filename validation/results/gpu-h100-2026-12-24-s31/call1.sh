#!/usr/bin/env bash
# Session 31, device call 1: the wall-contact clamp measuring the faces at convex edges
# (boundaries/contact/clamp.h wall_distance). Carry .device-carry-packed made by
# `bash .ci/device-pack build-cuda` (breach and breach_gpu_tests).
#  1. the gpu tests but the whole-run CpuGpuRun;
#  2. `breach bench`, two rounds, the rows behind mDBC and ghost walls with run.step_overlap
#     "on" and "off" (the water gate lost with "on" in session 30, when the clamp's kicks voided
#     its queued passes);
#  3. the 3D water gate behind mDBC walls at dp = 4 mm (the main job on a GPU), whole run, default settings
#     ("auto"): its summary's queued and redone passes;
#  4. the whole-run CPU-GPU gate comparison (CpuGpuRun.*), last: minutes of host CPU.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS gpu tests"
timeout 240 $B/breach_gpu_tests --gtest_filter='-CpuGpuRun.*' > $R/gpu_tests.log 2>&1
echo "gpu tests rc=$?"; grep -E "^\[  (PASSED|FAILED)|tests ran|overlapped|FAILED" $R/gpu_tests.log | head -n 30
snap; echo "== t=$SECONDS overlap on/off"
ROWS=water_gate_300k_mdbc,carbopol_gate_300k_mdbc,dsph_107k_mdbc,dsph_107k_ghost
for r in 1 2; do
  for mode in on off; do
    ROUNDS=1 BENCHES=$ROWS SETS="run.step_overlap=$mode" TAG=${mode}_r$r bash .ci/device-ab
  done
done
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS water gate, mDBC, whole run"
timeout 200 $B/breach run cases/gate3d_water.toml --backend cuda --set run.dp=0.004 --set physics.boundary=mdbc \
  --set output.snapshot_interval=0 --out /tmp/wg > $R/water_gate_mdbc.log 2>&1
echo "water gate rc=$? $(grep -oE '"(wall_seconds|steps|particle_steps_per_second|queued|redone|wall_contacts)": [0-9.e+]*' /tmp/wg/summary.json | tr '\n' ' ')"
cp /tmp/wg/summary.json $R/water_gate_mdbc_summary.json
snap; echo "== t=$SECONDS whole-run CPU-GPU gate"
timeout 200 $B/breach_gpu_tests --gtest_filter='CpuGpuRun.*' > $R/gpu_whole.log 2>&1
echo "whole-run rc=$?"; grep -E "^\[  (PASSED|FAILED)|tests ran|front|Failure" $R/gpu_whole.log | head -n 20
snap; echo "== t=$SECONDS done"
