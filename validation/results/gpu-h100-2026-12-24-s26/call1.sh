#!/usr/bin/env bash
# Session 26, device call 1 (one call: the session's device time went to refused starts).
# Run from the repository root on the device machine, carrying .device-carry-packed made by
#   bash .ci/device-pack build-cuda head=/tmp/head26 ieee=/tmp/ieee26/build
# with
#   breach       this session's build (e97be47): Fourtakas' hydrostatic term by its series
#                (core/physics/hydrostatic_density.h), the non-Newtonian force pass loading
#                the neighbour's viscosity with its other fields, and the strain-rate walk
#                summing the gradient's symmetric part; CMAKE_CUDA_ARCHITECTURES=90-real
#   breach_head  ed261c9, the build session 25 left (powf; arch 90)
#   breach_ieee  breach's code (e97be47) with -DBREACH_CUDA_FAST_ARITHMETIC=OFF (IEEE division and sqrt,
#                no flushed denormals), 90-real
# Stages, most wanted first; /tmp/call1 is packed into $OUT/call1.tgz as each ends (beside the
# helper scripts' own ab.tgz, check.tgz, kernel_sweep.tgz; at most 8 files come back):
#  1. the gpu tests on breach (all but the whole-run CpuGpuRun);
#  2. the three executables in turns, two rounds: the Carbopol and water gates with mDBC
#     (Fourtakas diffusion: the series' rows), and the 107 k DualSPHysics case (no diffusion);
#  3. the 3D water gate's whole run to 0.8 s, breach and breach_ieee, twice each: the front
#     series CpuGpuRun compares with the CPU's;
#  4. the walls' second list (run.node_lists = on) on the two gates, breach and breach_head,
#     two rounds;
#  5. Nsight Compute's kernel table of the Carbopol gate (200 kernels after the warm-up):
#     breach, breach_head, and breach with the second list on;
#  6. the scaling series (0.1 M to 10 M), breach, 100 steps.
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS gpu tests"
GPU_TIMEOUT=90 STAGES=T bash .ci/device-check
cp /tmp/check/gpu_tests.log $R/ 2>/dev/null
snap; echo "== t=$SECONDS ab rows"
ROUNDS=2 BENCHES=carbopol_gate_300k_mdbc,water_gate_300k_mdbc,dsph_107k TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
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
snap; echo "== t=$SECONDS kernel tables"
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -n 1)
for run in breach:off breach_head:off breach:on; do
  exe=${run%%:*} nl=${run##*:}
  timeout 100 $NCU --clock-control none --metrics gpu__time_duration.sum --csv --launch-skip 600 --launch-count 200 \
    $B/$exe bench --backend cuda --only carbopol_gate_300k_mdbc --steps 80 --warmup 40 --set run.node_lists=$nl \
    > $R/ncu_${exe}_nl_$nl.csv 2> $R/ncu_${exe}_nl_$nl.err
  echo "ncu $exe node_lists=$nl rc=$?"
  python3 validation/scripts/ncu_kernel_table.py $R/ncu_${exe}_nl_$nl.csv | head -n 16
  snap
done
echo "== t=$SECONDS scaling"
timeout 150 $B/breach bench --backend cuda --steps 100 --warmup 30 --only scaling --csv $R/scaling.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
snap; echo "== t=$SECONDS done"
