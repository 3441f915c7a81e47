#!/usr/bin/env python3
"""Condition numbers of the corrected (first-order) interpolation at ghost nodes.

    python3 validation/scripts/corrected_condition.py

The mDBC and ghost modules solve, at each wall particle's ghost node x_g, the moment system
(core/physics/small_solve.h)

    [ sum V W            sum V W (x_j - x_g)^T      ]
    [ sum V grad W       sum V grad W (x_j - x_g)^T ]

over the fluid neighbours j. Breach measures its condition number in the infinity norm after
making it dimensionless with h (gradient rows times h, position columns over h), so that a
full kernel support gives the identity (condition 1), and falls back to the Shepard values
above physics.corrected_condition_max (default 20). This script prints the condition number
and determinant of the matrix for fluid on a regular lattice (spacing dp, particle volume
dp^dim, Wendland C2, h = sqrt(dim) dp as in Breach's 2D and 3D scenes) in the configurations
a wall meets: a deep fluid over a flat bed, a 90-degree corner, an edge and a corner in 3D
(ghost nodes of the first three wall layers, 0.5, 1.5 and 2.5 dp from the wall surface), and
thin films of 1-3 layers on a bed, where the nodes of the deeper layers see the film from one
side only. Needs numpy.
"""
import numpy as np


def kernel(d, h, dim):
    """Wendland C2 value and dW/dr / r (so that grad W = f r) for distances d."""
    q = d / h
    a = 7.0 / (4 * np.pi * h * h) if dim == 2 else 21.0 / (16 * np.pi * h ** 3)
    w = a * np.clip(1 - q / 2, 0, None) ** 4 * (2 * q + 1)
    dw = a * (-5 * q) * np.clip(1 - q / 2, 0, None) ** 3 / h
    return w, dw / np.maximum(d, 1e-30)


def system(points, xg, dp, dim):
    h = np.sqrt(dim) * dp
    r = xg - points  # x_g - x_j
    d = np.linalg.norm(r, axis=1)
    m = d < 2 * h
    r, d = r[m], d[m]
    w, f = kernel(d, h, dim)
    gw = f[:, None] * r  # grad W with respect to x_g
    cols = np.concatenate([np.ones((len(r), 1)), -r], axis=1)  # 1, x_j - x_g
    rows = np.concatenate([w[:, None], gw], axis=1)
    a = (dp ** dim * rows).T @ cols
    s = np.diag([1.0] + [h] * dim)
    a_dimless = s @ a @ np.linalg.inv(s)
    det = np.linalg.det(a)
    cond = np.linalg.cond(a_dimless, np.inf) if abs(det) > 1e-12 else np.inf
    return cond, det, a[0, 0]


def lattice2d(nx_range, nz):
    return np.array([(i + 0.5, k + 0.5) for i in nx_range for k in range(nz)], float)


def main():
    dp = 1.0
    print("configuration                                   node (dp)      condition   det        Shepard sum")
    rows = []
    deep = np.array([(i, k + 0.5) for i in range(-10, 11) for k in range(12)], float)
    for zg in (0.5, 1.5, 2.5):
        rows.append(("2D flat bed, deep fluid", (0, zg), system(deep, np.array([0, zg]), dp, 2)))
    for nz in (3, 2, 1):
        film = np.array([(i, k + 0.5) for i in range(-10, 11) for k in range(nz)], float)
        for zg in (0.5, 1.5, 2.5):
            rows.append(("2D film of %d layer%s on a bed" % (nz, "s" if nz > 1 else ""), (0, zg),
                         system(film, np.array([0, zg]), dp, 2)))
    quad = lattice2d(range(12), 12)
    for g in [(0.5, 0.5), (1.5, 0.5), (1.5, 1.5), (2.5, 0.5)]:
        rows.append(("2D corner (fluid in x > 0, z > 0)", g, system(quad, np.array(g), dp, 2)))
    r3 = range(-6, 7)
    bed = np.array([(i, j, k + 0.5) for i in r3 for j in r3 for k in range(8)], float)
    for zg in (0.5, 1.5, 2.5):
        rows.append(("3D flat bed", (0, 0, zg), system(bed, np.array([0, 0, zg]), dp, 3)))
    edge = np.array([(i, j + 0.5, k + 0.5) for i in r3 for j in range(8) for k in range(8)], float)
    for g in [(0, 0.5, 0.5), (0, 0.5, 1.5)]:
        rows.append(("3D edge (fluid in y > 0, z > 0)", g, system(edge, np.array(g), dp, 3)))
    octant = np.array([(i + 0.5, j + 0.5, k + 0.5) for i in range(8) for j in range(8) for k in range(8)], float)
    for g in [(0.5, 0.5, 0.5), (0.5, 0.5, 2.5), (1.5, 1.5, 0.5)]:
        rows.append(("3D corner (fluid in the octant)", g, system(octant, np.array(g), dp, 3)))
    film3 = np.array([(i, j, k + 0.5) for i in r3 for j in r3 for k in range(2)], float)
    rows.append(("3D film of 2 layers on a bed", (0, 0, 2.5), system(film3, np.array([0, 0, 2.5]), dp, 3)))
    for name, node, (cond, det, shep) in rows:
        c = "%10.1f" % cond if np.isfinite(cond) and cond < 1e6 else "  singular"
        print("%-47s %-14s %s   %-9.3g  %.2f" % (name, str(node), c, det, shep))


if __name__ == "__main__":
    main()
