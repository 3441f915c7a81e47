#!/usr/bin/env bash
# Issue 3 on the device machine: the Carbopol Poiseuille at b/40 (dp = 1.25 mm) with the
# non-Newtonian options (normalised kernel moments, distance-weighted wall mirror), to
# t = 1.6 s, resumable across calls; optionally the gpu tests and memcheck beside it.
# Usage (device, after `bash .ci/device-pack build-cuda`, carry .device-carry-packed and,
# when resuming, runs/b40_nd):  bash validation/scripts/device_poiseuille_b40.sh LIMIT_S [tests]
set -uo pipefail
cd "$(dirname "$0")/../.."
[ -d .device-carry ] || tar xzf .device-carry-packed/carry.tgz
export LD_LIBRARY_PATH=$PWD/.device-carry/lib:${LD_LIBRARY_PATH:-} BREACH_SOURCE_DIR=$PWD
B=$PWD/.device-carry/bin
limit=${1:-540}
mkdir -p runs
if [ -f runs/b40_nd/checkpoint.h5 ]; then
  args=(run --resume runs/b40_nd --backend cuda)
else
  args=(run cases/poiseuille2d_carbopol.toml --out runs/b40_nd --backend cuda
        --set run.dp=0.00125 --set run.t_end=1.6 --set output.snapshot_interval=0.1
        --set run.checkpoint_interval=0.1 --set physics.viscous_moments=normalised
        --set physics.wall_mirror=distance)
fi
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader | tee -a runs/b40_nd.log
( timeout $limit $B/breach "${args[@]}" >> runs/b40_nd.log 2>&1; echo "breach rc=$?" >> runs/b40_nd.log ) &
runner=$!
# what has been written so far comes back even if the call is cut short (every 60 s)
( while sleep 60; do tar czf $OUT/b40_nd.tgz.part runs/b40_nd runs/b40_nd.log 2>/dev/null && mv $OUT/b40_nd.tgz.part $OUT/b40_nd.tgz; done ) &
saver=$!
if [ "${2:-}" = tests ]; then
  STAGES="4" MEMCHECK_FILTER='-CpuGpuRun.*' MEMCHECK_TIMEOUT=200 bash .ci/device-perf
fi
wait $runner; kill $saver 2>/dev/null
wait
tail -n 5 runs/b40_nd.log
tar czf $OUT/b40_nd.tgz runs/b40_nd runs/b40_nd.log
