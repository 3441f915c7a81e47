#!/usr/bin/env bash
# Issue 3 on a CPU: the Carbopol Poiseuille at b/40 (dp = 1.25 mm) with the non-Newtonian
# options (normalised kernel moments, distance-weighted wall mirror), to t = 1.6 s, resumable.
#
# The channel is 10 dp long in x (12.5 mm) instead of the scene's 40 dp (50 mm). The
# start is a lattice of period dp in x and the flow is a set of layers sliding along x, so a
# periodic channel of any whole number of dp holds the same solution; 10 dp is the shortest
# one the solver accepts (3 kernel supports, core/solver/setup.cpp). It is 4x cheaper. With
# compensated positions (the default) the layers stay ordered, so nothing breaks the
# symmetry: at b/20, 10 dp and 20 dp long agree to 6e-8 m/s in every layer's mean speed at
# 0.1 s (validation/results/cpu-2026-12-21/poiseuille_b40_cpu.md). The neighbour list is on:
# with the strain-rate pass's second walk it is 1.4x faster on this 2D channel on the CPU.
#
# Usage: bash validation/scripts/poiseuille_b40_cpu.sh [BUILD_DIR] [RUN_DIR]
#   (default build, runs/b40_nd_short; run again to resume from the last checkpoint)
# Then:  /usr/bin/python3 validation/scripts/poiseuille_report.py --history --out OUT_DIR RUN_DIR:LABEL
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
run=${2:-runs/b40_nd_short}
if [ -f "$run/checkpoint.h5" ]; then
  exec "$build/breach" run --resume "$run" --backend cpu
fi
exec "$build/breach" run cases/poiseuille2d_carbopol.toml --out "$run" --backend cpu \
  --set run.dp=0.00125 --set run.t_end=1.6 --set output.snapshot_interval=0.1 \
  --set run.checkpoint_interval=0.1 --set physics.viscous_moments=normalised \
  --set physics.wall_mirror=distance --set run.neighbour_list=on \
  --set 'domain.max=[0.0125,0,0.07]' --set 'wall.0.max=[0.0125,0,0.05]' \
  --set 'fluid.0.max=[0.0125,0,0.05]'
