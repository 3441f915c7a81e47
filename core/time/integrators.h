// Breach: per-particle updates of the Verlet and Symplectic schemes (PHYSICS.md section 5),
// and the imposed motion of bodies (section 8). F is the acceleration including gravity;
// D is drho/dt. Boundary particles: density by the same scheme, floored at rho0 (DBC);
// positions imposed; velocity = the body's velocity (0 for fixed walls).
#pragma once

#include "boundaries/contact/clamp.h"
#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/physics/eos_tait.h"
#include "core/physics/shifting.h"

namespace breach {

inline constexpr int kMaxBodies = 16;

// Displacement and velocity of every body over the current step, passed by value.
struct BodyKinematics {
  int n = 0;
  Vec3 delta[kMaxBodies];
  Vec3 velocity[kMaxBodies];
};

// Domain limits for the "left the domain" test; periodic axes wrap instead.
struct DomainBox {
  Vec3 lo, hi, period;
  int periodic_x, periodic_y, periodic_z;
};

BREACH_HD real wrap_coord(real x, real lo, real period) {
  x -= period * floorf((x - lo) / period);
  return x;
}

// Wraps periodic axes; marks a particle outside the domain as out (frozen, excluded).
BREACH_HD void apply_domain(const DomainBox& d, Real4& p, Real4& v) {
  if (d.periodic_x) p.x = wrap_coord(p.x, d.lo.x, d.period.x);
  if (d.periodic_y) p.y = wrap_coord(p.y, d.lo.y, d.period.y);
  if (d.periodic_z) p.z = wrap_coord(p.z, d.lo.z, d.period.z);
  const bool inside = p.x >= d.lo.x && p.x <= d.hi.x && p.y >= d.lo.y && p.y <= d.hi.y &&
                      p.z >= d.lo.z && p.z <= d.hi.z;
  const bool finite = p.x == p.x && p.y == p.y && p.z == p.z;
  if (!inside || !finite) {
    p.w = code_as_real(kOut);
    v = Real4{0, 0, 0, v.w};
  }
}

struct StepCoefficients {
  real dt;
  Vec3 gravity;
  real rho0;
  DomainBox domain;
  BodyKinematics bodies;
};

// Compensated (Kahan) addition of a position increment d to a float32 coordinate x, with
// `carry` the rounding remainder of earlier additions. A viscous-limited run moves particles
// by a few ulps of their coordinate per step (the Carbopol channel at b/40: 10 ulps at
// x = 0.04 m), and plain rounding gives each binade of x a different systematic speed error
// (up to 5 % there), which shears a uniform layer apart; with the carry the accumulated
// position is exact to about a float32 ulp of the increment. t - x is exact here
// (|d + carry| << |x|: Sterbenz), so the new carry is the exact rounding error.
BREACH_HD void add_compensated(real& x, real d, real& carry) {
  const real y = d + carry;
  const real t = x + y;
  carry = y - (t - x);
  x = t;
}

// p += d, compensated with the particle's remainder `carry` (xyz) when `compensated`. The
// remainder is a reference, not a pointer that may be null: a pointer chosen between a local
// and null kept the updates' remainder in local memory on the GPU (ld.local in their PTX).
BREACH_HD void add_position(Real4& p, Vec3 d, bool compensated, Real4& carry) {
  if (compensated) {
    add_compensated(p.x, d.x, carry.x);
    add_compensated(p.y, d.y, carry.y);
    add_compensated(p.z, d.z, carry.z);
  } else {
    p.x += d.x;
    p.y += d.y;
    p.z += d.z;
  }
}

// Moves body particles by their body's displacement, sets their velocity.
BREACH_HD void move_boundary(const StepCoefficients& c, code_t code, Real4& p, Real4& v, bool compensated, Real4& carry) {
  if (is_body(code)) {
    const int b = code - kBodyBase;
    add_position(p, c.bodies.delta[b], compensated, carry);
    v.x = c.bodies.velocity[b].x;
    v.y = c.bodies.velocity[b].y;
    v.z = c.bodies.velocity[b].z;
  } else {
    v.x = v.y = v.z = 0;
  }
}

// Verlet (Verlet 1967, as in DualSPHysics): leapfrog over two time levels, an Euler step
// every `verlet_steps` steps to decouple them.
struct VerletUpdate {
  StepCoefficients c;
  bool euler;
  real filter;          // Robert-Asselin coefficient gamma (physics.verlet_filter; 0: none)
  Real4* pos;
  Real4* vel_rho;       // in: level n; out: level n+1
  Real4* vel_rho_prev;  // in: level n-1; out: level n
  const Real4* ace_drho;
  const Real4* shift = nullptr;  // this step's grad C and div r (core/physics/shifting.h), or null
  ShiftParams shifting{};
  Real4* carry = nullptr;        // position rounding remainders (add_compensated), or null: plain

  BREACH_HD void operator()(int i) const {
    Real4 p = pos[i];
    const code_t code = code_of(p);
    if (code == kOut) return;
    Real4 rem = carry ? carry[i] : Real4{0, 0, 0, 0};
    const Real4 v = vel_rho[i];
    const Real4 vp = vel_rho_prev[i];
    const Real4 a = ace_drho[i];
    const real dt = c.dt;
    Real4 out;
    if (is_fluid(code)) {
      const Vec3 f = xyz(a) + c.gravity;
      if (euler) {
        out = Real4{v.x + dt * f.x, v.y + dt * f.y, v.z + dt * f.z, v.w + dt * a.w};
      } else {
        out = Real4{vp.x + real(2) * dt * f.x, vp.y + real(2) * dt * f.y, vp.z + real(2) * dt * f.z,
                    vp.w + real(2) * dt * a.w};
      }
      const real half_dt2 = real(0.5) * dt * dt;
      Vec3 d{dt * v.x + half_dt2 * f.x, dt * v.y + half_dt2 * f.y, dt * v.z + half_dt2 * f.z};
      if (shift) d = d + shift_displacement(shifting, shift[i], xyz(v), dt);
      add_position(p, d, carry != nullptr, rem);
      apply_domain(c.domain, p, out);
    } else {
      const real rho = euler ? v.w + dt * a.w : vp.w + real(2) * dt * a.w;
      out = Real4{0, 0, 0, rmax(rho, c.rho0)};
      move_boundary(c, code, p, out, carry != nullptr, rem);
      if (is_body(code)) apply_domain(c.domain, p, out);  // fixed walls never move
    }
    // The Robert-Asselin filter (Robert 1966, Asselin 1972) on a leapfrog step: the level n
    // kept for the next step is v + gamma (v(n+1) - 2 v + v(n-1)), which damps the two-level
    // (computational) mode by 1 - 2 gamma per step and leaves the physical one to O(gamma dt).
    // That mode is what a diffusion term (the density diffusion, a viscosity) feeds in a
    // leapfrog; DualSPHysics damps it only by the Euler step every verlet_steps steps.
    Real4 keep = v;
    if (filter > 0 && !euler && is_fluid(code))
      keep = Real4{v.x + filter * (out.x - real(2) * v.x + vp.x), v.y + filter * (out.y - real(2) * v.y + vp.y),
                   v.z + filter * (out.z - real(2) * v.z + vp.z), v.w + filter * (out.w - real(2) * v.w + vp.w)};
    vel_rho_prev[i] = keep;
    vel_rho[i] = out;
    pos[i] = p;
    if (carry) carry[i] = rem;
  }
};

// Symplectic position Verlet (Leimkuhler et al., as in DualSPHysics), predictor half. It also
// keeps the state at n for the corrector: pos0 = pos and vel_rho0 = vel_rho as it finds them,
// which spares the step two device copies. For a boundary particle whose module's pass has
// just set its values (mDBC nodes, ghost walls) vel_rho0 holds those values; the corrector's
// density from them is overwritten by that pass before anything reads it, as the one from
// the state before the pass was (the fluid's state is the same to the bit either way).
struct SymplecticPredictor {
  StepCoefficients c;
  Real4* pos0;      // out: the positions at n
  Real4* vel_rho0;  // out: the velocities and densities at n
  const Real4* ace_drho;
  Real4* pos;       // in: n; out: n + 1/2
  Real4* vel_rho;   // in: n; out: n + 1/2
  const Real4* carry = nullptr;  // position rounding remainders (add_compensated), or null
  // physics.boundary_update = "predictor": the boundary values that the module's pass set
  // before this step's first force pass stay for the corrector's (they are in vel_rho now).
  // Every boundary particle (Marrone ghosts), or those with a ghost node (mDBC: g != 0; the
  // others integrate continuity as DBC walls).
  bool keep_boundary = false;
  const Real4* keep_nodes = nullptr;
  // The pressure of every density written (SolverSetup::fused_passes), or null.
  real* press = nullptr;
  TaitEos eos{};

  BREACH_HD void operator()(int i) const {
    const Real4 p0 = pos[i];
    const Real4 v0 = vel_rho[i];
    pos0[i] = p0;  // every particle, those out of the domain too: the corrector reads their code here
    vel_rho0[i] = v0;
    const code_t code = code_of(p0);
    if (code == kOut) return;
    if (keep_boundary && !is_fluid(code)) {
      if (!keep_nodes) return;
      if (has_ghost_node(keep_nodes[i])) return;
    }
    const Real4 a = ace_drho[i];
    const real hdt = real(0.5) * c.dt;
    if (is_fluid(code)) {
      const Vec3 f = xyz(a) + c.gravity;
      // The half-step position is not kept, so its rounding is not carried on, but it starts
      // from the carried position.
      const Real4 c0 = carry ? carry[i] : Real4{0, 0, 0, 0};
      Real4 p{p0.x + (hdt * v0.x + c0.x), p0.y + (hdt * v0.y + c0.y), p0.z + (hdt * v0.z + c0.z), p0.w};
      Real4 v{v0.x + hdt * f.x, v0.y + hdt * f.y, v0.z + hdt * f.z, v0.w + hdt * a.w};
      pos[i] = p;  // no domain test at the half step; the corrector decides
      vel_rho[i] = v;
      eos.store(press, i, v.w);
    } else {
      Real4 v = v0;
      v.w = rmax(v0.w + hdt * a.w, c.rho0);
      vel_rho[i] = v;
      eos.store(press, i, v.w);
    }
  }
};

struct SymplecticCorrector {
  StepCoefficients c;
  const Real4* pos0;
  const Real4* vel_rho0;
  const Real4* ace_drho;  // at n + 1/2
  Real4* pos;
  Real4* vel_rho;         // in: n + 1/2 (density used in epsilon); out: n + 1
  const Real4* shift = nullptr;  // grad C and div r at n + 1/2 (core/physics/shifting.h), or null
  ShiftParams shifting{};
  Real4* carry = nullptr;        // position rounding remainders (add_compensated), or null: plain
  real* press = nullptr;         // the pressure of the density written (SolverSetup::fused_passes), or null
  TaitEos eos{};
  // The wall-contact clamp (physics.wall_contact, boundaries/contact/wall_contact.h) of a
  // fluid particle at x^(n+1), against the wall that this step's second force pass found
  // nearest at x^(n+1/2) (InteractionParams::contact_wall: a boundary index, -1 for none), or
  // null: no clamp. The wall particle's place at n+1 is its place at n (pos0; fixed walls never
  // move) plus its body's displacement over the step, so that no thread reads a position that
  // another thread of this kernel writes.
  const std::int32_t* contact_wall = nullptr;
  const Real4* contact_ghost = nullptr;  // the walls' ghost offsets g_b (w: convex edge k + 1, or 0)
  const Real4* contact_edges = nullptr;  // the convex edges (clamp.h wall_distance), or null
  real contact_s_min = 0, contact_depth_max = 0;  // m
  std::int32_t* contact_count = nullptr;  // per slot: how often the clamp acted

  BREACH_HD void contact(int i, Real4& p, Real4& v) const {
    const int w = contact_wall[i];
    if (w < 0) return;
    Real4 pw = pos0[w];
    Vec3 v_wall{0, 0, 0};
    const code_t cw = code_of(pw);
    if (is_body(cw)) {
      const int b = cw - kBodyBase;
      pw.x += c.bodies.delta[b].x;
      pw.y += c.bodies.delta[b].y;
      pw.z += c.bodies.delta[b].z;
      v_wall = c.bodies.velocity[b];
    }
    if (clamp_to_wall(p, v, nullptr, pw, contact_ghost[w], contact_edges, v_wall, contact_s_min,
                      contact_depth_max)) contact_count[i] += 1;
  }

  BREACH_HD void operator()(int i) const {
    Real4 p = pos0[i];
    const code_t code = code_of(p);
    if (code == kOut) return;
    Real4 rem = carry ? carry[i] : Real4{0, 0, 0, 0};
    const Real4 v0 = vel_rho0[i];
    const Real4 a = ace_drho[i];
    const real rho_half = vel_rho[i].w;
    const real dt = c.dt;
    const real eps = -(a.w / rho_half) * dt;
    const real rho = v0.w * (real(2) - eps) / (real(2) + eps);
    Real4 out;
    if (is_fluid(code)) {
      const Vec3 f = xyz(a) + c.gravity;
      out = Real4{v0.x + dt * f.x, v0.y + dt * f.y, v0.z + dt * f.z, rho};
      Vec3 d{real(0.5) * dt * (v0.x + out.x), real(0.5) * dt * (v0.y + out.y), real(0.5) * dt * (v0.z + out.z)};
      // shifting with the velocity at n + 1/2, where grad C was taken
      if (shift) d = d + shift_displacement(shifting, shift[i], xyz(vel_rho[i]), dt);
      add_position(p, d, carry != nullptr, rem);
      apply_domain(c.domain, p, out);
      if (contact_wall && is_fluid(code_of(p))) contact(i, p, out);
    } else {
      out = Real4{0, 0, 0, rmax(rho, c.rho0)};
      move_boundary(c, code, p, out, carry != nullptr, rem);
      if (is_body(code)) apply_domain(c.domain, p, out);  // fixed walls never move
    }
    pos[i] = p;
    vel_rho[i] = out;
    eos.store(press, i, out.w);
    if (carry) carry[i] = rem;
  }
};

}  // namespace breach
