#!/usr/bin/env bash
# Session 25, device call 1. Run from the repository root on the device machine, carrying
# .device-carry-packed (bash .ci/device-pack /work/wt/build-cuda ieee=/tmp/build-ieee, breach at 6a5d7ea; breach_ieee is
# c02d507 configured with -DBREACH_CUDA_FAST_ARITHMETIC=OFF; neither commit since changes the water gate).
#  1. the walls' second list (run.node_lists auto against off) on the Carbopol gate, two
#     rounds in turns, 300 steps after 30;
#  2. Nsight Compute's kernel times of that row with the default (auto);
#  1b. the same with ghost walls, one round;
#  3. the gpu tests but the whole-run one, and bench rows the change leaves alone;
#  4. the whole-run gate front (CpuGpuRun's scene: gate3d_water to 0.8 s) on the GPU with fast arithmetic (the default) and with IEEE division,
#     square root and denormals (breach_ieee).
set -uo pipefail
tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=$OUT/call1
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
for r in 1 2; do for nl in auto off; do
  echo "== node_lists $nl round $r"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc \
    --set run.node_lists=$nl --csv $R/nl_${nl}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done; done
for nl in auto off; do
  echo "== ghost walls, node_lists $nl"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc \
    --set physics.boundary=ghost --set run.node_lists=$nl --csv $R/ghost_nl_${nl}.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done
STAGES=K KERNEL_ROWS=carbopol_gate_300k_mdbc bash .ci/device-check
cp /tmp/check/ncu_* $R/ 2>/dev/null
GPU_TIMEOUT=200 STAGES=T bash .ci/device-check
ROWS=dsph_107k,dsph_107k_mdbc,water_gate_300k_mdbc STAGES=B bash .ci/device-check
cp /tmp/check/bench.* $R/
cp /tmp/check/gpu_tests.log $R/
for b in breach breach_ieee; do
  timeout 60 $B/$b run cases/gate3d_water.toml --backend cuda --set output.snapshot_interval=0 \
    --set run.t_end=0.8 --out /tmp/front_$b > /tmp/front_$b.log 2>&1
  echo "$b cuda rc=$?"; cp /tmp/front_$b/probes/front.csv $R/front_cuda_$b.csv; cp /tmp/front_$b/summary.json $R/summary_cuda_$b.json
done
# The CPU series was run on this project's 2-core machine instead (deterministic at any thread count):
# OMP_NUM_THREADS=16 timeout 200 $B/breach run cases/gate3d_water.toml --backend cpu --set output.snapshot_interval=0 \
#   --set run.t_end=0.8 --out /tmp/front_cpu > /tmp/front_cpu.log 2>&1
# echo "cpu rc=$?"; cp /tmp/front_cpu/probes/front.csv $R/front_cpu.csv; cp /tmp/front_cpu/summary.json $R/summary_cpu.json
