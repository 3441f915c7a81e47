#!/usr/bin/env bash
# Session 28, device call 2 (what call 1's budget left: a few seconds of tests). Carry
# .device-carry-packed made by `bash .ci/device-pack build-cuda` with this session's fix: the
# EOS pressure and the drift maxima rounded as written (mul_rn, add_rn, fma_rn; core/exec/hd.h),
# so that the kernels that fold them in (SolverSetup::fused_passes) compute PressurePass's and
# DriftTerms' numbers. Call 1 found CudaFusedPasses failing on 4 of 5 scenes: nvcc had fused
# x^7 - 1 into one FMA in the corrector's kernel and not in PressurePass's.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
mkdir -p $OUT/call2
nvidia-smi --query-gpu=name,driver_version --format=csv | tee $OUT/call2/gpu.txt
timeout 60 .device-carry/bin/breach_gpu_tests \
  --gtest_filter='Scenes/CudaFusedPasses.*:Scenes/CudaStepOverlap.*:Effects/CpuGpu.*' > $OUT/call2/gpu_tests.log 2>&1
echo "rc=$?"; grep -E "^\[  (PASSED|FAILED)|FAILED  \]|tests ran|OK \]" $OUT/call2/gpu_tests.log | head -n 30
