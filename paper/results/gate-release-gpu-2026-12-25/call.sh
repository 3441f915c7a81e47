#!/usr/bin/env bash
# Session 34's device calls: the best setting behind each module and the walls_rest row
# (paper/sweep.sh ROWS="best walls_rest"), with the study scene's volume probe passed_gate, at
# dp = 4 mm (the paper's) and 3 mm (the resolution check). Carry .device-carry-packed made by
# `bash .ci/device-pack build-cuda` at this commit.
#   call 1: DP=0.004 MODULES="dbc mdbc ghost" bash paper/results/gate-release-gpu-2026-12-25/call.sh
#   call 2: SKIP_TESTS=1 DP=0.003 ROWS=best MODULES="dbc mdbc ghost" bash ...
#   call 3: SKIP_TESTS=1 DP=0.003 ROWS="best walls_rest" MODULES=dbc bash ...
#   call 4: SKIP_TESTS=1 DP=0.0025 ROWS=best MODULES=dbc bash ...
#   call 5: SKIP_TESTS=1 DP=0.0025 ROWS=best MODULES=mdbc BUDGET_S=430 bash ...
# Runs complete in /tmp/gr_runs_$DP (a warm machine keeps it between calls) are skipped; an
# interrupted one resumes from its checkpoint. Each module's runs (probes, summaries, scenes,
# logs; no checkpoints) go to $OUT/runs_$DP.tgz as soon as it ends: the device tool brings
# back at most 8 files.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
DP=${DP:-0.004}
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $OUT/gpu.txt
if [ "${SKIP_TESTS:-0}" != 1 ]; then
  echo "== t=$SECONDS gpu tests"
  timeout 200 $B/breach_gpu_tests --gtest_filter='-CpuGpuRun.*' > $OUT/gpu_tests.log 2>&1
  echo "gpu tests rc=$?"; grep -E "^\[  (PASSED|FAILED)|tests ran|FAILED|fluid in the domain" $OUT/gpu_tests.log | head -n 40
fi
R=/tmp/gr_runs_$DP
mkdir -p $R
for m in ${MODULES:-dbc}; do
  left=$(( ${BUDGET_S:-570} - SECONDS ))
  [ $left -lt 60 ] && { echo "== t=$SECONDS no time left for $m"; break; }
  echo "== t=$SECONDS $m at dp $DP ($left s left)"
  BREACH=$B/breach BACKEND=cuda DP=$DP MODULES=$m ROWS="${ROWS:-best walls_rest}" OUT=$OUT/report \
    timeout $left bash paper/sweep.sh x $R 2>&1 | grep -E "^==|done:|FAILED|rc="
  (cd $R && find . -name checkpoint.h5 -prune -o -type f -print | tar czf $OUT/runs_$DP.tgz -T -)
done
echo "== t=$SECONDS done"
