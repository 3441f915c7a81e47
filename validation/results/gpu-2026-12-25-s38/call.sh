#!/usr/bin/env bash
# Session 38's device calls: the wall-shear model (physics.wall_shear = "log-law",
# boundaries/wall_shear) on the Koshizuka & Oka front at dp = L/200, L/400 and L/800
# (validation/ko_front.sh on the CUDA backend, variants loglaw and loglaw_symplectic), with the
# same modules' runs without it on the same device for the cost; and (STAGE_T=1) the gpu tests
# but the whole-run CpuGpuRun. Carry .device-carry-packed made by `bash .ci/device-pack
# build-cuda`; from the repository root:
#   STAGE_T=1 bash validation/results/gpu-2026-12-25-s38/call.sh     (then without STAGE_T, as often as needed)
# GPU_FILTER: the gtest filter of the tests (default all but CpuGpuRun.*); R_DIR: where the runs
# go (default /tmp/ko_s38; the third call, on the code after the review, used /tmp/ko_s38b).
# The runs go one at a time into R_DIR (a warm machine keeps it between calls; finished
# runs are skipped, a run cut short starts again); after each run every finished one goes to
# $OUT/runs.tgz.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $OUT/gpu.txt
if [ "${STAGE_T:-0}" = 1 ]; then
  timeout 200 .device-carry/bin/breach_gpu_tests --gtest_filter="${GPU_FILTER:--CpuGpuRun.*}" > $OUT/gpu_tests.log 2>&1
  echo "gpu tests rc=$? (t=$SECONDS)"; grep -E "^\[  (PASSED|FAILED)|tests ran|FAILED" $OUT/gpu_tests.log | head -n 40
fi
R=${R_DIR:-/tmp/ko_s38}
mkdir -p $R
KO_RUNS=${KO_RUNS:-"dbc:200:loglaw mdbc:200:loglaw ghost:200:loglaw dbc:200 mdbc:200 ghost:200
  dbc:400:loglaw mdbc:400:loglaw ghost:400:loglaw dbc:400 mdbc:400 ghost:400
  mdbc:800:loglaw dbc:800:loglaw_symplectic ghost:800:loglaw"}
for spec in $KO_RUNS; do
  IFS=: read -r m n v <<< "$spec"
  name=${m}${v:+_$v}_dp$n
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
