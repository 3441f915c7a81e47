#!/usr/bin/env bash
# Session 26, device call 1. Run from the repository root on the device machine, carrying
# .device-carry-packed made by
#   bash .ci/device-pack build-cuda series=/tmp/series26 head=/tmp/head26
# with
#   breach         this session's build: Fourtakas' hydrostatic term by its series
#                  (core/physics/hydrostatic_density.h) and the non-Newtonian force pass loading
#                  the neighbour's viscosity with its other fields; CMAKE_CUDA_ARCHITECTURES=90-real
#   breach_series  the series alone (472546f), 90-real
#   breach_head    ed261c9, the build session 25 left (powf; arch 90)
# Stages, most wanted first; /tmp/call1 is packed into $OUT/call1.tgz as each ends (beside the
# helper scripts' own ab.tgz, check.tgz, kernel_sweep.tgz):
#  1. the gpu tests on breach (all but the whole-run CpuGpuRun);
#  2. the three executables in turns, two rounds: the Carbopol and water gates with mDBC
#     (Fourtakas diffusion: the series' rows), and the 107 k DualSPHysics rows (no diffusion);
#  3. the walls' second list (run.node_lists = on) on the two gates, breach and breach_head,
#     two rounds;
#  4. the Carbopol gate's force pass under Nsight Compute, the three executables (time,
#     instructions), and breach's SASS stall samples.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }  # $OUT/call1.tgz after each stage (at most 8 files come back)
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
snap; echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=90 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
snap; echo "== t=$SECONDS ab rows"
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_107k,dsph_107k_mdbc TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS ab node lists"
mv $B/breach_series /tmp/
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc SETS="run.node_lists=on" TAG=nl bash .ci/device-ab
cp -r /tmp/ab $R/
mv /tmp/breach_series $B/
snap; echo "== t=$SECONDS force pass"
KERNEL=ForcePass BENCH=carbopol_gate_300k_mdbc BINS="breach breach_series breach_head" SOURCE=1 COUNT=10 bash .ci/device-kernel-sweep
snap; echo "== t=$SECONDS done"
