#!/usr/bin/env bash
# Session 35's device calls, completing the study at 2.5 mm and adding DBC at 2 mm. Like
# call.sh, but JOBS lists module:row pairs, so that one call can run ghost's best row and DBC's
# walls_rest row without rerunning DBC's best. Carry .device-carry-packed made by
# `bash .ci/device-pack build-cuda` at this commit.
#   call 1: DP=0.0025 JOBS="ghost:best dbc:walls_rest" bash paper/results/gate-release-gpu-2026-12-25/call_s35.sh
#   call 2, 3: SKIP_TESTS=1 DP=0.002 JOBS=dbc:best bash ...   (call 3 resumes call 2's run)
# Runs complete in /tmp/gr_runs_$DP (a warm machine keeps it between calls) are skipped; an
# interrupted one resumes from its last checkpoint (every 0.5 s of simulated time). The runs
# (no checkpoints) go to $OUT/runs_$DP.tgz after each job; the reports are made here from them.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
DP=${DP:-0.0025}
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $OUT/gpu.txt
if [ "${SKIP_TESTS:-0}" != 1 ]; then
  echo "== t=$SECONDS gpu tests"
  timeout 200 $B/breach_gpu_tests --gtest_filter='-CpuGpuRun.*' > $OUT/gpu_tests.log 2>&1
  echo "gpu tests rc=$?"; grep -E "^\[  (PASSED|FAILED)|FAILED|fluid in the domain|volume" $OUT/gpu_tests.log | head -n 40
fi
R=/tmp/gr_runs_$DP
mkdir -p $R
for job in ${JOBS:-dbc:best}; do
  m=${job%%:*} row=${job#*:}
  left=$(( ${BUDGET_S:-570} - SECONDS ))
  [ $left -lt 60 ] && { echo "== t=$SECONDS no time left for $job"; break; }
  echo "== t=$SECONDS $row behind $m at dp $DP ($left s left)"
  BREACH=$B/breach BACKEND=cuda DP=$DP MODULES=$m ROWS=$row OUT=/tmp/gr_report_${DP}_${m}_${row} \
    timeout $left bash paper/sweep.sh x $R 2>&1 | grep -E "^==|done:|FAILED|rc="
  (cd $R && find . -name checkpoint.h5 -prune -o -type f -print | tar czf $OUT/runs_$DP.tgz -T -)
done
echo "== t=$SECONDS done"
