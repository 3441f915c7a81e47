#!/usr/bin/env bash
# Session 26, device call 2, right after call 1, carrying .device-carry-packed2 made by
#   bash .ci/device-pack build-cuda ieee=/tmp/ieee26/build   (then moved to .device-carry-packed2)
# with breach as in call 1 and breach_ieee its code with -DBREACH_CUDA_FAST_ARITHMETIC=OFF (IEEE
# division and sqrt, no flushed denormals), both 90-real.
#  1. the 3D water gate's whole run to 0.8 s, breach and breach_ieee, twice each: the front
#     series that CpuGpuRun compares with the CPU's;
#  2. breach against breach_ieee, one round: what IEEE arithmetic costs;
#  3. Nsight Compute's kernel table of the Carbopol gate with the walls' second list on;
#  4. the scaling series' 0.1 M and 0.3 M points, one round.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed2/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call2
snap() { tar czf $OUT/call2.tgz -C /tmp call2; }  # $OUT/call2.tgz after each stage (at most 8 files come back)
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
snap; echo "== t=$SECONDS whole-run fronts"
for r in 1 2; do
  for exe in breach breach_ieee; do
    timeout 60 $B/$exe run cases/gate3d_water.toml --backend cuda --set output.snapshot_interval=0 \
      --set run.t_end=0.8 --out /tmp/front_${exe}_$r > /tmp/front_${exe}_$r.log 2>&1
    echo "front $exe $r rc=$? $(grep -o '"wall_seconds": [0-9.]*' /tmp/front_${exe}_$r/summary.json)"
    cp /tmp/front_${exe}_$r/probes/front.csv $R/front_${exe}_$r.csv
  done
done
snap; echo "== t=$SECONDS ab ieee"
rm -rf /tmp/ab
ROUNDS=1 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_107k,dsph_1m TAG=ieee bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS ncu"
KERNEL_ROWS=carbopol_gate_300k_mdbc SETS="run.node_lists=on" STAGES=K bash .ci/device-check
cp /tmp/check/ncu_* $R/ 2>/dev/null
snap; echo "== t=$SECONDS ab scaling"
mv $B/breach_ieee /tmp/
rm -rf /tmp/ab
ROUNDS=1 BENCH_STEPS=100 BENCHES=scaling_0.1m,scaling_0.3m TAG=scaling bash .ci/device-ab
cp -r /tmp/ab $R/scaling_ab
snap; echo "== t=$SECONDS done"
