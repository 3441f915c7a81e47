#!/usr/bin/env bash
# Session 31, device call 2: the wall-contact clamp measuring the faces at convex edges
# (boundaries/contact/clamp.h wall_distance), after b0005b4: the gate's sides against the
# side walls are no surface (call 1 found the CPU-GPU case mdbc+predictor 1.6e-3 m/s apart at
# a vertex those sides made). Carry .device-carry-packed made by
# `bash .ci/device-pack build-cuda` (breach and breach_gpu_tests).
#  1. the gpu tests but the whole-run CpuGpuRun;
#  2. `breach bench`, two rounds, the rows behind mDBC and ghost walls with run.step_overlap
#     "on" and "off" (the water gate lost with "on" in session 30, when the clamp's kicks voided
#     its queued passes);
#  3. the 3D water gate behind mDBC walls at dp = 4 mm (the main job on a GPU), whole run, default settings
#     ("auto"): its summary's queued and redone passes;
# The whole-run CPU-GPU gate comparison (DBC walls, which none of these changes touches) passed in
# call 1 and is not repeated.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call2
snap() { tar czf $OUT/call2.tgz -C /tmp call2; }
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
snap; echo "== t=$SECONDS done"
