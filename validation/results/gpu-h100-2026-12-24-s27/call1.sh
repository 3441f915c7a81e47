#!/usr/bin/env bash
# Session 27, device call 1. Run from the repository root on the device machine, carrying
# .device-carry-packed made by
#   bash .ci/device-pack build-cuda head=/tmp/head26 ieee=/tmp/ieee26/build
# with
#   breach       this session's build: session 26's code (Fourtakas' hydrostatic term by its
#                series, the non-Newtonian force pass loading the neighbour's viscosity, the
#                symmetric strain-rate sums, the Verlet-filter default) plus the list build in
#                lanes (run.cuda_list_lanes, default 1 = off); CMAKE_CUDA_ARCHITECTURES=90-real
#   breach_head  ed261c9, the build session 25 left (powf; arch 90)
#   breach_ieee  session 26's code (618335c) with -DBREACH_CUDA_FAST_ARITHMETIC=OFF (IEEE
#                division and sqrt, no flushed denormals), 90-real
# Stages, most wanted first; /tmp/call1 is packed into $OUT/call1.tgz as each ends (beside the
# helper scripts' own ab.tgz and check.tgz; at most 8 files come back):
#  1. the gpu tests on breach (all but the whole-run CpuGpuRun; CudaListLanes is new);
#  2. the three executables in turns, two rounds: the Carbopol and water gates with mDBC,
#     and the 107 k DualSPHysics case;
#  3. the list build's lanes (run.cuda_list_lanes 1 against 0 = auto) in one executable:
#     bench rows and whole runs of the DualSPHysics case at 107 k (DBC, mDBC) to 0.4 s;
#  4. the 3D water gate's whole run to 0.8 s, breach and breach_ieee, twice each: the front
#     series CpuGpuRun compares with the CPU's;
#  5. the walls' second list (run.node_lists = on) on the two gates, breach and breach_head;
#  6. the scaling series (0.1 M to 10 M), breach, 100 steps, list lanes 1 and auto;
#  7. Nsight Compute's kernel tables: the Carbopol gate with node lists off and on, and
#     dsph_107k with list lanes 1 and auto.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=120 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
grep -E "^\[  (PASSED|FAILED) |FAILED  \]|tests ran" $R/gpu_tests.log | head -n 20
snap; echo "== t=$SECONDS ab rows"
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_107k TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS list lanes"
mkdir -p $R/lanes
for r in 1 2; do
  for l in 1 0; do
    $B/breach bench --backend cuda --steps 300 --warmup 30 --only dsph_107k,dsph_107k_mdbc,scaling_0.1m,carbopol_gate_300k_mdbc \
      --set run.cuda_list_lanes=$l --csv $R/lanes/bench_l${l}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
    for b in dbc mdbc; do
      timeout 60 $B/breach run cases/dambreak3d_dsph.toml --backend cuda --set run.dp=0.011 --set run.t_end=0.4 \
        --set output.snapshot_interval=0 --set physics.boundary=$b --set run.cuda_list_lanes=$l \
        --out /tmp/lanes_${b}_l${l}_r$r > /dev/null 2>&1
      echo "whole $b lanes=$l r$r rc=$? $(grep -oE '"(wall_seconds|steps|builds|steps_per_build|list_build_lanes|particle_steps_per_second)": [0-9.e+]*' /tmp/lanes_${b}_l${l}_r$r/summary.json | tr '\n' ' ')"
      cp /tmp/lanes_${b}_l${l}_r$r/summary.json $R/lanes/summary_${b}_l${l}_r$r.json
    done
  done
done 2>&1 | tee $R/lanes/log.txt
snap; echo "== t=$SECONDS whole-run fronts"
for r in 1 2; do
  for exe in breach breach_ieee; do
    timeout 60 $B/$exe run cases/gate3d_water.toml --backend cuda --set output.snapshot_interval=0 \
      --set run.t_end=0.8 --out /tmp/front_${exe}_$r > /tmp/front_${exe}_$r.log 2>&1
    echo "front $exe $r rc=$? $(grep -o '"wall_seconds": [0-9.]*' /tmp/front_${exe}_$r/summary.json)"
    cp /tmp/front_${exe}_$r/probes/front.csv $R/front_${exe}_$r.csv
  done
done
snap; echo "== t=$SECONDS ab node lists"
mv $B/breach_ieee /tmp/
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc SETS="run.node_lists=on" TAG=nl bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS scaling"
for l in 1 0; do
  timeout 150 $B/breach bench --backend cuda --steps 100 --warmup 30 --only scaling --set run.cuda_list_lanes=$l \
    --csv $R/scaling_l$l.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  snap
done
echo "== t=$SECONDS kernel tables"
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -n 1)
for run in carbopol_gate_300k_mdbc:run.node_lists=off carbopol_gate_300k_mdbc:run.node_lists=on \
           dsph_107k:run.cuda_list_lanes=1 dsph_107k:run.cuda_list_lanes=0; do
  bench=${run%%:*} set=${run##*:} tag=${bench}_${set#run.}
  timeout 100 $NCU --clock-control none --metrics gpu__time_duration.sum --csv --launch-skip 600 --launch-count 200 \
    $B/breach bench --backend cuda --only $bench --steps 80 --warmup 40 --set $set \
    > $R/ncu_$tag.csv 2> $R/ncu_$tag.err
  echo "ncu $tag rc=$?"
  python3 validation/scripts/ncu_kernel_table.py $R/ncu_$tag.csv | head -n 16
  snap
done
echo "== t=$SECONDS done"
