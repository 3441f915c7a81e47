#!/usr/bin/env bash
# Session 26, device call 1. Run from the repository root on the device machine, carrying
# .device-carry-packed made by `bash .ci/device-pack build-cuda head=/tmp/head26`:
#   breach       this session's build (Fourtakas' hydrostatic term by its series,
#                core/physics/hydrostatic_density.h), CMAKE_CUDA_ARCHITECTURES=90-real;
#   breach_head  ed261c9, the build session 25 left (the same code with powf).
# Stages, most wanted first; each writes under $OUT/call1 as it ends:
#  1. the gpu tests on breach (all but the whole-run CpuGpuRun);
#  2. breach against breach_head, in turns, two rounds: the Carbopol and water gates with mDBC
#     (Fourtakas diffusion: the series' rows), and the 107 k DualSPHysics rows (no diffusion:
#     the noise floor);
#  3. the walls' second list (run.node_lists = on) on the two gates, both executables, two rounds;
#  4. Nsight Compute's kernel table of the Carbopol gate with the second list on;
#  5. the Carbopol gate's force pass under Nsight Compute, both executables (instructions,
#     time), and the new one's SASS stall samples;
#  6. the scaling series' 0.1 M and 0.3 M points, one round.
set -uo pipefail
tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
R=$OUT/call1
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=90 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null; tail -3 $R/gpu_tests.log
echo "== t=$SECONDS ab gates/rows"
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_107k,dsph_107k_mdbc TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
echo "== t=$SECONDS ab node lists"
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc SETS="run.node_lists=on" TAG=nl bash .ci/device-ab
cp -r /tmp/ab $R/
echo "== t=$SECONDS ncu"
KERNEL_ROWS=carbopol_gate_300k_mdbc SETS="run.node_lists=on" STAGES=K bash .ci/device-check
cp /tmp/check/ncu_* $R/ 2>/dev/null
echo "== t=$SECONDS force pass"
KERNEL=ForcePass BENCH=carbopol_gate_300k_mdbc BINS="breach breach_head" SOURCE=1 COUNT=10 bash .ci/device-kernel-sweep
echo "== t=$SECONDS ab scaling"
ROUNDS=1 BENCH_STEPS=100 BENCHES=scaling_0.1m,scaling_0.3m TAG=scaling bash .ci/device-ab
cp -r /tmp/ab $R/
echo "== t=$SECONDS done"
