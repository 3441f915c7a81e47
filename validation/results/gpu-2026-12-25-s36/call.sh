#!/usr/bin/env bash
# Session 36's device calls: the Koshizuka & Oka front (issue 2) to dp = L/800 on the GPU, for
# validation/scripts/ko_context_report.py. Carry .device-carry-packed made by
# `bash .ci/device-pack build-cuda` at this commit; run from the repository root:
#   bash validation/results/gpu-2026-12-25-s36/call.sh        (as often as needed)
# Each NAME:L:N:VARIANT of RUNS (validation/scripts/ko_context_study.sh) runs on the CUDA backend
# into /tmp/ko_gpu (a warm machine keeps it between calls; finished runs are skipped, a run cut
# short starts again), and after each run every finished one goes to $OUT/runs.tgz.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $OUT/gpu.txt
R=/tmp/ko_gpu
mkdir -p $R
RUNS=${RUNS:-"L1_dbc_dp200:1:200:art_dbc L1_mdbc_dp200:1:200:art_mdbc lab146_lam_mdbc_dp200:0.146:200:lam_mdbc
  L1_dbc_dp400:1:400:art_dbc L1_mdbc_dp400:1:400:art_mdbc lab146_lam_mdbc_dp400:0.146:400:lam_mdbc
  mm57_lam_mdbc_dp400:0.05715:400:lam_mdbc L1_dbc_dp800:1:800:art_dbc lab146_lam_mdbc_dp800:0.146:800:lam_mdbc
  L1_mdbc_dp800:1:800:art_mdbc"}
for spec in $RUNS; do
  name=${spec%%:*}
  [ -f $R/$name/summary.json ] && continue
  left=$(( ${BUDGET_S:-570} - SECONDS ))
  [ $left -lt 30 ] && { echo "== t=$SECONDS no time left for $name"; break; }
  echo "== t=$SECONDS $spec ($left s left)"
  RUNS=$spec BACKEND=cuda REPORT=0 timeout $left bash validation/scripts/ko_context_study.sh .device-carry/bin $R
  grep -h "done:" $R/$name.log
  (cd $R && find . -type f \( -name '*.csv' -o -name '*.json' -o -name '*.toml' -o -name '*.log' \) -print \
     | tar czf $OUT/runs.tgz -T -)
done
echo "== t=$SECONDS done"
