#!/usr/bin/env bash
# Session 25, device call 1. Run from the repository root on the device machine, carrying
# .device-carry-packed (bash .ci/device-pack /work/wt/build-cuda base=/tmp/base_nl): breach is
# 6a5d7ea (the walls' second list and the predictor keeping the state at n), breach_base is
# 3d03735 (the second list alone).
#  1. the gpu tests on breach, the whole-run one aside;
#  2. the walls' second list (run.node_lists auto against off, one executable) on the Carbopol
#     gate with mDBC walls, two rounds in turns, 300 steps after 30;
#  3. breach against breach_base on the 107 k rows (300 steps) and on the scaling series'
#     0.1 M and 0.3 M points (100 steps), one round each, in turns (.ci/device-ab);
#  (trimmed to what 575 s of device time left after eleven refused starts allows)
#  4. the whole-run gate front of CpuGpuRun's scene (gate3d_water to 0.8 s) on the GPU; the CPU
#     series comes from this project's 2-core machine (deterministic at any thread count);
#  5. Nsight Compute's kernel times of the Carbopol gate with the default (auto).
set -uo pipefail
tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=$OUT/call1
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
GPU_TIMEOUT=150 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/
for r in 1 2; do for nl in auto off; do
  echo "== mdbc node_lists $nl round $r"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc \
    --set run.node_lists=$nl --csv $R/nl_${nl}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done; done
ROUNDS=1 BENCHES=dsph_107k,dsph_107k_mdbc TAG=rows bash .ci/device-ab
ROUNDS=1 BENCH_STEPS=100 BENCHES=scaling_0.1m,scaling_0.3m TAG=scaling bash .ci/device-ab
cp -r /tmp/ab $R/
timeout 60 $B/breach run cases/gate3d_water.toml --backend cuda --set output.snapshot_interval=0 \
  --set run.t_end=0.8 --out /tmp/front > /tmp/front.log 2>&1
echo "front cuda rc=$?"; cp /tmp/front/probes/front.csv $R/front_cuda.csv; cp /tmp/front/summary.json $R/summary_front_cuda.json
NCU_COUNT=120 STAGES=K KERNEL_ROWS=carbopol_gate_300k_mdbc bash .ci/device-check
cp /tmp/check/ncu_* $R/ 2>/dev/null
