// Breach: the pieces of the wall-contact clamp (boundaries/contact/wall_contact.h) that its
// two callers share: the search for the nearest wall surface point over a fluid particle's
// boundary neighbours, and the constraint against it. Kept apart from wall_contact.h so that
// the Symplectic corrector (core/time/integrators.h), which applies the constraint, and the
// force pass (core/physics/interaction.h), which does the search, need nothing else of it.
#pragma once

#include "core/exec/hd.h"

namespace breach {

// The nearest wall surface point among a fluid particle's boundary neighbours, as a walk
// over them meets them (add), and over the lanes of a group (reduce). Equal distances are
// common (a fluid particle on the bisector of a corner, lattice walls), and the wall they pick
// decides the push, so ties go to the lowest boundary index j, whatever the lanes and the order
// of the walk. Shared by the clamp's own pass (WallContactPass, Verlet) and the Symplectic
// corrector's force pass, which finds the wall while it walks the same neighbours
// (InteractionParams::contact_wall, core/physics/interaction.h).
struct NearestSurface {
  real best = real(3.0e38);  // |x - x_s|^2 of the nearest surface point so far, m^2
  int j = 0x7fffffff;        // its boundary particle (0x7fffffff: none)
  // g: the ghost offset of boundary neighbour j at x_j (0: no wetted surface, skipped).
  BREACH_HD void add(int jj, Vec3 x, const Real4& pj, const Real4& g) {
    const real gl2 = g.x * g.x + g.y * g.y + g.z * g.z;
    if (gl2 == real(0)) return;
    const Vec3 s{pj.x + real(0.5) * g.x, pj.y + real(0.5) * g.y, pj.z + real(0.5) * g.z};
    const real d2 = norm2(x - s);
    if (d2 < best || (d2 == best && jj < j)) {
      best = d2;
      j = jj;
    }
  }
  // Every lane of the group takes part in both exchanges; all end with the group's answer.
  BREACH_HD void reduce(const Lanes& ln) {
    if (ln.count <= 1) return;
    const real nearest = lane_min(best, ln);
    j = lane_min(best == nearest ? j : 0x7fffffff, ln);
    best = nearest;
  }
  BREACH_HD bool found() const { return j != 0x7fffffff; }
};

// v -= ((v - v_wall) . n) n when that is negative (towards the wall); density untouched.
BREACH_HD void remove_approach(Real4& v, Vec3 v_wall, Vec3 n) {
  const real u = dot(xyz(v) - v_wall, n);
  if (u >= 0) return;
  v.x -= u * n.x;
  v.y -= u * n.y;
  v.z -= u * n.z;
}

// The signed distance of x to the wall at boundary particle pw's surface point
// x_s = x_b + g / 2, and the direction u in which it grows (the push's direction).
//  * A face (g.w = 0): the tangent plane, s = (x - x_s) . n, u = n = g / |g|.
//  * A convex edge (g.w = k + 1: edges[k] = its unit axis a, zero at a vertex, and
//    cos beta in w; boundaries/normals/normals.h rule 5): n is the bisector, and the two faces'
//    normals are u_A,B = cos beta n +- sin beta m, m the unit direction of r's part across n
//    (r = x - x_s with its part along a removed, so the edge is a line, not a point). In the
//    cone between u_A and u_B the nearest wall point is the edge: s = |r|, u = r / |r|.
//    Outside it, the face r leans toward: s = r . u_A, u = u_A; behind both faces this is the
//    larger of the two planes' distances, the signed distance into a convex corner.
//    The tangent plane with the bisector n instead reaches into the fluid in front of both
//    faces: the 3D water gate's lower edge kicked fluid 0.4 dp in front of the gate's face
//    1.4 mm back and down in one step (dp = 10 mm; session 30,
//    validation/results/cpu-2026-12-24-s30/clamp_jumps_gate3d_water_mdbc_dp10.txt).
//    Exact in 2D; at a vertex of three faces the cone is an approximation.
struct WallDistance {
  real s;  // m
  Vec3 u;  // unit
};

BREACH_HD WallDistance wall_distance(Vec3 x, const Real4& pw, const Real4& g, const Real4* edges) {
  const Vec3 xs{pw.x + real(0.5) * g.x, pw.y + real(0.5) * g.y, pw.z + real(0.5) * g.z};
  const real inv = real(1) / sqrtf(g.x * g.x + g.y * g.y + g.z * g.z);
  const Vec3 n{g.x * inv, g.y * inv, g.z * inv};
  Vec3 r = x - xs;
  if (g.w == real(0) || !edges) return {dot(r, n), n};
  const Real4 e = edges[int(g.w) - 1];
  const Vec3 a = xyz(e);
  const real ra = dot(r, a);
  r = Vec3{r.x - ra * a.x, r.y - ra * a.y, r.z - ra * a.z};
  const real sn = dot(r, n);
  const Vec3 lat{r.x - sn * n.x, r.y - sn * n.y, r.z - sn * n.z};
  const real t = sqrtf(norm2(lat));
  const real cb = e.w, sb = sqrtf(rmax(real(1) - cb * cb, real(0)));
  if (t <= real(1e-6) * ((sn < 0 ? -sn : sn) + real(1e-9))) return {sn, n};  // on the bisector
  if (t * cb <= sn * sb) {                                         // the edge is nearest
    const real rl = sqrtf(sn * sn + t * t);
    return {rl, Vec3{r.x / rl, r.y / rl, r.z / rl}};
  }
  const real it = real(1) / t;
  const Vec3 u{cb * n.x + sb * lat.x * it, cb * n.y + sb * lat.y * it, cb * n.z + sb * lat.z * it};
  return {cb * sn + sb * t, u};
}

// The constraint itself, for fluid particle p (velocity v; Verlet's level n in v_prev, or
// null) against the wall surface of boundary particle pw (its position now) with ghost
// offset g and the scene's convex edges (may be null: every surface a plane): whether it
// acted. v_wall: the wall's velocity (its body's, 0 for fixed walls).
BREACH_HD bool clamp_to_wall(Real4& p, Real4& v, Real4* v_prev, const Real4& pw, const Real4& g, const Real4* edges,
                             Vec3 v_wall, real s_min, real depth_max) {
  const WallDistance w = wall_distance(xyz(p), pw, g, edges);
  if (w.s >= s_min || w.s < -depth_max) return false;
  const real push = s_min - w.s;
  p.x += push * w.u.x;
  p.y += push * w.u.y;
  p.z += push * w.u.z;
  remove_approach(v, v_wall, w.u);
  if (v_prev) remove_approach(*v_prev, v_wall, w.u);
  return true;
}

}  // namespace breach
