// Breach: per-particle updates of the Verlet and Symplectic schemes (PHYSICS.md section 5),
// and the imposed motion of bodies (section 8). F is the acceleration including gravity;
// D is drho/dt. Boundary particles: density by the same scheme, floored at rho0 (DBC);
// positions imposed; velocity = the body's velocity (0 for fixed walls).
#pragma once

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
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

// Moves body particles by their body's displacement, sets their velocity.
BREACH_HD void move_boundary(const StepCoefficients& c, code_t code, Real4& p, Real4& v) {
  if (is_body(code)) {
    const int b = code - kBodyBase;
    p.x += c.bodies.delta[b].x;
    p.y += c.bodies.delta[b].y;
    p.z += c.bodies.delta[b].z;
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

  BREACH_HD void operator()(int i) const {
    Real4 p = pos[i];
    const code_t code = code_of(p);
    if (code == kOut) return;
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
      p.x += dt * v.x + half_dt2 * f.x;
      p.y += dt * v.y + half_dt2 * f.y;
      p.z += dt * v.z + half_dt2 * f.z;
      if (shift) {
        const Vec3 d = shift_displacement(shifting, shift[i], xyz(v), dt);
        p.x += d.x;
        p.y += d.y;
        p.z += d.z;
      }
      apply_domain(c.domain, p, out);
    } else {
      const real rho = euler ? v.w + dt * a.w : vp.w + real(2) * dt * a.w;
      out = Real4{0, 0, 0, rmax(rho, c.rho0)};
      move_boundary(c, code, p, out);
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
  }
};

// Symplectic position Verlet (Leimkuhler et al., as in DualSPHysics), predictor half.
struct SymplecticPredictor {
  StepCoefficients c;
  const Real4* pos0;
  const Real4* vel_rho0;
  const Real4* ace_drho;
  Real4* pos;
  Real4* vel_rho;

  BREACH_HD void operator()(int i) const {
    const Real4 p0 = pos0[i];
    const code_t code = code_of(p0);
    if (code == kOut) return;
    const Real4 v0 = vel_rho0[i];
    const Real4 a = ace_drho[i];
    const real hdt = real(0.5) * c.dt;
    if (is_fluid(code)) {
      const Vec3 f = xyz(a) + c.gravity;
      Real4 p{p0.x + hdt * v0.x, p0.y + hdt * v0.y, p0.z + hdt * v0.z, p0.w};
      Real4 v{v0.x + hdt * f.x, v0.y + hdt * f.y, v0.z + hdt * f.z, v0.w + hdt * a.w};
      pos[i] = p;  // no domain test at the half step; the corrector decides
      vel_rho[i] = v;
    } else {
      Real4 v = v0;
      v.w = rmax(v0.w + hdt * a.w, c.rho0);
      vel_rho[i] = v;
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

  BREACH_HD void operator()(int i) const {
    Real4 p = pos0[i];
    const code_t code = code_of(p);
    if (code == kOut) return;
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
      p.x += real(0.5) * dt * (v0.x + out.x);
      p.y += real(0.5) * dt * (v0.y + out.y);
      p.z += real(0.5) * dt * (v0.z + out.z);
      if (shift) {  // with the velocity at n + 1/2, where grad C was taken
        const Vec3 d = shift_displacement(shifting, shift[i], xyz(vel_rho[i]), dt);
        p.x += d.x;
        p.y += d.y;
        p.z += d.z;
      }
      apply_domain(c.domain, p, out);
    } else {
      out = Real4{0, 0, 0, rmax(rho, c.rho0)};
      move_boundary(c, code, p, out);
      if (is_body(code)) apply_domain(c.domain, p, out);  // fixed walls never move
    }
    pos[i] = p;
    vel_rho[i] = out;
  }
};

}  // namespace breach
