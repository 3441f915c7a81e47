#!/usr/bin/env bash
# Session 26, the short form of call1.sh for the ~200 s of device time left after the refused
# starts: the same carry and executables (call1.sh says what they are), stages reordered so
# that the timings come first.
#  1. breach against breach_head on the two gates, one round, then breach with the walls'
#     second list on the Carbopol gate;
#  2. the gpu tests on breach (all but the whole-run CpuGpuRun);
#  3. the 3D water gate's whole run to 0.8 s, breach and breach_ieee;
#  4. the rest of call1.sh's A/B: the three executables, the 107 k case, a second round.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
bench() {  # EXE TAG [--set K=V]...
  local exe=$1 tag=$2; shift 2
  $B/$exe bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc,water_gate_300k_mdbc "$@" \
    --csv $R/${tag}_$exe.csv 2>&1 | tail -n +2 | grep -v "^/tmp" | sed "s/^/$tag $exe /"
}
echo "== t=$SECONDS gates"
bench breach r1; bench breach_head r1; bench breach nl_on --set run.node_lists=on
snap; echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=70 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
snap; echo "== t=$SECONDS whole-run fronts"
for exe in breach breach_ieee; do
  timeout 40 $B/$exe run cases/gate3d_water.toml --backend cuda --set output.snapshot_interval=0 \
    --set run.t_end=0.8 --out /tmp/front_$exe > /tmp/front_$exe.log 2>&1
  echo "front $exe rc=$? $(grep -o '"wall_seconds": [0-9.]*' /tmp/front_$exe/summary.json)"
  cp /tmp/front_$exe/probes/front.csv $R/front_$exe.csv
  snap
done
echo "== t=$SECONDS more rows"
bench breach_head nl_on --set run.node_lists=on; bench breach r2; bench breach_head r2; bench breach_ieee r1
snap; echo "== t=$SECONDS done"
