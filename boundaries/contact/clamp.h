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

// The constraint itself, for fluid particle p (velocity v; Verlet's level n in v_prev, or
// null) against the wall surface point of boundary particle pw (its position now) with ghost
// offset g: whether it acted. v_wall: the wall's velocity (its body's, 0 for fixed walls).
BREACH_HD bool clamp_to_wall(Real4& p, Real4& v, Real4* v_prev, const Real4& pw, const Real4& g, Vec3 v_wall,
                             real s_min, real depth_max) {
  const Vec3 xs{pw.x + real(0.5) * g.x, pw.y + real(0.5) * g.y, pw.z + real(0.5) * g.z};
  const real inv = real(1) / sqrtf(g.x * g.x + g.y * g.y + g.z * g.z);
  const Vec3 n{g.x * inv, g.y * inv, g.z * inv};
  const real s = dot(xyz(p) - xs, n);
  if (s >= s_min || s < -depth_max) return false;
  const real push = s_min - s;
  p.x += push * n.x;
  p.y += push * n.y;
  p.z += push * n.z;
  remove_approach(v, v_wall, n);
  if (v_prev) remove_approach(*v_prev, v_wall, n);
  return true;
}

}  // namespace breach
