#!/usr/bin/env bash
# Session 33's fourth device call, after the tip probe moved onto the backend (EngineBase::tip):
# the gpu tests (CPU-GPU agreement now compares the tips too), then best behind DBC at the
# paper's dp twice, back to back, with the tip probe and with it replaced by a pressure probe.
# Carry .device-carry-packed made by `bash .ci/device-pack build-cuda` at this commit.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | tee $OUT/gpu.txt
timeout 150 $B/breach_gpu_tests --gtest_filter='-CpuGpuRun.*' > $OUT/gpu_tests.log 2>&1
echo "gpu tests rc=$?"; grep -E "^\[  (PASSED|FAILED)|FAILED" $OUT/gpu_tests.log | head -n 20
grep -E "tip over the domain" $OUT/gpu_tests.log | sort | uniq -c | sort -rn | head -n 5
S=cases/gate3d_carbopol_study.toml
C=(--backend cuda --set run.dp=0.004 --set output.snapshot_interval=0)
for v in with_tip without_tip; do
  extra=()
  [ $v = without_tip ] && extra=(--set 'probe.4={kind="pressure", name="p_dummy", point=[0.5,0.15,0.02]}')
  $B/breach run $S "${C[@]}" "${extra[@]}" --out /tmp/ov_$v > /tmp/ov_$v.log 2>&1
  echo "$v rc=$? $(grep -E '"wall_seconds"' /tmp/ov_$v/summary.json)"
done
# One file (the device tool brings back at most 8): both runs' summaries and probes.
(cd /tmp && tar czf $OUT/tip_runs.tgz ov_with_tip/summary.json ov_with_tip/probes ov_without_tip/summary.json ov_without_tip/probes)
tail -n 3 /tmp/ov_with_tip/probes/tip.csv
