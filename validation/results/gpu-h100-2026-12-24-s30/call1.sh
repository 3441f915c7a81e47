#!/usr/bin/env bash
# Session 30, device call 1: the wall passes launched over the boundary particles only
# (passes::OnBoundary, core/neighbours/cell_list.h) and the step overlap without its copy of
# the walls' values (Engine::boundary_values_at_state), against 4a13c82 (session 29's last
# commit). Carry .device-carry-packed made by
#   NO_TESTS=1 bash .ci/device-pack build-cuda c0=/tmp/c0
# with breach = this session's build and breach_c0 = 4a13c82 (three executables with the gpu
# tests' would pass the device tool's 64 MiB; the tests run in the next call). Stages
# (results in /tmp/call1, packed into $OUT/call1.tgz after each):
#  1. breach against breach_c0 in turns, two rounds, 300 steps after 30, the step overlap as
#     each build's default;
#  2. this build with run.step_overlap on and off in turns, two rounds, behind mDBC and ghost
#     walls;
#  3. this build with run.cuda_boundary_lanes = 8 and 16 at 107 k (the fluid's threads no
#     longer multiply with the lanes);
#  4. Nsight Compute's kernel table of dsph_107k_mdbc, both builds (MdbcPass per launch).
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call1
snap() { tar czf $OUT/call1.tgz -C /tmp call1; }
mkdir -p $R
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
snap; echo "== t=$SECONDS ab rows"
ROWS=dsph_107k,dsph_107k_mdbc,dsph_107k_mdbc_predictor,dsph_107k_ghost,dsph_1m_mdbc,carbopol_gate_300k_mdbc,water_gate_300k_mdbc
ROUNDS=2 BENCHES=$ROWS TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS step overlap on / off"
OROWS=dsph_107k_mdbc,dsph_107k_mdbc_predictor,dsph_107k_ghost,carbopol_gate_300k_mdbc,water_gate_300k_mdbc
for r in 1 2; do
  for o in on off; do
    echo "-- round $r overlap $o"
    $B/breach bench --backend cuda --steps 300 --warmup 30 --only $OROWS --set run.step_overlap=$o \
      --csv $R/overlap_${o}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  done
  snap
done
echo "== t=$SECONDS module-pass lanes (auto gives 4 at 107 k)"
LROWS=dsph_107k_mdbc,dsph_107k_mdbc_predictor,dsph_107k_ghost
for r in 1 2; do
  for l in 8 16; do
    echo "-- round $r lanes $l"
    $B/breach bench --backend cuda --steps 300 --warmup 30 --only $LROWS --set run.cuda_boundary_lanes=$l \
      --csv $R/blanes_${l}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
  done
  snap
done
echo "== t=$SECONDS ncu"
NCU=$(command -v ncu || ls /opt/nvidia/nsight-compute/*/ncu /usr/local/cuda/bin/ncu 2>/dev/null | head -n 1)
for exe in breach breach_c0; do
  timeout 100 $NCU --clock-control none --metrics gpu__time_duration.sum --csv --launch-skip 600 --launch-count 200 \
    $B/$exe bench --backend cuda --only dsph_107k_mdbc --steps 80 --warmup 40 > $R/ncu_mdbc_$exe.csv 2> $R/ncu_mdbc_$exe.err
  echo "ncu $exe rc=$?"
  python3 validation/scripts/ncu_kernel_table.py $R/ncu_mdbc_$exe.csv | head -n 8
done
snap; echo "== t=$SECONDS done"
