#!/usr/bin/env bash
# Session 24, device call 1: the gpu tests, then the A/B of the non-Newtonian force pass's
# compiled route (run.force_route auto against generic, one executable) and of four candidates
# per iteration (breach_w4: BREACH_FORCE_WALK_PAIRS=4 with 7 blocks for the artificial pass,
# BREACH_RATE_WALK_PAIRS=4 with 6 blocks for the strain-rate pass), with Nsight Compute's kernel
# times (stage K). Run from the repository root on the device machine, carry .device-carry-packed
# (bash .ci/device-pack build-cuda w4=/tmp/build-w4).
set -uo pipefail
tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
GPU_TIMEOUT=200 STAGES=T bash .ci/device-check
BENCHES="dsph_107k,dsph_107k_mdbc,carbopol_gate_300k_mdbc" ROUNDS=2 TAG=w4 bash .ci/device-ab
mkdir -p /tmp/route
for r in 1 2; do for route in auto generic; do
  echo "== route $route round $r"
  $B/breach bench --backend cuda --steps 300 --warmup 30 --only carbopol_gate_300k_mdbc \
    --set run.force_route=$route --csv /tmp/route/route_${route}_r$r.csv 2>&1 | tail -n +2 | grep -v "^/tmp"
done; done
tar czf $OUT/route.tgz -C /tmp route
# The 3D tank against resolution at this build (validation/tank_resolution.sh, the GPU).
mkdir -p /tmp/tank
BREACH_COMMIT=1eda239 BACKEND=cuda timeout 180 bash validation/tank_resolution.sh .device-carry/bin /tmp/tank/runs > /tmp/tank/log.txt 2>&1
echo "tank resolution rc=$?"; tail -n 12 /tmp/tank/log.txt
cp validation/results/boundaries/tank_resolution.* /tmp/tank/ 2>/dev/null
for d in /tmp/tank/runs/*/; do cp "$d/summary.json" "/tmp/tank/$(basename $d).summary.json" 2>/dev/null; done
tar czf $OUT/tank.tgz -C /tmp tank/log.txt $(cd /tmp && ls tank/*.md tank/*.csv tank/*.json 2>/dev/null)
STAGES=K KERNEL_ROWS="carbopol_gate_300k_mdbc" bash .ci/device-check
