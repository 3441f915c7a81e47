// Breach: modified dynamic boundary conditions, mDBC (English et al. 2022, Comput. Part.
// Mech. 9:1-15, doi:10.1007/s40571-021-00403-3; PHYSICS.md 7.2). Before every force pass
// each boundary particle b takes its density, and its velocity, from the fluid around its
// ghost node x_g = x_b + g_b (g_b from boundaries/normals: the mirror of x_b across the wall
// surface), so that the fluid sees the wall at its surface rather than at the particles:
//
//  * first-order corrected interpolation at x_g over fluid neighbours j (V_j = m_j / rho_j):
//      [ sum V W            sum V W (x_j - x_g)^T       ] [ rho_g      ]   [ sum m W     ]
//      [ sum V grad W       sum V grad W (x_j - x_g)^T  ] [ grad rho_g ] = [ sum m grad W ]
//    (4 x 4 in 3D, 3 x 3 on x-z in 2D; the matrix is the identity with a full support);
//    rho_b = rho_g + (x_b - x_g) . grad rho_g when |det| >= 1e-3, else the Shepard value
//    sum m W / sum V W; when the matrix's condition number (dimensionless with h) exceeds
//    physics.corrected_condition_max, the smaller of the two (an ill-conditioned node may
//    soften the wall, never push harder than its Shepard value); floored at rho0 (no suction
//    onto the wall, as DBC);
//  * submerged check: a ghost node whose Shepard sum sum V W is below 0.1 sees no fluid:
//    rho_b = rho0, v_b = v_wall (the particle stays a plain wall particle);
//  * velocity, from the Shepard value v_g = sum V W v_j / sum V W and the wall's velocity
//    v_wall (its imposed motion; 0 for fixed walls):
//      no-slip    v_b = 2 v_wall - v_g
//      free-slip  v_b = v_g - 2 ((v_g - v_wall) . n) n      (tangential kept, normal mirrored)
//      density    v_b = v_wall                               (only the density is corrected)
//      no-slip-viscous  both: the free-slip v_b for the inviscid terms (continuity, artificial
//                 viscosity), stored in the particle's velocity, and the no-slip 2 v_wall - v_g
//                 for the viscous terms (laminar, SPS, non-Newtonian), stored in the engine's
//                 viscous velocity field, as the ghost module does (ghost_pass.h). Why: the
//                 no-slip mirror in the continuity term makes a tangential velocity look like
//                 compression at a wall; in a 3D hydrostatic tank (cases/hydrostatic3d.toml)
//                 fluid then creeps into the vertical edges and the bed pressure drifts 5 %
//                 low by t = 1 s, where this mode stays within 1.4 % (validation/boundaries.md).
//      no-slip-wall  the wall's own velocity v_wall in the inviscid terms and the no-slip
//                 2 v_wall - v_g in the viscous ones: DualSPHysics 5.4's mDBC (PHYSICS.md 7.2,
//                 "continuity uses v_i - v_wall for boundary neighbours").
// A boundary particle without a ghost (g = 0: no wetted surface) keeps its DBC state.
#pragma once

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/neighbours/neighbour_list.h"
#include "core/physics/eos_tait.h"
#include "core/physics/small_solve.h"
#include "core/time/integrators.h"

namespace breach {

enum class MdbcSlip : int { density = 0, no_slip = 1, free_slip = 2, no_slip_viscous = 3, no_slip_wall = 4 };
// Their names in scenes (physics.mdbc_slip), indexed by MdbcSlip.
inline constexpr const char* kMdbcSlipNames[] = {"density", "no-slip", "free-slip", "no-slip-viscous", "no-slip-wall"};
static_assert(sizeof(kMdbcSlipNames) / sizeof(kMdbcSlipNames[0]) == int(MdbcSlip::no_slip_wall) + 1);

// The modes whose viscous terms read the engine's viscous velocity field.
BREACH_HD bool mdbc_viscous_field(int slip) {
  return slip == int(MdbcSlip::no_slip_viscous) || slip == int(MdbcSlip::no_slip_wall);
}

#ifndef BREACH_CUDA_MIN_BLOCKS_MDBC
#define BREACH_CUDA_MIN_BLOCKS_MDBC 6
#endif

template <class Kernel>
struct MdbcPass {
  // The CUDA launch bound (exec_cuda.cuh, MinBlocksPerSm): the registers of the node walk's
  // loads in flight (kNodeWalkPairs): 80, none spilled, at 6 (at 7: 72 and spills). 5 (93)
  // was faster at 107 k (26.7 against 28.6 us per pass) and slower at 1 M (2.13 against 2.09
  // ms per step; H100, session 23).
  static constexpr int cuda_min_blocks_per_sm = BREACH_CUDA_MIN_BLOCKS_MDBC;
  GridView grid;
  Kernel kernel;
  real mass_fluid, rho0;
  int dim;
  int slip;                 // MdbcSlip
  BodyKinematics bodies;    // velocity[b]: the wall velocity of body b now
  const Real4* pos;
  const Real4* ghost;       // xyz: g_b = x_ghost - x_b (0 for fluid and unwetted particles)
  Real4* vel_rho;
  Real4* viscous_velocity = nullptr;  // no-slip-viscous: the viscous terms' velocities (may be null)
  real condition_max = kCorrectedConditionMax;  // the corrected values' condition-number bound (small_solve.h)
  NeighbourListView nl{};  // node lists (neighbour_list.h), or empty: the cell grid around the node
  const std::uint32_t* node_fluid = nullptr;  // passes::NodeSeesFluid's flags, or null
  // The pressure of each density written (SolverSetup::fused_passes), or null.
  real* press = nullptr;
  TaitEos eos{};

  // ln: this thread's share of the node's walk (Lanes, core/exec/hd.h); lane 0 writes.
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    // The particle's position, ghost offset and list count are loaded together (none depends
    // on another), so that a wet node's walk starts one load chain sooner.
    const Real4 p4 = pos[i];
    const Real4 g4 = ghost[i];
    const bool dry = node_sees_no_fluid(nl, node_fluid, i);
    const code_t c = code_of(p4);
    if (!is_boundary(c)) return;
    Vec3 v_wall{0, 0, 0};
    if (is_body(c)) v_wall = bodies.velocity[c - kBodyBase];
    if (viscous_velocity && ln.lane == 0) viscous_velocity[i] = Real4{v_wall.x, v_wall.y, v_wall.z, 0};  // unless set below
    if (!has_ghost_node(g4)) return;
    if (dry) {  // the node sees no fluid: as the Shepard test below
      if (ln.lane == 0) {
        vel_rho[i] = Real4{v_wall.x, v_wall.y, v_wall.z, rho0};
        eos.store(press, i, rho0);
      }
      return;
    }
    const Vec3 xg = Vec3{p4.x + g4.x, p4.y + g4.y, p4.z + g4.z};

    // Unknowns [rho, d/dx, d/dz] in 2D, [rho, d/dx, d/dy, d/dz] in 3D (core/physics/small_solve.h).
    CorrectedSystem<1> sys(dim);
    Vec3 vsum{0, 0, 0};
    auto load = [&](int j) { return vel_rho[j]; };
    for_each_neighbour_loading<kNodeWalkPairs>(grid, nl, i, NeighbourPart::fluid, pos, xg, load, [&](int, Vec3 r, real r2, const Real4&, const Real4& vj) {
      // r = x_g - x_j
      const real rr = sqrtf(r2);
      const real w = kernel.w(rr);
      const real vol = mass_fluid / vj.w;
      sys.add(r, w, kernel.f(rr) * r, vol, {mass_fluid});  // grad W with respect to x_g
      vsum += (vol * w) * xyz(vj);
    }, ln);
    if (ln.count > 1) {
      real extra[3] = {vsum.x, vsum.y, vsum.z};
      sys.lane_reduce_first(ln, extra);
      if (ln.lane != 0) return;
      vsum = Vec3{extra[0], extra[1], extra[2]};
    }
    const real shepard = sys.shepard();
    Real4 out = vel_rho[i];
    if (shepard < real(0.1)) {  // the ghost node sees (almost) no fluid
      out = Real4{v_wall.x, v_wall.y, v_wall.z, rho0};
      vel_rho[i] = out;
      eos.store(press, i, rho0);
      return;
    }
    real rho = sys.b[0][0] / shepard;  // the Shepard value
    real x[4][1] = {};
    if (fabsf(sys.solve(x)) >= real(1e-3)) {
      const real rho1 = x[0][0] - dot(Vec3{g4.x, g4.y, g4.z}, sys.gradient(x, 0));  // x_b - x_g = -g
      // An ill-conditioned node may soften the wall, never stiffen it beyond its Shepard value.
      // So the condition number (a second elimination) matters only where rho1 is the larger.
      const bool conditioned = rho1 <= rho || sys.condition(kernel.h) <= condition_max;
      rho = conditioned ? rho1 : rmin(rho1, rho);
    }
    out.w = rmax(rho, rho0);
    const Vec3 vg = (real(1) / shepard) * vsum;
    Vec3 vb = v_wall;
    if (slip == int(MdbcSlip::no_slip)) {
      vb = real(2) * v_wall - vg;
    } else if (slip == int(MdbcSlip::no_slip_wall)) {
      if (viscous_velocity) {
        const Vec3 v_ns = real(2) * v_wall - vg;
        viscous_velocity[i] = Real4{v_ns.x, v_ns.y, v_ns.z, 0};
      }
    } else if (slip == int(MdbcSlip::free_slip) || slip == int(MdbcSlip::no_slip_viscous)) {
      const real gl = sqrtf(g4.x * g4.x + g4.y * g4.y + g4.z * g4.z);
      const Vec3 nrm = (real(1) / gl) * Vec3{g4.x, g4.y, g4.z};
      vb = vg - (real(2) * dot(vg - v_wall, nrm)) * nrm;
      if (slip == int(MdbcSlip::no_slip_viscous) && viscous_velocity) {
        const Vec3 v_ns = real(2) * v_wall - vg;
        viscous_velocity[i] = Real4{v_ns.x, v_ns.y, v_ns.z, 0};
      }
    }
    out.x = vb.x;
    out.y = vb.y;
    out.z = vb.z;
    vel_rho[i] = out;
    eos.store(press, i, out.w);
  }
};

}  // namespace breach
