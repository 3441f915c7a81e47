#!/usr/bin/env bash
# Session 30, device call 2: the final build (OnBoundary, the step overlap without its copy and
# with the adaptive "auto"). Carry .device-carry-packed made by `bash .ci/device-pack build-cuda`
# (breach and breach_gpu_tests). Stages:
#  1. the gpu tests but the whole-run CpuGpuRun (results in /tmp/check, packed as $OUT/check.tgz);
#  2. every issue 5 point (ROUNDS=3 bash .ci/device-issue5: rows, effects, OpenMP, scaling, whole
#     runs; $OUT/issue5.tgz).
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=240 STAGES=T bash .ci/device-check
grep -E "overlapped|FAILED|Failure" /tmp/check/gpu_tests.log | head -n 20
echo "== t=$SECONDS issue 5"
ROUNDS=3 bash .ci/device-issue5
echo "== t=$SECONDS done"
