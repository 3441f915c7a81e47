#!/usr/bin/env bash
# Session 37's device calls: the Koshizuka & Oka front behind each boundary module at
# dp = L/200, L/400 and L/800 (validation/ko_front.sh on the CUDA backend), for the measured-series
# table of the boundary comparison (validation/results/boundaries/ko_front.md). Carry
# .device-carry-packed made by `NO_TESTS=1 bash .ci/device-pack build-cuda`; from the repository root:
#   bash validation/results/gpu-2026-12-25-s37/call.sh        (as often as needed)
# The runs go one at a time into /tmp/ko_front_gpu (a warm machine keeps it between calls;
# finished runs are skipped, a run cut short starts again); after each run every finished one
# goes to $OUT/runs.tgz.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $OUT/gpu.txt
R=/tmp/ko_front_gpu
mkdir -p $R
KO_RUNS=${KO_RUNS:-"dbc:200 mdbc:200 mdbc_ns:200 mdbc_nsv:200 ghost:200 ghost_fs:200
  dbc:400 mdbc:400 mdbc_ns:400 mdbc_nsv:400 ghost:400 ghost_fs:400 mdbc:800 ghost:800 dbc:800"}
for spec in $KO_RUNS; do
  name=${spec%%:*}_dp${spec##*:}
  [ -f $R/$name/summary.json ] && continue
  left=$(( ${BUDGET_S:-570} - SECONDS ))
  [ $left -lt 30 ] && { echo "== t=$SECONDS no time left for $name"; break; }
  echo "== t=$SECONDS $spec ($left s left)"
  KO_RUNS=$spec BACKEND=cuda REPORT=0 PYTHON=python3 timeout $left bash validation/ko_front.sh .device-carry/bin $R
  grep -h "done:\|watchdog" $R/$name.log | tail -n 2
  (cd $R && find . -type f \( -name '*.csv' -o -name '*.json' -o -name '*.toml' -o -name '*.log' \) -print \
     | tar czf $OUT/runs.tgz -T -)
done
echo "== t=$SECONDS done"
