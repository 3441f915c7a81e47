#!/usr/bin/env python3
"""The pressure gradient of a hydrostatic tank at rest (2D or 3D) against rho0 g, split into its parts.

    python3 tank_slope.py RUN_DIR[:LABEL] ...

Each RUN_DIR is a `breach run` of cases/hydrostatic2d.toml or hydrostatic3d.toml (or a --set variant: other walls, a
lid, hdp, coefsound). For the last snapshot it fits p = a + s z by least squares to the fluid
particles of the centre strip (0.3 < x/L < 0.7, and 0.3 < y/W < 0.7 in 3D) from 2h above the bed to 2h below the
still-water height H, and prints the slope's excess over rho0 g, -s / (rho0 g) - 1, beside
two predictions that share no code with Breach:
  - the lattice's kernel gradient moment M = -(1/dim) sum_j V_j r_ij . grad W_ij (Wendland C2,
    a square lattice of spacing dp, V_j = dp^dim): a linear pressure field comes out of the
    symmetric pressure term as M grad p, so at rest the particles' pressures must rise with
    depth 1/M times faster than rho0 g to carry the weight: excess 1/M - 1;
  - the fluid's own compressibility: a Tait fluid at rest has dp/dz = -rho(z) g, so the mean
    of (rho - rho0)/rho0 over the fitted strip, about g (H - z_mid) / c0^2.
It also prints the mean offset of the lowest fluid row's pressure from rho0 g (H - z), in % of
rho0 g H (the figure the boundary report calls the bed row's mean), and the level at which the
fitted line reaches p = 0, in dp above H, beside the upper edge of the top row of particles (top
row's centre + dp/2): the level the free surface (or a lid) sets, which with the slope makes
the bed row's offset.
Needs numpy, h5py and tomllib (Python >= 3.11).
"""
import argparse
import glob
import math
import sys

import h5py
import numpy as np

try:
    import tomllib
except ImportError:  # Python < 3.11
    import tomli as tomllib


def wendland_moment(dim, h_over_dp):
    """-(1/dim) sum_j V_j r_ij . grad W_ij on a square lattice (units of dp)."""
    h = h_over_dp
    n = int(math.ceil(2 * h)) + 1
    ax = np.arange(-n, n + 1, dtype=float)
    grids = np.meshgrid(*([ax] * dim), indexing="ij")
    r = np.sqrt(sum(g * g for g in grids)).ravel()
    alpha = 7 / (4 * math.pi * h**2) if dim == 2 else 21 / (16 * math.pi * h**3)
    q = r / h
    m = (q > 0) & (q < 2)
    dwdr = alpha * (-5 * q[m]) * (1 - q[m] / 2) ** 3 / h  # W = alpha (1 - q/2)^4 (2q + 1)
    return -np.sum(r[m] * dwdr) / dim


def analyse(run, label):
    with open(run + "/scene.toml", "rb") as f:
        sc = tomllib.load(f)
    ph, rn = sc.get("physics", {}), sc["run"]
    dim = sc["domain"]["dim"]
    if ph.get("kernel", "wendland") != "wendland":
        sys.exit(f"{run}: the moment is computed for the Wendland kernel only")
    dp = rn["dp"]
    hdp = ph["hdp"] if "hdp" in ph else ph.get("coefh", 1.0) * math.sqrt(dim)
    h = hdp * dp
    g = abs(ph.get("gravity", [0, 0, -9.81])[2])
    fluid_block = sc["fluid"][0]
    H = fluid_block["max"][2] - fluid_block["min"][2]
    z0 = fluid_block["min"][2]
    L = fluid_block["max"][0] - fluid_block["min"][0]
    x0 = fluid_block["min"][0]
    rho0 = sc["material"][0]["density"] if "material" in sc else 1000.0
    c0 = ph.get("coefsound", 20.0) * math.sqrt(g * H)
    if "speed_of_sound" in ph:
        c0 = ph["speed_of_sound"]
    snaps = sorted(glob.glob(run + "/snapshots/snap_*.h5"))
    if not snaps:
        sys.exit(f"{run}: no snapshots")
    with h5py.File(snaps[-1]) as f:
        code, pos, p = f["code"][:], f["position"][:], f["pressure"][:]
        t = float(f.attrs.get("time", float("nan")))
    fluid = code == 0
    x, z = pos[:, 0] - x0, pos[:, 2] - z0
    inner = (x > 0.3 * L) & (x < 0.7 * L)
    away = (x > 2 * h) & (x < L - 2 * h)
    if dim == 3:  # the centre column in y as well
        W = fluid_block["max"][1] - fluid_block["min"][1]
        y = pos[:, 1] - fluid_block["min"][1]
        inner &= (y > 0.3 * W) & (y < 0.7 * W)
        away &= (y > 2 * h) & (y < W - 2 * h)
    strip = fluid & inner & (z > 2 * h) & (z < H - 2 * h)
    s, a = np.polyfit(z[strip], p[strip], 1)
    excess = -s / (rho0 * g) - 1
    moment = wendland_moment(dim, hdp)
    compress = np.mean(g * (H - z[strip]) / c0**2)
    zmin = z[fluid].min()
    bed = fluid & (z < zmin + 0.5 * dp) & away
    bed_off = np.mean(p[bed] - rho0 * g * (H - z[bed])) / (rho0 * g * H)
    level = (-a / s - H) / dp  # where the fitted line reaches p = 0, above the block's top, in dp
    top = (z[fluid & inner].max() + 0.5 * dp - H) / dp  # the top row's upper edge, in dp
    # The bed row's offset, split exactly: the interior slope's share, the level's share and the
    # bed row's own departure from the interior line (what the wall adds).
    zb = np.mean(z[bed])
    part_slope = excess * (H - zb) / H
    part_level = (1 + excess) * level * dp / H
    part_wall = np.mean(p[bed] - (a + s * z[bed])) / (rho0 * g * H)
    print(f"{label}: t = {t:.2f} s, h = {hdp:.3f} dp, c0 = {c0:.1f} m/s: interior slope excess {100 * excess:+.3f} %; "
          f"lattice moment M = {moment:.5f} gives {100 * (1 / moment - 1):+.3f} %, compressibility "
          f"{100 * compress:+.3f} %, sum {100 * (1 / moment - 1 + compress):+.3f} %; bed row mean "
          f"{100 * bed_off:+.3f} % of rho0 g H; the fit reaches p = 0 at H {level:+.3f} dp (top row's upper "
          f"edge at H {top:+.3f} dp); bed row = slope {100 * part_slope:+.3f} + level {100 * part_level:+.3f} "
          f"+ wall {100 * part_wall:+.3f} %")
    return dict(label=label, excess=excess, moment=moment, compress=compress, bed=bed_off, level=level, top=top,
                part_slope=part_slope, part_level=part_level, part_wall=part_wall)


def surface(run, label):
    """The free surface in every snapshot, in dp against H: the mean of the centre's top row
    (particles within dp/2 of the highest one there, 0.3 to 0.7 of the width; the row's upper
    edge, centre + dp/2), the same for the top row within 2 dp of the x walls, and the highest
    particle within 2 dp of any side wall (upper edge). A sloshing mode shows as the centre
    and the walls moving in opposite phase."""
    with open(run + "/scene.toml", "rb") as f:
        sc = tomllib.load(f)
    dim, dp = sc["domain"]["dim"], sc["run"]["dp"]
    fb = sc["fluid"][0]
    H, L = fb["max"][2] - fb["min"][2], fb["max"][0] - fb["min"][0]
    W = fb["max"][1] - fb["min"][1]
    print(f"{label}: t, centre top row, top row by the x walls, highest by a side wall (dp above H)")
    for snap in sorted(glob.glob(run + "/snapshots/snap_*.h5")):
        with h5py.File(snap) as f:
            code, pos, t = f["code"][:], f["position"][:], float(f.attrs.get("time", float("nan")))
        fl = code == 0
        x, y, z = pos[fl, 0] - fb["min"][0], pos[fl, 1] - fb["min"][1], pos[fl, 2] - fb["min"][2]
        inner = (x > 0.3 * L) & (x < 0.7 * L)
        by_x = (x < 2 * dp) | (x > L - 2 * dp)
        by_side = by_x.copy()
        if dim == 3:
            inner &= (y > 0.3 * W) & (y < 0.7 * W)
            by_side |= (y < 2 * dp) | (y > W - 2 * dp)

        def row(m):
            return (np.mean(z[m & (z > z[m].max() - 0.5 * dp)]) + 0.5 * dp - H) / dp

        print(f"  {t:.4f} s: {row(inner):+.3f}  {row(by_x):+.3f}  {(z[by_side].max() + 0.5 * dp - H) / dp:+.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--surface", action="store_true",
                    help="instead: the free surface's height in every snapshot (centre and walls)")
    ap.add_argument("runs", nargs="+")
    args = ap.parse_args()
    for r in args.runs:
        run, _, label = r.partition(":")
        label = label or run.rstrip("/").split("/")[-1]
        (surface if args.surface else analyse)(run.rstrip("/"), label)


if __name__ == "__main__":
    main()
