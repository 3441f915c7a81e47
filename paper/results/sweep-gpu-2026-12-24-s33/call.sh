#!/usr/bin/env bash
# Session 33's device calls: the study's settings sweep (paper/sweep.sh) at the paper's
# dp = 4 mm with the fixed height probes and the walls_rest row, module by module (MODULES).
# Carry .device-carry-packed made by `bash .ci/device-pack build-cuda` at this commit.
#   call 1: bash paper/results/sweep-gpu-2026-12-24-s33/call.sh            (gpu tests, then dbc)
#   call 2: SKIP_TESTS=1 MODULES=mdbc bash paper/results/sweep-gpu-2026-12-24-s33/call.sh
#   call 3: SKIP_TESTS=1 MODULES=ghost bash paper/results/sweep-gpu-2026-12-24-s33/call.sh
# Runs complete in /tmp/sweep_runs (a warm machine keeps it between calls) or carried under
# this folder's runs/ (a fresh machine: unpack the last call's sweep_runs.tgz there first) are
# skipped; an interrupted one resumes from its checkpoint. Each module's runs (probes,
# summaries, scenes, logs; no checkpoints) go to $OUT/sweep_runs.tgz as soon as it ends: the
# device tool brings back at most 8 files.
set -uo pipefail
HERE=paper/results/sweep-gpu-2026-12-24-s33
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $OUT/gpu.txt
if [ "${SKIP_TESTS:-0}" != 1 ]; then
  echo "== t=$SECONDS gpu tests"
  timeout 150 $B/breach_gpu_tests --gtest_filter='-CpuGpuRun.*' > $OUT/gpu_tests.log 2>&1
  echo "gpu tests rc=$?"; grep -E "^\[  (PASSED|FAILED)|tests ran|FAILED" $OUT/gpu_tests.log | head -n 30
fi
R=/tmp/sweep_runs
mkdir -p $R
[ -d $HERE/runs ] && cp -rn $HERE/runs/. $R/
for m in ${MODULES:-dbc}; do
  left=$(( ${BUDGET_S:-570} - SECONDS ))
  [ $left -lt 60 ] && { echo "== t=$SECONDS no time left for $m"; break; }
  echo "== t=$SECONDS sweep $m ($left s left)"
  BREACH=$B/breach BACKEND=cuda MODULES=$m OUT=$OUT/sweep timeout $left bash paper/sweep.sh x $R 2>&1 \
    | grep -E "^==|done:|FAILED|rc="
  (cd $R && find . -name checkpoint.h5 -prune -o -type f -print | tar czf $OUT/sweep_runs.tgz -T -)
done
echo "== t=$SECONDS done"
