#!/usr/bin/env bash
# Session 25, device call 2: the Symplectic predictor keeping the state at n (no device copies
# at the step's start; breach, commit 6a5d7ea) against the build before it (breach_base, the
# node-list commit 3d03735), in turns on one card. Carry .device-carry-packed
# (bash .ci/device-pack /work/wt/build-cuda base=/tmp/base_nl).
#  1. the gpu tests on the new build (the whole-run one aside);
#  2. bench rows at 300 steps, two rounds: dsph_107k, dsph_107k_mdbc, carbopol_gate_300k_mdbc;
#  3. the scaling series to 3 M at 100 steps, two rounds.
set -uo pipefail
tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
R=$OUT/call2
mkdir -p $R
GPU_TIMEOUT=200 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log /tmp/check/gpu.txt $R/
ROUNDS=2 BENCHES=dsph_107k,dsph_107k_mdbc,carbopol_gate_300k_mdbc TAG=rows bash .ci/device-ab
ROUNDS=2 BENCH_STEPS=100 BENCHES=scaling_0.1m,scaling_0.3m,scaling_1m,scaling_3m TAG=scaling bash .ci/device-ab
cp -r /tmp/ab $R/
