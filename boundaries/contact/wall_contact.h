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
//   neighbours b, those on convex edges left out (boundaries/normals/normals.h rule 5,
//   clamp.h) (x_s = x_b + g_b / 2, the midpoint of b and its ghost node; the outward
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
// summary.json's wall_contacts count shows for any run.
//
// Where it runs, and what it costs:
//  * Symplectic (the default): the search for the nearest surface point is part of the
//    second force pass (InteractionParams::contact_wall, core/physics/interaction.h), which
//    walks every fluid particle's boundary neighbours anyway, at x^(n+1/2); the constraint is
//    applied at x^(n+1) by the corrector's kernel (SymplecticCorrector::contact,
//    core/time/integrators.h), against that wall particle's surface point moved with its body
//    to n+1. The step then needs no pass of its own for the clamp, and the list's drift
//    maxima, taken in the same kernel after the clamp, need none either. What it costs: one
//    more 16-byte load per boundary neighbour in that force pass, and 4 bytes per particle.
//    Session 29 moved it there from a pass after the corrector (18 us of a 0.281 ms step at
//    107 k, H100; tests/benchmarks/README.md). The wall is chosen half a step earlier than
//    before: on a flat wall every surface point gives the same plane, so only a particle at a
//    corner or an edge may pick the other face; the stability cases' figures were the same to
//    their printed digits (coarse gate: lowest fluid z 0.0017 m both ways).
//  * Verlet: WallContactPass below, after the position update: it visits every fluid
//    particle's boundary neighbours once per step (through the neighbour list when there is
//    one: the same neighbours, and the tie rule makes the choice independent of order).
//
// The same code serves every module that has ghost offsets (BoundaryModule::wall_contact);
// DBC has its own repulsion and no offsets.
#pragma once

#include <cstdint>

#include "boundaries/contact/clamp.h"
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

// The wall's velocity over the step for boundary code `wall` (0 for fixed walls).
BREACH_HD Vec3 wall_velocity(const BodyKinematics& bodies, code_t wall) {
  return is_body(wall) ? bodies.velocity[wall - kBodyBase] : Vec3{0, 0, 0};
}

// The clamp as a pass of its own, after Verlet's position update (the Symplectic step does it
// in its corrector: SymplecticCorrector::contact).
struct WallContactPass {
  GridView grid;
  NeighbourListView nl;     // the step's neighbour list (its boundary candidates), or empty
  real s_min;               // m
  real depth_max;           // m
  BodyKinematics bodies;    // velocity[b]: body b's velocity over the step
  const Real4* ghost;       // xyz: g_b = x_ghost - x_b (0: no wetted surface); w: edge k + 1, or 0
  const Real4* edges;       // the convex edges (clamp.h wall_distance), or null
  Real4* pos;
  Real4* vel_rho;
  Real4* vel_rho_prev;      // Verlet's level n (its approach velocity goes too); may be null
  std::int32_t* count;      // per slot; only the sum is meaningful (slots are not sorted)

  // ln: this thread's share of the walk (Lanes, core/exec/hd.h); the group's first lane
  // applies the constraint.
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    Real4 p = pos[i];
    if (!is_fluid(code_of(p))) return;
    NearestSurface near;
    const Vec3 x = xyz(p);
    auto load = [&](int j) { return ghost[j]; };
    for_each_neighbour_loading<BREACH_CONTACT_WALK_PAIRS>(grid, nl, i, NeighbourPart::boundary, pos, x, load,
        [&](int j, Vec3, real, const Real4& pj, const Real4& g) { near.add(j, x, pj, g); }, ln);
    near.reduce(ln);
    if (ln.lane != 0 || !near.found()) return;
    const Real4 pw = pos[near.j];
    Real4 v = vel_rho[i];
    Real4 vp = vel_rho_prev ? vel_rho_prev[i] : Real4{};
    if (!clamp_to_wall(p, v, vel_rho_prev ? &vp : nullptr, pw, ghost[near.j], edges, wall_velocity(bodies, code_of(pw)),
                       s_min, depth_max))
      return;
    pos[i] = p;
    vel_rho[i] = v;
    if (vel_rho_prev) vel_rho_prev[i] = vp;
    count[i] += 1;
  }
};

}  // namespace breach
