#!/usr/bin/env bash
# Session 29, device call 5: compute-sanitizer's memcheck and initcheck over the gpu tests that
# run the Symplectic step with the clamp in it (CudaFusedPasses: mDBC and ghost walls among
# them; CudaStepOverlap), on the build of call 3 (carry .device-carry-packed as for call2.sh).
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call5; mkdir -p $R
SAN=$(command -v compute-sanitizer || ls /usr/local/cuda/bin/compute-sanitizer 2>/dev/null | head -n 1)
nvidia-smi --query-gpu=name,driver_version --format=csv | tee $R/gpu.txt
for tool in ${TOOLS-memcheck initcheck}; do
  timeout 80 $SAN --tool $tool --error-exitcode 9 $B/breach_gpu_tests --gtest_filter='Scenes/*' > $R/$tool.log 2>&1
  echo "$tool rc=$?"; grep -E "ERROR SUMMARY|^\[  (PASSED|FAILED)" $R/$tool.log | tail -n 3
  tar czf $OUT/call5.tgz -C /tmp call5
done
# INITCHECK_SUMMARY=1 (call 6): initcheck once more, its reports counted by kind and kernel
# (addresses masked), since the first 100 it prints are all device-to-device copies.
if [ "${INITCHECK_SUMMARY:-0}" = 1 ]; then
  timeout 100 $SAN --tool initcheck --show-backtrace no --print-limit 100000000 $B/breach_gpu_tests \
    --gtest_filter='Scenes/*' 2>&1 | grep -E "Uninitialized|^=========     at |in void" |
    sed -E 's/0x[0-9a-f]+/ADDR/g; s/\(.*//' | sort | uniq -c | sort -rn | head -n 40 > $R/initcheck_summary.txt
  cat $R/initcheck_summary.txt
  tar czf $OUT/call5.tgz -C /tmp call5
fi
