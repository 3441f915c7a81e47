#!/usr/bin/env bash
# Session 30, device call 3 (an H100, as call 2): the final build against 4a13c82 in turns, and
# the whole runs behind which issue 5's mDBC ratio stands, three rounds. Carry
# .device-carry-packed made by `NO_TESTS=1 bash .ci/device-pack build-cuda c0=/tmp/c0`.
#  1. breach against breach_c0, two rounds, 300 steps after 30 (each build's defaults);
#  2. whole runs of the DualSPHysics case at 107 k to t = 0.4 s, DBC, mDBC and mDBC once per
#     step, three rounds in turns (summaries in whole/).
set -uo pipefail
rm -rf .device-carry && tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
R=/tmp/call3
snap() { tar czf $OUT/call3.tgz -C /tmp call3; }
mkdir -p $R/whole
nvidia-smi --query-gpu=name,driver_version,clocks.max.sm --format=csv | tee $R/gpu.txt
echo "== t=$SECONDS ab rows"
ROWS=dsph_107k,dsph_107k_mdbc,dsph_107k_mdbc_predictor,dsph_107k_ghost,dsph_1m,dsph_1m_mdbc,carbopol_gate_300k_mdbc,water_gate_300k_mdbc
ROUNDS=2 BENCHES=$ROWS TAG=rows bash .ci/device-ab
cp -r /tmp/ab $R/
snap; echo "== t=$SECONDS whole runs"
for r in 1 2 3; do
  for b in dbc mdbc mdbc_predictor; do
    extra=(--set physics.boundary=${b%_predictor})
    [ $b = mdbc_predictor ] && extra+=(--set physics.boundary_update=predictor)
    timeout 60 $B/breach run cases/dambreak3d_dsph.toml --backend cuda --set run.dp=0.011 --set run.t_end=0.4 \
      --set output.snapshot_interval=0 "${extra[@]}" --out /tmp/w_${b}_$r > /dev/null 2>&1
    echo "round $r $b rc=$? $(grep -oE '"(wall_seconds|steps|particle_steps_per_second|queued|redone)": [0-9.e+]*' /tmp/w_${b}_$r/summary.json | tr '\n' ' ')"
    cp /tmp/w_${b}_$r/summary.json $R/whole/summary_${b}_r$r.json
  done
done 2>&1 | tee $R/whole/log.txt
snap; echo "== t=$SECONDS done"
