// Breach: particle shifting (PHYSICS.md 6): the Fickian displacement of Lind et al. (2012)
// in the form of Skillen et al. (2013) that DualSPHysics uses,
//   dr_i = A h |v_i| dt grad C_i,   grad C_i = sum_j V_j grad_i W_ij,   A < 0,
// which moves a particle away from where its neighbours crowd and leaves a uniform lattice
// alone (grad C = 0 there). The force pass accumulates grad C and the position divergence
//   div r_i = -sum_j V_j r_ij . grad_i W_ij   (= dim inside the fluid, less at a free surface)
// (ForcePass, interaction.h); the integrator adds dr to the position it has just updated
// (every Verlet step; the Symplectic corrector only, never its predictor).
//
// Modes (DualSPHysics' Shifting 1..3): "nobound" counts fluid neighbours only and does not
// shift a particle that sees any boundary particle; "nofixed" counts moving bodies too and
// does not shift a particle that sees a fixed wall; "full" counts every neighbour.
// With a free-surface threshold tfs > 0, a particle with div r < tfs is not shifted, and above
// it dr is scaled by (div r - tfs) / (dim - tfs). Each component of dr is clamped to
// +-0.1 dp on both sides (DualSPHysics clamps the upper side only: PHYSICS.md 11, 10).
#pragma once

#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"

namespace breach {

// The scene's shifting mode as the force pass reads it (0: off).
enum ShiftMode : int { kShiftNone = 0, kShiftNoBound = 1, kShiftNoFixed = 2, kShiftFull = 3 };

// Whether a neighbour of code cj enters a fluid particle's grad C (true), or blocks its
// shift (false), in mode `mode`.
BREACH_HD bool shift_counts(int mode, code_t cj) {
  if (is_fluid(cj) || mode == kShiftFull) return true;
  return mode == kShiftNoFixed && is_body(cj);
}

// The per-particle result of the force pass: grad C (xyz) and div r (w); w < 0 marks a
// particle that must not be shifted (a blocking boundary neighbour).
BREACH_HD Real4 shift_blocked() { return Real4{0, 0, 0, real(-1)}; }

struct ShiftParams {
  real coef_h = 0;     // A h, m (A < 0)
  real tfs = 0;        // free-surface threshold of div r (0: none)
  real dim = 3;
  real max_step = 0;   // largest |component| of dr, m (0.1 dp)
};

// dr for a fluid particle with force-pass result g, velocity v, over a step dt.
BREACH_HD Vec3 shift_displacement(const ShiftParams& s, Real4 g, Vec3 v, real dt) {
  if (g.w < 0) return Vec3{0, 0, 0};
  real scale = s.coef_h * sqrtf(v.x * v.x + v.y * v.y + v.z * v.z) * dt;
  if (s.tfs > 0) {
    if (g.w < s.tfs) return Vec3{0, 0, 0};
    scale *= (g.w - s.tfs) / (s.dim - s.tfs);
  }
  const real m = s.max_step;
  return Vec3{rmin(rmax(scale * g.x, -m), m), rmin(rmax(scale * g.y, -m), m), rmin(rmax(scale * g.z, -m), m)};
}

}  // namespace breach
