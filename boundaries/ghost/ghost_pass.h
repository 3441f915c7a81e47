// Breach: Marrone-style ghost particles (Marrone, Antuono, Colagrossi, Colicchio, Le Touze &
// Graziani 2011, "delta-SPH model for simulating violent impact flows", Comput. Methods
// Appl. Mech. Engrg. 200:1526-1542: fixed ghost particles with mirrored interpolation nodes; the pressure
// extrapolation in the form of Adami, Hu & Adams 2012, J. Comput. Phys. 231:7057-7075;
// PHYSICS.md 7.4). The wall layers behind the wall surface are the ghost particles: they
// are fixed in the wall's frame, and before every force pass each one b takes fluid-like
// values from the fluid around its interpolation node x_g = x_b + g_b, the mirror of x_b
// across the wall surface (g_b from boundaries/normals, n = g_b / |g_b| into the fluid):
//
//  * pressure p and density rho at x_g: first-order corrected interpolation over the fluid
//    neighbours j (V_j = m_j / rho_j), the system of mdbc_pass.h with two right-hand sides
//    f = p, rho:
//      [ sum V W            sum V W (x_j - x_g)^T       ] [ f_g      ]   [ sum V f W      ]
//      [ sum V grad W       sum V grad W (x_j - x_g)^T  ] [ grad f_g ] = [ sum V f grad W ]
//    (4 x 4 in 3D, 3 x 3 on x-z in 2D), exact for linear fields; the fluid's pressure is its
//    Tait pressure p_j = p(rho_j). Fallbacks as in mDBC (a condition number above
//    physics.corrected_condition_max keeps the smaller pressure of the two): |det| < 1e-3
//    gives the Shepard values sum V f W / sum V W, the pressure with each neighbour's value
//    carried to the node by the same momentum balance as below (Adami et al.'s form):
//      p_g = sum V W (p_j + rho_j (g - a_wall) . (x_g - x_j)) / sum V W,
//    so that a node just above a free surface (typically at a wall's top corner, where the
//    system is singular) gets the hydrostatic extrapolation, about 0, and not the mean
//    pressure of the fluid below it, which would push the surface down along the wall; a
//    node whose Shepard sum sum V W is below 0.1 sees no fluid ("dry"): the ghost is a plain
//    wall particle, rho_b = rho0, v_b = v_wall (both velocity fields).
//  * velocity at x_g: the Shepard value v_g = sum V v W / sum V W (as mDBC), not the corrected
//    one. Measured on the Newtonian Poiseuille channel (tests/validation, dp = b/20): L2 error
//    0.64 % with Shepard, 1.65 % with the corrected value. The mirror rule 2 v_wall - v_g
//    continues a linear profile exactly but flips the sign of a profile's curvature behind
//    the wall, so the viscous term next to the wall is too weak (the wall slips); with a
//    truncated support the Shepard value at a near-wall node leans toward the interior, which
//    happens to offset part of that (an observation, not a derivation).
//  * pressure, from the normal momentum balance at the wall dp/dn = rho (g - a_wall) . n
//    (the normal component of the inviscid momentum equation), integrated from the node to
//    the ghost:
//      p_b = p_g + rho_g (g - a_wall) . (x_b - x_g)
//    (hydrostatic column, g = -g e_z, ghost below the bed: (x_b - x_g) . g > 0, so the ghost
//    has the higher pressure, the continuation of rho g (H - z)). a_wall is the wall's
//    acceleration; Breach's imposed motions are piecewise-constant velocities, so the engine
//    passes a_wall = 0 (the term is kept, and tested, for accelerated motions to come).
//    The ghost's density is the inverse Tait EOS rho_b = rho0 (1 + p_b / B)^(1/gamma), so the
//    pressure pass returns p_b. Negative pressures are allowed (Marrone's ghosts carry the
//    fluid's suction; physics.wall_tension = "none" makes the force pass floor a fluid-wall
//    pair's pressures at 0 instead, ghost.h); p_b is floored at the pressure of rho = kGhostMinDensityRatio rho0
//    (0.8: p >= B (0.8^gamma - 1) = -0.79 B at gamma = 7), short of the EOS's limit p > -B
//    where 1 + p / B loses its digits in float; a fluid that far in tension has left the
//    physics' density band (run.density_band, default 0.3) anyway.
//  * velocity, from the node's velocity v_g and the wall's velocity v_wall (the body's imposed
//    velocity, 0 for fixed walls):
//      inviscid terms (continuity, pressure, artificial viscosity), stored in the particle's
//        velocity: the wall's own velocity v_b = v_wall (physics.ghost_inviscid_velocity =
//        "wall", the default), or Marrone et al.'s free-slip ("free-slip"):
//                               v_b = v_g - 2 ((v_g - v_wall) . n) n
//      viscous terms (laminar, SPS, the non-Newtonian laws): no-slip, stored in the viscous
//        velocity field (engine buffer, BoundaryPairRule::viscous_velocity_field):
//                               v_b,visc = 2 v_wall - v_g
//      (the field is null when no viscous term reads it, e.g. with artificial viscosity).
//      The wall's velocity is Adami, Hu & Adams' (2012) rule and the split of DualSPHysics
//      5.4's mDBC (Breach's mdbc_slip = "no-slip-wall"), so the two modules' defaults differ
//      only in how the wall's pressure and no-slip velocity are found. Next to a no-slip wall
//      the fluid's own continuation is odd in the tangential velocity and even in the normal
//      one (u ~ s, w ~ s^2); the free-slip rule continues both the other way, and v_wall lies
//      halfway between the two. Measured (validation/results/slump_convergence.md,
//      validation/boundaries.md): with the free-slip rule's mirrored normal part a viscous
//      slump's front runs +3.3 % ahead of Huppert at dp 4 mm (+1.4 % with "wall"); from the
//      compressed hydrostatic start both rules hold the resting tank's walls within 1 %, "wall"
//      the closer at the bed (0.75 / 0.82 % at 20 mm in 3D, against 0.84 / 0.84 %), free-slip
//      at the side wall (0.30 % against 0.63 %). The default was "free-slip" until session 24,
//      when the compressed start removed the one target it alone met.
//      The mirror continues a linear profile exactly but flips the sign of its curvature
//      behind the wall. physics.noslip_extrapolation = "quadratic" continues the profile as a
//      quadratic in the wall-normal coordinate s through v(0) = v_wall, v(d) = v_g and
//      dv/ds(d) = (n . grad) v_g at the node (d = |g_b| / 2), all three from the first-order
//      corrected interpolation (velocity as three more right-hand sides):
//        v(-d) = 4 v_wall - 3 v_g + (g_b . grad) v_g,
//      exact for quadratic profiles (the mirror is exact for linear ones); a node whose
//      corrected system is singular or ill-conditioned keeps the mirror.
// A boundary particle without a node (g = 0: no wetted surface) is a plain wall particle too.
// Bodies only translate in Breach, so g_b and n travel unchanged with their particles.
#pragma once

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/neighbours/neighbour_list.h"
#include "core/physics/eos_tait.h"
#include "core/physics/small_solve.h"
#include "core/time/integrators.h"

namespace breach {

// The floor of a ghost's density, as a fraction of rho0 (see above).
inline constexpr float kGhostMinDensityRatio = 0.8f;

// The wall acceleration a_wall of every body (0 for fixed walls): zero for Breach's
// piecewise-constant imposed velocities.
struct BodyAccelerations {
  Vec3 value[kMaxBodies];
};

#ifndef BREACH_CUDA_MIN_BLOCKS_GHOST
#define BREACH_CUDA_MIN_BLOCKS_GHOST 6
#endif

template <class Kernel>
struct GhostPass {
  // The CUDA launch bound (exec_cuda.cuh, MinBlocksPerSm): the pressure, density and (for the
  // quadratic no-slip) velocity sums of the corrected system take 36 registers, and at the
  // default 72 the pass spilled 152 B per thread (nvcc 13, sm_90, `-Xptxas -v`); at 5 it
  // takes 96 and none. The time per step did not change measurably (dsph_107k_ghost 1.40-1.43
  // ms against 1.42-1.43 at 7, H200, one call, validation/results/gpu-h100-2026-12-21-s18/).
  static constexpr int cuda_min_blocks_per_sm = BREACH_CUDA_MIN_BLOCKS_GHOST;
  GridView grid;
  Kernel kernel;
  TaitEos eos;
  real mass_fluid;
  int dim;
  Vec3 gravity;
  BodyKinematics bodies;          // velocity[b]: the wall velocity of body b now
  BodyAccelerations accelerations;  // a_wall of body b now (zero, see above)
  const Real4* pos;
  const Real4* ghost;             // xyz: g_b = x_node - x_b (0 for fluid and unwetted particles)
  Real4* vel_rho;                 // boundary entries written: free-slip velocity, density
  Real4* viscous_velocity;        // boundary entries written: no-slip velocity (may be null)
  real condition_max = kCorrectedConditionMax;  // the corrected values' condition-number bound (small_solve.h)
  bool quadratic_noslip = false;  // physics.noslip_extrapolation = "quadratic" (see the header)
  bool inviscid_wall_velocity = false;  // physics.ghost_inviscid_velocity = "wall" (see the header)
  NeighbourListView nl{};  // node lists (neighbour_list.h), or empty: the cell grid around the node
  const std::uint32_t* node_fluid = nullptr;  // passes::NodeSeesFluid's flags, or null
  real* press = nullptr;  // the pressure of each density written (SolverSetup::fused_passes), or null

  // ln: this thread's share of the node's walk (Lanes, core/exec/hd.h); lane 0 writes.
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    if (quadratic_noslip && viscous_velocity) set<5>(i, ln);
    else set<2>(i, ln);
  }

  // K = 2: the fields p, rho at the node; K = 5: also the velocity (quadratic no-slip).
  template <int K>
  BREACH_HD void set(int i, Lanes ln) const {
    const Real4 p4 = pos[i];
    const code_t c = code_of(p4);
    if (!is_boundary(c)) return;
    Vec3 v_wall{0, 0, 0}, a_wall{0, 0, 0};
    if (is_body(c)) {
      v_wall = bodies.velocity[c - kBodyBase];
      a_wall = accelerations.value[c - kBodyBase];
    }
    const Real4 g4 = ghost[i];
    // No wetted surface, or a node that sees no fluid (as the Shepard test below would find).
    if (!has_ghost_node(g4) || node_sees_no_fluid(nl, node_fluid, i)) {
      if (ln.lane == 0) plain(i, v_wall);
      return;
    }
    const Vec3 g{g4.x, g4.y, g4.z};
    const Vec3 xg = xyz(p4) + g;

    // Unknowns [f, df/dx, df/dz] in 2D, [f, df/dx, df/dy, df/dz] in 3D, for the fields
    // f = p, rho (and vx, vy, vz when K = 5) (core/physics/small_solve.h).
    CorrectedSystem<K> sys(dim);
    Vec3 vsum{0, 0, 0};
    real psum = 0;  // Shepard numerator of the pressure carried to the node
    const Vec3 ga = gravity - a_wall;
    auto load = [&](int j) { return vel_rho[j]; };
    for_each_neighbour_loading(grid, nl, i, NeighbourPart::fluid, pos, xg, load, [&](int, Vec3 r, real r2, const Real4&, const Real4& vj) {
      // r = x_g - x_j
      const real rr = sqrtf(r2);
      const real w = kernel.w(rr);
      const real vol = mass_fluid / vj.w;
      const real pj = eos.pressure(vj.w);
      if constexpr (K == 5)
        sys.add(r, w, kernel.f(rr) * r, vol, {vol * pj, vol * vj.w, vol * vj.x, vol * vj.y, vol * vj.z});
      else
        sys.add(r, w, kernel.f(rr) * r, vol, {vol * pj, vol * vj.w});  // grad W with respect to x_g
      vsum += (vol * w) * xyz(vj);
      psum += (vol * w) * (pj + vj.w * dot(ga, r));
    }, ln);
    if (ln.count > 1) {
      real extra[4] = {vsum.x, vsum.y, vsum.z, psum};
      sys.lane_reduce_first(ln, extra);
      if (ln.lane != 0) return;
      vsum = Vec3{extra[0], extra[1], extra[2]};
      psum = extra[3];
    }
    const real shepard = sys.shepard();
    if (shepard < real(0.1)) {  // the node sees (almost) no fluid
      plain(i, v_wall);
      return;
    }
    real p_g = psum / shepard, rho_g = sys.b[0][1] / shepard;  // Shepard values
    real x[4][K] = {};
    const bool solved = fabsf(sys.solve(x)) >= real(1e-3);
    // The condition number (a second elimination) is needed by the quadratic no-slip below,
    // and otherwise only where the corrected pressure is not below its Shepard value.
    const bool conditioned = (K == 5 || (solved && !(x[0][0] < p_g))) && sys.condition(kernel.h) <= condition_max;
    if (solved) {  // first-order corrected values at x_g
      // An ill-conditioned node may lower the wall's pressure, never raise it beyond its
      // Shepard value (core/physics/small_solve.h, kCorrectedConditionMax).
      if (conditioned || x[0][0] < p_g) {
        p_g = x[0][0];
        rho_g = x[0][1];
      }
    }

    // Pressure: the Neumann condition integrated from x_g to x_b = x_g - g.
    const real p_b = p_g - rho_g * dot(ga, g);
    const real p_floor = eos.pressure(kGhostMinDensityRatio * eos.rho0);
    const real rho_b = eos.density(rmax(p_b, p_floor));

    const Vec3 vg = (real(1) / shepard) * vsum;
    const real gl = sqrtf(norm2(g));
    const Vec3 nrm = (real(1) / gl) * g;
    const Vec3 v_slip = inviscid_wall_velocity ? v_wall : vg - (real(2) * dot(vg - v_wall, nrm)) * nrm;
    vel_rho[i] = Real4{v_slip.x, v_slip.y, v_slip.z, rho_b};
    eos.store(press, i, rho_b);
    if (viscous_velocity) {
      Vec3 v_ns = real(2) * v_wall - vg;
      if constexpr (K == 5) {
        // The quadratic continuation through the wall surface along the normal (see the
        // header): v(0) = v_wall, v and its normal derivative at the node from the corrected
        // interpolation, v_b = 4 v_wall - 3 v_g + (g . grad) v_g. A node whose system is
        // singular or ill-conditioned keeps the mirror.
        if (solved && conditioned) {
          const Vec3 vc{x[0][2], x[0][3], x[0][4]};
          const Vec3 dv{dot(g, sys.gradient(x, 2)), dot(g, sys.gradient(x, 3)), dot(g, sys.gradient(x, 4))};
          v_ns = real(4) * v_wall - real(3) * vc + dv;
        }
      }
      viscous_velocity[i] = Real4{v_ns.x, v_ns.y, v_ns.z, 0};
    }
  }

  // A ghost without fluid at its node: rest density, the wall's velocity.
  BREACH_HD void plain(int i, Vec3 v_wall) const {
    vel_rho[i] = Real4{v_wall.x, v_wall.y, v_wall.z, eos.rho0};
    eos.store(press, i, eos.rho0);
    if (viscous_velocity) viscous_velocity[i] = Real4{v_wall.x, v_wall.y, v_wall.z, 0};
  }
};

}  // namespace breach
