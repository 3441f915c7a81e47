#!/usr/bin/env bash
# Session 25, device call 1 (cut to what 300 s of device time left after thirteen refused
# starts allows). Run from the repository root on the device machine, carrying
# .device-carry-packed (bash .ci/device-pack /work/wt/build-cuda base=/tmp/base_nl): breach is
# 6a5d7ea (the walls' second list and the predictor keeping the state at n), breach_base is
# 3d03735 (the second list alone).
#  1. the gpu tests on breach, the whole-run one aside;
#  2. the walls' second list (run.node_lists on against off, one executable) on the Carbopol
#     gate with mDBC walls, in turns, 300 steps after 30;
#  3. breach against breach_base on the 107 k rows (300 steps) and the scaling series' 0.1 M
#     point (100 steps), in turns (.ci/device-ab).
set -uo pipefail
tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=$OUT/call1
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
GPU_TIMEOUT=80 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/
for nl in on off on; do
  echo "== mdbc node_lists $nl"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc \
    --set run.node_lists=$nl --csv $R/nl_${nl}_$SECONDS.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done
ROUNDS=1 BENCHES=dsph_107k,dsph_107k_mdbc TAG=rows bash .ci/device-ab
ROUNDS=1 BENCH_STEPS=100 BENCHES=scaling_0.1m,scaling_0.3m TAG=scaling bash .ci/device-ab
cp -r /tmp/ab $R/
