// Breach: wall contact, the no-penetration constraint of the mDBC and ghost modules
// (physics.wall_contact; cases/README.md). mDBC and ghost walls act on the fluid only
// through the pressure they take from it. That is what removes DBC's repulsion gap, but it
// also means nothing stops a fluid particle whose own pressure pulls it towards the wall (a
// thin, fast jet in slight tension) or whose momentum outruns the pressure rise (a splash
// hitting a corner): such particles went 3-5 dp into the bed on the coarse 2D gate scene,
// and some left the domain through the bed in the corner-impact case
// (tests/stability/test_stability.cpp). DualSPHysics 5.4 adds a velocity correction for the
// same reason (its NoPenetration option, PHYSICS.md 7.2); Breach uses a kinematic
// constraint on the fluid particle instead, after each position update:
//
//   for fluid particle i, the nearest wall surface point x_s among its boundary
//   neighbours b (x_s = x_b + g_b / 2, the midpoint of b and its ghost node; the outward
//   normal into the fluid n = g_b / |g_b|, from boundaries/normals), and its signed distance
//   s = (x_i - x_s) . n to the wall's tangent plane there. If s < s_min:
//       x_i += (s_min - s) n                                  (back to s_min off the wall)
//       u = (v_i - v_wall) . n;  if u < 0:  v_i -= u n        (approach velocity removed)
//   v_wall is the wall's velocity (its body's imposed motion, 0 for fixed walls). The
//   tangential velocity is kept (the constraint is frictionless; friction is the viscous
//   terms' business), and so is a velocity leaving the wall. Only a particle at most
//   depth_max (1 dp) behind the surface is moved: one further in came from the wall's dry
//   side (over a wall's top, say), and pulling it through the wall would be worse.
//
// s_min (physics.wall_contact_distance, default 0.25 dp) is half the distance at which
// fluid rests on a wall (0.5 dp, the lattice's half-spacing): in flows the pressure holds
// off the wall (tanks at rest, channels, slumps) the constraint never acts, which
// summary.json's wall_contacts count shows for any run. What it costs: the pass visits
// every fluid particle's boundary neighbours once per step (through the neighbour list when
// there is one: the same neighbours, and the tie rule makes the choice independent of order).
//
// The same pass serves every module that has ghost offsets (BoundaryModule::wall_contact);
// DBC has its own repulsion and no offsets.
#pragma once

#include <cstdint>

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/neighbours/neighbour_list.h"
#include "core/time/integrators.h"

// Candidates per iteration of the clamp's walk (for_each_neighbour_loading's Pairs). Four
// (70 registers) took the pass to 17.9 against 18.4 us at 107 k and left the step's time
// within noise (H100, session 23, validation/results/gpu-h100-2026-12-23-s23/ call 5): two.
#ifndef BREACH_CONTACT_WALK_PAIRS
#define BREACH_CONTACT_WALK_PAIRS 2
#endif

namespace breach {

struct WallContactPass {
  GridView grid;
  NeighbourListView nl;     // the step's neighbour list (its boundary candidates), or empty
  real s_min;               // m
  real depth_max;           // m
  BodyKinematics bodies;    // velocity[b]: body b's velocity over the step
  const Real4* ghost;       // xyz: g_b = x_ghost - x_b (0: no wetted surface)
  Real4* pos;
  Real4* vel_rho;
  Real4* vel_rho_prev;      // Verlet's level n (its approach velocity goes too); may be null
  std::int32_t* count;      // per slot; only the sum is meaningful (slots are not sorted)

  // ln: this thread's share of the walk (Lanes, core/exec/hd.h). The lane that found the
  // nearest surface point applies the constraint. Equal distances are common (a fluid
  // particle on the bisector of a corner, lattice walls), and the wall they pick decides the
  // push, so ties go to the lowest boundary index j, whatever the lanes: on a non-periodic
  // grid that is the first one a whole walk meets (sorted cells, visited in key order).
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    Real4 p = pos[i];
    if (!is_fluid(code_of(p))) return;
    const Vec3 x = xyz(p);
    real best = real(3.0e38);
    Vec3 xs{0, 0, 0}, n{0, 0, 0};
    int wall = -1, best_j = 0x7fffffff;
    auto load = [&](int j) { return ghost[j]; };
    for_each_neighbour_loading<BREACH_CONTACT_WALK_PAIRS>(grid, nl, i, NeighbourPart::boundary, pos, x, load, [&](int j, Vec3, real, const Real4& pj, const Real4& g) {
      const real gl2 = g.x * g.x + g.y * g.y + g.z * g.z;
      if (gl2 == real(0)) return;
      const Vec3 s{pj.x + real(0.5) * g.x, pj.y + real(0.5) * g.y, pj.z + real(0.5) * g.z};
      const real d2 = norm2(x - s);
      if (d2 < best || (d2 == best && j < best_j)) {
        best = d2;
        best_j = j;
        xs = s;
        const real inv = real(1) / sqrtf(gl2);
        n = Vec3{g.x * inv, g.y * inv, g.z * inv};
        wall = code_of(pj);
      }
    }, ln);
    if (ln.count > 1) {  // every lane of the group takes part in both exchanges
      const real nearest = lane_min(best, ln);
      const int first_j = lane_min(wall >= 0 && best == nearest ? best_j : 0x7fffffff, ln);
      if (wall < 0 || best != nearest || best_j != first_j) return;
    }
    if (wall < 0) return;
    const real s = dot(x - xs, n);
    if (s >= s_min || s < -depth_max) return;
    const real push = s_min - s;
    p.x += push * n.x;
    p.y += push * n.y;
    p.z += push * n.z;
    pos[i] = p;
    Vec3 vw{0, 0, 0};
    if (is_body(wall)) vw = bodies.velocity[wall - kBodyBase];
    remove_approach(vel_rho[i], vw, n);
    if (vel_rho_prev) remove_approach(vel_rho_prev[i], vw, n);
    count[i] += 1;
  }

  // v -= ((v - v_wall) . n) n when that is negative (towards the wall); density untouched.
  BREACH_HD static void remove_approach(Real4& v, Vec3 v_wall, Vec3 n) {
    const real u = dot(xyz(v) - v_wall, n);
    if (u >= 0) return;
    v.x -= u * n.x;
    v.y -= u * n.y;
    v.z -= u * n.z;
  }
};

}  // namespace breach
