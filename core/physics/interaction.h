// Breach: the fused neighbour pass of one step (DESIGN.md "interact"): continuity with
// density diffusion, pressure gradient, viscous terms, and the per-particle time-step terms.
// One functor, compiled per configuration (kernel x viscosity x density diffusion); a
// disabled effect is removed by `if constexpr` and costs no instruction.
//
// Formulas (PHYSICS.md):
//   continuity         drho_i/dt = rho_i sum_j V_j v_ij . grad W_ij               (section 4)
//   pressure           a_i -= sum_j m_j (p_i + p_j)/(rho_i rho_j) grad W_ij       (section 3)
//   artificial visc.   Monaghan (1992), a_i -= sum_j m_j Pi_ij grad W_ij           (3.1)
//   laminar visc.      Lo & Shao (2002), a_i += sum_j m_j 4 nu (r.gradW)/((rho_i+rho_j)(r^2+eta^2)) v_ij (3.2)
//   SPS                Dalrymple & Rogers (2006), a_i += sum_j m_j (tau_i/rho_i^2 + tau_j/rho_j^2) grad W (3.2)
//   Molteni-Colagrossi (2009) and Fourtakas et al. (2019) density diffusion          (section 4)
//   non-Newtonian      the material's law (rheology/any_law.h) at the shear rate gamma_dot =
//                      sqrt(2 D:D), estimated per particle (SPH route, StrainRatePass) or per
//                      pair (FDA route), entering momentum in the Morris form
//                        a_i += sum_j m_j (mu_i + mu_j)/(rho_i rho_j) (r.gradW)/(r^2+eta^2) v_ij
//                      or the constitutive form a_i += sum_j m_j (S_i + S_j).gradW, S = 2 mu D/rho^2
//                      (3.3). A wall neighbour enters with the mirrored velocity 2 v_wall - v_i
//                      (when the boundary rule says so) and with the fluid particle's mu or S.
// Viscous terms (laminar, SPS, non-Newtonian) read a boundary neighbour's velocity from the
// module's viscous velocity field when the engine passes one (rule viscous_velocity_field:
// Marrone ghosts' no-slip 2 v_wall - v_g); continuity, pressure and artificial viscosity
// always see the velocity in vel_rho (the ghosts' free-slip velocity).
// Boundary particles (DBC family) take part as ordinary neighbours; a boundary particle i
// sums continuity over its fluid neighbours only. How they enter is the boundary module's
// pair rule (boundaries/boundary_module.h), passed here as data, never as a type switch.
#pragma once

#include <cstdint>

#include "boundaries/boundary_module.h"
#include "boundaries/contact/clamp.h"
#include "core/exec/hd.h"
#include "core/neighbours/cell_grid.h"
#include "core/neighbours/neighbour_list.h"
#include "core/physics/eos_tait.h"
#include "core/physics/hydrostatic_density.h"
#include "core/physics/shifting.h"
#include "core/scene/scene.h"
#include "rheology/any_law.h"

namespace breach {

struct InteractionParams {
  GridView grid;
  NeighbourListView nl;         // the step's neighbour list (index null: cell queries)
  TaitEos eos;
  real mass_fluid, mass_bound;
  real h, eta2;                 // eta^2 = 0.01 h^2
  real alpha, alpha_bound;      // artificial viscosity, fluid-fluid and fluid-boundary
  real cbar;                    // speed of sound used in artificial viscosity and DDT
  real nu;                      // kinematic viscosity of the laminar term, m^2/s
  real ddt_coef;                // delta * 2h * cbar
  HydrostaticDensity ddt_h;     // Fourtakas' hydrostatic density difference (hydrostatic_density.h)
  real tensile_coef_pos, tensile_coef_neg;  // 0.01 and 0.2 (Monaghan 2000)
  BoundaryPairRule rule;
  // Non-Newtonian only: the law, and the two run-time switches (uniform across particles).
  rheology::AnyLaw law;
  int fda;           // 1: pairwise shear rate (FDA), 0: per-particle SPH velocity gradient
  // FDA only, physics.fda_rate = "dualsphysics-nn": the law at fda_law_rate's gamma^2 / 2.
  int fda_rate_dualsphysics = 0;
  int constitutive;  // 1: constitutive (stress-divergence) form, 0: Morris form
  // Force probe: the code of the body whose pairs are summed into body_force (-2: none).
  code_t force_code;
  // Boundary particles' velocities for the viscous terms (rule viscous_velocity_field; zeros
  // with physics.wall_viscous_velocity = "rest"), or null: the viscous terms use vel_rho like
  // the others. With the mirror rule the mirror is taken about this velocity.
  const Real4* viscous_velocity = nullptr;
  // Particle shifting (core/physics/shifting.h): the mode, and where this pass writes grad C
  // and div r per fluid particle; null in a pass whose result no integrator step reads (the
  // Symplectic predictor's), and when shifting is off.
  int shift_mode = kShiftNone;
  Real4* shift = nullptr;
  // The Morris form (physics.viscous_moments = "normalised"; the non-Newtonian term, or the
  // laminar one, not SPS's stress): the viscous sum is divided by its kernel moment over the
  // particle's neighbours (see kernel_moment_factor).
  int viscous_moments = 0;
  real inv_dim = real(1) / real(3);  // 1 / dim, for the moments
  // Non-Newtonian with a mirrored wall velocity (DBC; physics.wall_mirror = "distance"): the
  // wall particles' ghost offsets g_b = 2 d_b n_b (boundaries/normals), for Morris et al.'s
  // distance-weighted mirror (wall_mirror_factor), and the floor of the fluid particle's
  // distance to the wall surface; null: the midpoint mirror 2 v_wall - v_i.
  const Real4* wall_offset = nullptr;
  real wall_d_min = 0;
  // The ghost offsets when the module's rule is continuity_only_without_node (mDBC), else null:
  // a boundary particle with a node skips its neighbour walk here.
  const Real4* boundary_node = nullptr;
  // The wall-contact clamp's search (boundaries/contact/wall_contact.h), in the Symplectic
  // corrector's force pass only: each fluid particle's walk over its boundary neighbours also
  // finds the nearest wall surface point (NearestSurface) and writes that wall particle's
  // index to contact_wall (-1: none), for SymplecticCorrector to clamp against; the ghost
  // offsets are contact_ghost. Null: no search.
  const Real4* contact_ghost = nullptr;
  std::int32_t* contact_wall = nullptr;
};

// Whether boundary particle i walks its neighbours in the fused pass: only to integrate
// continuity, and only where its module does not set its density itself. A walk it skips
// changes no result: its accelerations are 0 anyway, its density is overwritten before it is
// next read, and its contribution to the time step's viscous term, max_j h v_ij.r_ij /
// (r^2 + eta^2), is the same pair term its fluid neighbours take from their side.
BREACH_HD bool boundary_walks(const InteractionParams& p, int i) {
  if (!p.rule.boundary_continuity) return false;
  if (!p.boundary_node) return true;
  return !has_ghost_node(p.boundary_node[i]);
}

// The mirror of a wall velocity for the viscous terms, v_i - v_b = beta (v_i - v_wall).
// Midpoint mirror (offset null or zero): v_b = 2 v_wall - v_i, beta = 2, which puts the
// no-slip point halfway between the fluid particle and the wall particle: on the wall surface
// for the first wall layer, but inside the wall for the deeper ones, so that the velocity
// gradient at the wall is under-read.
// Distance mirror (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214): the wall velocity
// extrapolated linearly through the surface, v_b = v_wall - (d_b / d_i)(v_i - v_wall), so
// beta = 1 + d_b / d_i, with d_b = |g_b| / 2 the wall particle's depth behind the surface and
// d_i = (x_i - x_s) . n the fluid particle's height above it (x_s = x_b + g_b / 2, n = g_b / |g_b|),
// floored at d_min so that a particle pressed onto the wall does not get an unbounded beta.
BREACH_HD real wall_mirror_factor(const Real4* wall_offset, int j, Vec3 xi, Vec3 xj, real d_min) {
  if (!wall_offset) return real(2);
  const Real4 g = wall_offset[j];
  const real gl2 = g.x * g.x + g.y * g.y + g.z * g.z;
  if (gl2 == real(0)) return real(2);
  const real gl = sqrtf(gl2);
  const Vec3 n{g.x / gl, g.y / gl, g.z / gl};
  const Vec3 xs{xj.x + real(0.5) * g.x, xj.y + real(0.5) * g.y, xj.z + real(0.5) * g.z};
  const real d_i = rmax(dot(xi - xs, n), d_min);
  return real(1) + real(0.5) * gl / d_i;
}

// physics.viscous_moments = "normalised": an SPH operator summed over the particle's actual
// neighbours is divided by its kernel moment there, which is 1 in the continuum but not on the
// particles: for the velocity gradient M = -(1/dim) sum_j V_j f_ij r_ij^2 (0.990 on a square
// lattice with h = sqrt(2) dp), for the Morris viscous term M = -(1/dim) sum_j V_j f_ij r_ij^2
// r_ij^2 / (r_ij^2 + eta^2) (0.978 there; f = dW/dr / r). Both are the operators' values on
// the fields they must reproduce exactly (a linear velocity, a quadratic one), and a Herschel-
// Bulkley fluid magnifies their deficit: its stress-rate curve is flat, so a viscous term 2 %
// weak makes the sheared layer run 10-15 % fast (validation/results/poiseuille_moments.md).
// The moment is clamped to [kMomentMin, kMomentMax]: only a nearly full kernel support is
// corrected; at a free surface (M about 0.5) the factor stays at 1 / kMomentMin.
inline constexpr real kMomentMin = real(0.9), kMomentMax = real(1.1);
BREACH_HD real kernel_moment_factor(real moment) {
  return real(1) / rmin(rmax(moment, kMomentMin), kMomentMax);
}

// A symmetric tensor per particle, six components xx, xy, xz, yy, yz, zz: the SPS stress
// tau/rho^2, or the non-Newtonian viscous stress 2 mu D / rho^2 of the constitutive form.
struct SymTensor {
  real xx, xy, xz, yy, yz, zz;
};

BREACH_HD Vec3 sym_dot(const SymTensor& t, Vec3 g) {
  return Vec3{t.xx * g.x + t.xy * g.y + t.xz * g.z, t.xy * g.x + t.yy * g.y + t.yz * g.z,
              t.xz * g.x + t.yz * g.y + t.zz * g.z};
}
BREACH_HD SymTensor sym_add(const SymTensor& a, const SymTensor& b) {
  return SymTensor{a.xx + b.xx, a.xy + b.xy, a.xz + b.xz, a.yy + b.yy, a.yz + b.yz, a.zz + b.zz};
}

// The shear rate sqrt(2 D:D) of the pairwise (FDA) estimate grad v ~ v_ij (x) r_ij / r^2:
// with D its symmetric, traceless part, 2 D:D = |v_ij|^2 / r^2 + (v_ij.r_ij)^2 / (3 r^4).
BREACH_HD real pair_shear_rate(Vec3 vij, Vec3 r, real r2) {
  const real vr = dot(vij, r);
  return sqrtf(norm2(vij) / r2 + vr * vr / (real(3) * r2 * r2));
}

// The rate the FDA route hands the law. Consistent: the pair's gamma = sqrt(2 D:D).
// DualSPHysics' NN fork (physics.fda_rate = "dualsphysics-nn", for reproducing its runs): its
// FDA kernel takes the second invariant II_D = D:D / 2 = gamma^2 / 4 itself as |D|, where its
// SPH route takes sqrt(II_D) = gamma / 2 (PHYSICS.md 3.3). In Breach's rate, gamma = 2 |D|,
// that is the law evaluated at 2 II_D = gamma^2 / 2: above gamma = 2 1/s the pair reads a
// larger rate than it has (a shear-thinning law a lower viscosity), below it a smaller one.
BREACH_HD real fda_law_rate(real gamma, int dualsphysics_nn) {
  return dualsphysics_nn ? real(0.5) * gamma * gamma : gamma;
}

// The CUDA launch bound of the force pass for the non-Newtonian and laminar+SPS laws
// (exec_cuda.cuh, MinBlocksPerSm): blocks of 128 threads per SM that the register count must
// allow. The other passes keep BREACH_CUDA_MIN_BLOCKS_PER_SM (7: at most 72 registers),
// which these pair bodies exceed (nvcc 13, sm_90, `-Xptxas -v`: the Herschel-Bulkley pass
// with Fourtakas diffusion spills 650 B per thread at 7, 136 B at 5, none at 4, 123
// registers). 5 measured fastest on the 3D Carbopol gate (carbopol_gate_300k_mdbc): 4.59 ms
// per step against 4.72 at 7 and 4.86 at 4 (H100, one call), 3.97 against 4.07-4.10 at 7
// (H200, one call, two rounds; validation/results/gpu-h100-2026-12-21-s18/).
// The artificial-viscosity force pass (the DualSPHysics case and the water gate): 8 blocks per
// SM, 64 registers with 24 B of spills, against 7 blocks, 72 registers and none. On an H100
// in one call (two rounds, validation/results/gpu-h100-2026-12-21-s18/ call 6): dsph_1m 5.07
// ms per step against 5.29, water_gate_300k_mdbc 2.51 against 2.60, dsph_107k 1.03 against
// 1.00 (the small case loses 2.5 %). 0 keeps the default bound. Those register counts are
// session 18's; since session 19 the lean pass (Extras = false, below) with fast arithmetic
// (CMake BREACH_CUDA_FAST_ARITHMETIC) takes 56-64 registers with artificial viscosity and
// 64-96 with the viscous laws, none spilling (`nvcc -Xptxas -v`, sm_90, both kernels).
#ifndef BREACH_CUDA_MIN_BLOCKS_ARTIFICIAL
#define BREACH_CUDA_MIN_BLOCKS_ARTIFICIAL 8
#endif
#ifndef BREACH_CUDA_MIN_BLOCKS_VISCOUS
#define BREACH_CUDA_MIN_BLOCKS_VISCOUS 5
#endif
// The non-Newtonian pass of the default route (NonNewtonianRoute::sph_morris, below).
#ifndef BREACH_CUDA_MIN_BLOCKS_NN_SPH_MORRIS
#define BREACH_CUDA_MIN_BLOCKS_NN_SPH_MORRIS 7
#endif

// Candidates per iteration of the fluid walks of the force pass and of the velocity gradient
// (for_each_neighbour_loading's Pairs, 2 or 4; core/neighbours/neighbour_list.h). The pairs,
// their order and the sums are the same at either. Four measured slower on an H100 (session 24,
// tests/benchmarks/README.md): dsph_107k 0.237-0.242 ms per step against 0.232, the Carbopol
// gate 1.436 against 1.360-1.379 (the strain-rate pass at 6 blocks per SM).
// The force pass's count applies to artificial viscosity; the viscous laws' pass, at 96
// registers already, keeps two (four spill 82 B at 5 blocks per SM: nvcc 13, sm_90).
#ifndef BREACH_FORCE_WALK_PAIRS
#define BREACH_FORCE_WALK_PAIRS 2
#endif
#ifndef BREACH_RATE_WALK_PAIRS
#define BREACH_RATE_WALK_PAIRS 2
#endif
// The strain-rate pass's launch bound (blocks per SM; 0: BREACH_CUDA_MIN_BLOCKS_PER_SM).
#ifndef BREACH_CUDA_MIN_BLOCKS_RATE
#define BREACH_CUDA_MIN_BLOCKS_RATE 0
#endif

// `Extras`: whether the pass carries the rarely-used per-pair sums: particle shifting's
// grad C and div r, the force probe's share of one body, and the Morris form's viscous
// moments (physics.viscous_moments). Without them (the engine picks false when the scene asks
// for none of the three, engine.h select_force) the pair body is the lean one every
// DualSPHysics-like scene needs; the sums it drops are the only difference, so results are
// unchanged.
// What the force pass reads of a neighbour besides its position, loaded with it
// (for_each_neighbour_loading, core/neighbours/neighbour_list.h).
struct ForcePayload {
  Real4 v;       // velocity, density
  real p;        // pressure (PressurePass)
  real nu = 0;   // NonNewtonianRoute::sph_morris only: the kinematic viscosity (StrainRatePass)
};
// A boundary neighbour's payload when the pass also looks for the clamp's wall
// (InteractionParams::contact_wall): its ghost offset besides.
struct ContactPayload {
  ForcePayload force;
  Real4 ghost;
};

// The non-Newtonian force pass's route, fixed at compile time or read from the parameters:
// `runtime` takes the shear rate (physics.shear_rate: SPH pass or per-pair FDA) and the viscous
// form (Morris or constitutive) from InteractionParams; `sph_morris` is the default pair (the
// SPH rate's per-particle viscosity in the Morris term), compiled without the other three
// forms' code. The arithmetic is the same either way; the lean kernel takes 71 registers at 7
// blocks per SM with none spilled, where the runtime one needs 118 (96 at 5 blocks; nvcc 13,
// sm_90, `-Xptxas -v`). H100, session 24: the 3D Carbopol gate at 300 k 1.362 ms per step
// against 1.529-1.548 with the runtime kernel. Other viscosity kinds ignore it.
enum class NonNewtonianRoute { runtime, sph_morris };

template <class Kernel, ViscosityKind Visc, DensityDiffusionKind Ddt, bool Extras = true,
          NonNewtonianRoute Route = NonNewtonianRoute::runtime>
struct ForcePass {
  // 0: the default bound.
  static constexpr bool kSphMorris = Route == NonNewtonianRoute::sph_morris;
  static constexpr int cuda_min_blocks_per_sm =
      (Visc == ViscosityKind::non_newtonian && kSphMorris) ? BREACH_CUDA_MIN_BLOCKS_NN_SPH_MORRIS
      : (Visc == ViscosityKind::non_newtonian || Visc == ViscosityKind::laminar_sps) ? BREACH_CUDA_MIN_BLOCKS_VISCOUS
      : Visc == ViscosityKind::artificial                                            ? BREACH_CUDA_MIN_BLOCKS_ARTIFICIAL
                                                                                      : 0;
  // The route's two switches: constants for sph_morris, the scene's otherwise.
  BREACH_HD bool fda() const { return kSphMorris ? false : p.fda != 0; }
  BREACH_HD bool constitutive() const { return kSphMorris ? false : p.constitutive != 0; }
  InteractionParams p;
  Kernel kernel;
  const Real4* pos;
  const Real4* vel_rho;
  const real* press;     // EOS pressure per particle (PressurePass), so no pair evaluates the EOS
  const SymTensor* sps;  // laminar_sps: SPS stress; non-Newtonian constitutive (SPH route): 2 mu D / rho^2
  const real* nu_i;      // non-Newtonian SPH route: apparent kinematic viscosity per particle
  Real4* ace_drho;       // out: acceleration without gravity (xyz), drho/dt (w)
  real* visc_dt;         // out: max_j h v_ij.r_ij / (r^2 + eta^2)
  real* nu_pair_max;     // out, non-Newtonian FDA route: max_j of the pair's kinematic viscosity
  Real4* body_force;     // out (force probe only): this fluid particle's acceleration from the body's particles

  // ln: this thread's share of particle i's walk (Lanes, hd.h); lane 0 writes the results.
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    const Real4 pi4 = pos[i];
    const code_t ci = code_of(pi4);
    if (ci == kOut) {
      if (ln.lane != 0) return;
      ace_drho[i] = Real4{0, 0, 0, 0};
      visc_dt[i] = 0;
      return;
    }
    const bool fluid_i = is_fluid(ci);
    if (!fluid_i && !boundary_walks(p, i)) {
      if (ln.lane != 0) return;
      ace_drho[i] = Real4{0, 0, 0, 0};
      visc_dt[i] = 0;
      if (p.force_code != code_t(-2)) body_force[i] = Real4{0, 0, 0, 0};
      if constexpr (Visc == ViscosityKind::non_newtonian)
        if (fda()) nu_pair_max[i] = 0;
      return;
    }
    const Vec3 xi = xyz(pi4);
    const Real4 vi4 = vel_rho[i];
    const Vec3 vi = xyz(vi4);
    const real rho_i = vi4.w;
    const real p_i = press[i];
    real tensile_i = 0;
    if constexpr (Kernel::has_tensile_correction)
      tensile_i = (p_i > 0 ? p.tensile_coef_pos : p.tensile_coef_neg) * fabsf(p_i) / (rho_i * rho_i);
    SymTensor tau_i{};
    if constexpr (Visc == ViscosityKind::laminar_sps) tau_i = sps[i];
    real mu_i = 0, nu_pair = 0;
    if constexpr (Visc == ViscosityKind::non_newtonian) {
      if (fluid_i && !fda()) {
        mu_i = nu_i[i] * rho_i;
        if (constitutive()) tau_i = sps[i];
      }
    }

    Vec3 acc{0, 0, 0}, acc_body{0, 0, 0};
    real drho = 0, ddt = 0, visc_max = 0;
    bool boundary_nb = false;
    Vec3 grad_c{0, 0, 0};  // shifting only
    real div_r = 0;
    bool shift_off = false;
    Vec3 acc_visc{0, 0, 0}, acc_visc_body{0, 0, 0};  // viscous_moments only: the viscous sum and its moment
    real visc_moment = 0;

    auto pair = [&](int j, Vec3 r, real r2, const Real4& pj4, const ForcePayload& q) {
      const code_t cj = code_of(pj4);
      const bool fluid_j = is_fluid(cj);
      const Real4 vj4 = q.v;
      const real rho_j = vj4.w;
      const real rr = sqrtf(r2);
      const real fr = kernel.f(rr);
      const Vec3 gw = fr * r;
      const Vec3 vij = vi - xyz(vj4);
      const real m_j = fluid_j ? p.mass_fluid : p.mass_bound;
      const real vdotr = dot(vij, r);
      const real inv_r2e = real(1) / (r2 + p.eta2);

      visc_max = rmax(visc_max, p.h * vdotr * inv_r2e);
      if (!fluid_i) {  // a boundary particle integrates continuity only (if its rule says so)
        if (p.rule.boundary_continuity) drho += m_j * dot(vij, gw) * (rho_i / rho_j);
        return;
      }
      drho += m_j * dot(vij, gw) * (rho_i / rho_j);
      const Vec3 acc_before = acc;
      if (Extras && p.shift) {  // uniform across the pass: no divergence
        if (shift_counts(p.shift_mode, cj)) {
          const real vol = m_j / rho_j;
          grad_c += vol * gw;
          div_r -= vol * fr * r2;
        } else {
          shift_off = true;
        }
      }

      const real p_j = q.p;
      // A wall that takes its pressure from the fluid (mDBC, ghost) pushes and never pulls: in
      // a fluid-wall pair the pressures are floored at 0 (rule wall_pressure_no_tension).
      const bool no_tension = !fluid_j && p.rule.wall_pressure_no_tension;
      real pterm = no_tension ? (rmax(p_i, real(0)) + rmax(p_j, real(0))) / (rho_i * rho_j)
                              : (p_i + p_j) / (rho_i * rho_j);
      if constexpr (Kernel::has_tensile_correction) {
        const real tensile_j =
            (p_j > 0 ? p.tensile_coef_pos : p.tensile_coef_neg) * fabsf(p_j) / (rho_j * rho_j);
        pterm += kernel.tensile_factor(rr) * (tensile_i + tensile_j);
      }
      acc -= (m_j * pterm) * gw;

      if constexpr (Visc == ViscosityKind::artificial) {
        if (vdotr < 0) {
          const real mu = p.h * vdotr * inv_r2e;
          const real alpha = fluid_j ? p.alpha : p.alpha_bound;
          const real pi_ij = -alpha * p.cbar * mu / (real(0.5) * (rho_i + rho_j));
          acc -= (m_j * pi_ij) * gw;
        }
      } else if constexpr (Visc == ViscosityKind::non_newtonian) {
        // A wall's velocity is the viscous velocity field's when there is one (the module's
        // no-slip velocities; zeros with physics.wall_viscous_velocity = "rest"), else its own;
        // with the mirror rule it enters mirrored: v_i - (2 v_wall - v_i) = 2 (v_i - v_wall).
        // As strain_rate_tensor reads it.
        Vec3 vv = vij;
        if (!fluid_j) {
          if (p.viscous_velocity) vv = vi - xyz(p.viscous_velocity[j]);
          if (p.rule.wall_velocity_mirror) vv = wall_mirror_factor(p.wall_offset, j, xi, xyz(pj4), p.wall_d_min) * vv;
        }
        const Vec3 acc_before_visc = acc;
        const real inv_rr = real(1) / (rho_i * rho_j);
        if (!fda()) {
          // A wall neighbour: its own stress and viscosity when its module extrapolates the
          // flow's velocity into it (no mirror), else the fluid particle's (DBC).
          const bool own = fluid_j || !p.rule.wall_velocity_mirror;
          if (constitutive()) acc += m_j * sym_dot(own ? sym_add(tau_i, sps[j]) : sym_add(tau_i, tau_i), gw);
          else {
            const real mu_j = own ? (kSphMorris ? q.nu : nu_i[j]) * rho_j : mu_i;
            // Pair viscosity 2 mu_i mu_j / (mu_i + mu_j) (harmonic mean, Cleary 1998): across a
            // plug edge, where mu jumps by orders of magnitude, the arithmetic mean would let
            // the plug's viscosity drag the sheared layer within a kernel support of it.
            const real mu_sum = mu_i + mu_j;
            const real mu_pair = mu_sum > 0 ? real(2) * mu_i * mu_j / mu_sum : real(0);
            acc += (m_j * real(2) * mu_pair * inv_rr * (fr * r2) * inv_r2e) * vv;
          }
        } else {
          const real mu_ij =
              p.law.apparent_viscosity(fda_law_rate(pair_shear_rate(vv, r, r2), p.fda_rate_dualsphysics));
          nu_pair = rmax(nu_pair, mu_ij / rho_i);
          if (constitutive()) {
            // 2 mu_ij D_ij . grad W = mu_ij f (v + (v.r) r / (3 r^2)), D_ij traceless (PHYSICS.md 3.3;
            // DualSPHysics' form, which is not consistent: see rheology/conventions.md)
            acc += (m_j * mu_ij * inv_rr * fr) * (vv + (dot(vv, r) / (real(3) * r2)) * r);
          } else {
            acc += (m_j * real(2) * mu_ij * inv_rr * (fr * r2) * inv_r2e) * vv;
          }
        }
        if (Extras && p.viscous_moments) {  // Morris form: its sum and its moment (kernel_moment_factor)
          const Vec3 a_pair = acc - acc_before_visc;
          acc_visc += a_pair;
          if (cj == p.force_code) acc_visc_body += a_pair;
          visc_moment -= (m_j / rho_j) * fr * r2 * r2 * inv_r2e;
        }
      } else {
        const Vec3 vv = (!fluid_j && p.viscous_velocity) ? vi - xyz(p.viscous_velocity[j]) : vij;
        const Vec3 a_lam = (m_j * real(4) * p.nu * (fr * r2) * inv_r2e / (rho_i + rho_j)) * vv;
        acc += a_lam;
        if (Extras && p.viscous_moments) {  // the laminar Morris term: its sum and its moment (as above)
          acc_visc += a_lam;
          if (cj == p.force_code) acc_visc_body += a_lam;
          visc_moment -= (m_j / rho_j) * fr * r2 * r2 * inv_r2e;
        }
        if constexpr (Visc == ViscosityKind::laminar_sps) {
          SymTensor t = tau_i;
          if (fluid_j) {
            const SymTensor tj = sps[j];
            t = SymTensor{t.xx + tj.xx, t.xy + tj.xy, t.xz + tj.xz, t.yy + tj.yy, t.yz + tj.yz, t.zz + tj.zz};
          }
          acc += m_j * Vec3{t.xx * gw.x + t.xy * gw.y + t.xz * gw.z,
                            t.xy * gw.x + t.yy * gw.y + t.yz * gw.z,
                            t.xz * gw.x + t.yz * gw.y + t.zz * gw.z};
        }
      }

      // A boundary neighbour: DBC cancels the particle's DDT (rule ddt_off_near_boundary);
      // mDBC's wall densities are fluid-like and enter the sum like fluid neighbours.
      if (Extras && cj == p.force_code) acc_body += acc - acc_before;  // the pair's share, for the force probe
      if constexpr (Ddt == DensityDiffusionKind::molteni) {
        if (!fluid_j && p.rule.ddt_off_near_boundary) boundary_nb = true;
        else ddt += m_j * (rho_i / rho_j - real(1)) * (fr * r2) * inv_r2e;
      } else if constexpr (Ddt == DensityDiffusionKind::fourtakas ||
                           Ddt == DensityDiffusionKind::fourtakas_full) {
        if (!fluid_j && (p.rule.ddt_off_near_boundary || Ddt == DensityDiffusionKind::fourtakas_full)) {
          boundary_nb = true;
        } else {
          const real rho_h = p.ddt_h(xi.z - pj4.z);
          ddt -= (m_j / rho_j) * ((rho_j - rho_i) - rho_h) * (fr * r2) * inv_r2e;
        }
      }
    };
    // Fluid neighbours for everyone; boundary neighbours only for fluid particles (a
    // boundary particle never interacts with another boundary particle).
    // The default non-Newtonian route loads the neighbour's viscosity with the rest (ahead of
    // the pair body, as for_each_neighbour_loading prefetches), not inside the Morris term.
    auto load = [&](int j) {
      if constexpr (Visc == ViscosityKind::non_newtonian && kSphMorris) return ForcePayload{vel_rho[j], press[j], nu_i[j]};
      else return ForcePayload{vel_rho[j], press[j]};
    };
    for_each_neighbour_loading<(Visc == ViscosityKind::artificial ? BREACH_FORCE_WALK_PAIRS : 2)>(p.grid, p.nl, i, NeighbourPart::fluid, pos, xi, load, pair, ln);
    NearestSurface near;  // the clamp's wall (p.contact_wall), found on the same walk
    if (fluid_i) {
      if (p.contact_wall) {
        auto load_contact = [&](int j) { return ContactPayload{load(j), p.contact_ghost[j]}; };
        for_each_neighbour_loading(p.grid, p.nl, i, NeighbourPart::boundary, pos, xi, load_contact,
                                   [&](int j, Vec3 r, real r2, const Real4& pj4, const ContactPayload& q) {
                                     pair(j, r, r2, pj4, q.force);
                                     near.add(j, xi, pj4, q.ghost);
                                   }, ln);
        near.reduce(ln);
      } else {
        for_each_neighbour_loading(p.grid, p.nl, i, NeighbourPart::boundary, pos, xi, load, pair, ln);
      }
    }
    if (ln.count > 1) {  // the lanes' partial sums (same arithmetic, another summation order)
      acc = lane_sum(acc, ln);
      drho = lane_sum(drho, ln);
      visc_max = lane_max(visc_max, ln);
      if constexpr (Ddt != DensityDiffusionKind::none) {
        ddt = lane_sum(ddt, ln);
        boundary_nb = lane_any(boundary_nb, ln);
      }
      if constexpr (Visc == ViscosityKind::non_newtonian) nu_pair = lane_max(nu_pair, ln);
      if constexpr (Extras) {
        grad_c = lane_sum(grad_c, ln);
        div_r = lane_sum(div_r, ln);
        shift_off = lane_any(shift_off, ln);
        acc_body = lane_sum(acc_body, ln);
        acc_visc = lane_sum(acc_visc, ln);
        acc_visc_body = lane_sum(acc_visc_body, ln);
        visc_moment = lane_sum(visc_moment, ln);
      }
      if (ln.lane != 0) return;
    }

    if constexpr (Ddt != DensityDiffusionKind::none) {
      const bool cancel = Ddt != DensityDiffusionKind::fourtakas_full && boundary_nb &&
                          p.rule.ddt_off_near_boundary;
      if (fluid_i && !cancel) drho += p.ddt_coef * ddt;
    }
    if constexpr (Visc != ViscosityKind::artificial) {
      if (Extras && p.viscous_moments && fluid_i) {  // the viscous sum divided by its moment
        const real extra = kernel_moment_factor(visc_moment * p.inv_dim) - real(1);
        acc += extra * acc_visc;
        acc_body += extra * acc_visc_body;
      }
    }
    ace_drho[i] = Real4{acc.x, acc.y, acc.z, drho};
    visc_dt[i] = visc_max;
    if (p.contact_wall && fluid_i) p.contact_wall[i] = near.found() ? near.j : -1;
    if (Extras && p.shift && fluid_i) p.shift[i] = shift_off ? shift_blocked() : Real4{grad_c.x, grad_c.y, grad_c.z, div_r};
    if (Extras && p.force_code != code_t(-2)) body_force[i] = Real4{acc_body.x, acc_body.y, acc_body.z, 0};
    if constexpr (Visc == ViscosityKind::non_newtonian)
      if (fda()) nu_pair_max[i] = nu_pair;
  }
};

// The Tait pressure of every particle, once per force pass (a powf per particle instead of
// one per pair).
struct PressurePass {
  TaitEos eos;
  const Real4* vel_rho;
  real* press;
  BREACH_HD void operator()(int i) const { press[i] = eos.pressure(vel_rho[i].w); }
};

// The symmetric part S = (G + G^T) / 2 of the SPH velocity gradient G_ab = sum_j V_j (v_j -
// v_i)_a d_b W_ij at sorted fluid particle i (position xi, velocity vi), over fluid and boundary
// neighbours; a boundary neighbour's velocity difference is multiplied by wall_mirror_factor
// when `mirror` (its velocity taken as 2 v_wall - v_i, or with `wall_offset` Morris et al.'s
// distance-weighted mirror); with `wall_velocity` (the module's viscous velocity field, or
// null) a boundary neighbour's velocity is read from there. Both passes that use the gradient
// (the strain rate, SPS) need only S, so the walk sums its six components: per pair
// s = V_j f_ij, d = s v_ji, S_aa += d_a r_a, 2 S_ab += d_a r_b + d_b r_a (f = dW/dr / r, so
// grad W = f r). That is the sum of G and G^T, term by term: 14 multiply-adds against 23 for
// the nine components, and three sums fewer to keep. With `moment` non-null it also returns
// -sum_j V_j f_ij r_ij^2 (dim times the gradient's kernel moment). With `ln` this thread walks
// its share (Lanes, core/exec/hd.h) and every lane gets the whole sums.
template <class Kernel>
BREACH_HD SymTensor strain_rate_tensor(const GridView& grid, const NeighbourListView& nl, int i, const Kernel& kernel,
                                       real mass_fluid, real mass_bound, const Real4* pos, const Real4* vel_rho,
                                       Vec3 xi, Vec3 vi, bool mirror, const Real4* wall_velocity,
                                       const Real4* wall_offset = nullptr, real wall_d_min = 0,
                                       real* moment = nullptr, Lanes ln = {}) {
  real sxx = 0, syy = 0, szz = 0, sxy2 = 0, sxz2 = 0, syz2 = 0;  // sxy2 = 2 S_xy
  real m_sum = 0;
  // One pair's share: sf = V_j W'(r)/r, vji = v_j - v_i (as the wall rule sees it).
  auto add = [&](real sf, Vec3 vji, Vec3 r, real r2) {
    m_sum -= sf * r2;
    const Vec3 d = sf * vji;
    sxx += d.x * r.x;
    syy += d.y * r.y;
    szz += d.z * r.z;
    sxy2 += d.x * r.y + d.y * r.x;
    sxz2 += d.x * r.z + d.z * r.x;
    syz2 += d.y * r.z + d.z * r.y;
  };
  auto term = [&](int j, Vec3 r, real r2, const Real4& pj4, const Real4& vj4) {
    const bool fluid_j = is_fluid(code_of(pj4));
    const real m_j = fluid_j ? mass_fluid : mass_bound;
    const real fr = kernel.f(sqrtf(r2));
    Vec3 vji = xyz((!fluid_j && wall_velocity) ? wall_velocity[j] : vj4) - vi;
    if (!fluid_j && mirror) vji = wall_mirror_factor(wall_offset, j, xi, xyz(pj4), wall_d_min) * vji;
    add((m_j / vj4.w) * fr, vji, r, r2);
  };
  // The fluid part holds fluid particles only: the same sums as `term` gives them, without
  // its per-pair choice of mass and wall velocity (bit for bit the same values).
  auto fluid_term = [&](int, Vec3 r, real r2, const Real4&, const Real4& vj4) {
    add((mass_fluid / vj4.w) * kernel.f(sqrtf(r2)), xyz(vj4) - vi, r, r2);
  };
  auto load = [&](int j) { return vel_rho[j]; };
  for_each_neighbour_loading<BREACH_RATE_WALK_PAIRS>(grid, nl, i, NeighbourPart::fluid, pos, xi, load, fluid_term, ln);
  for_each_neighbour_loading(grid, nl, i, NeighbourPart::boundary, pos, xi, load, term, ln);
  if (ln.count > 1) {
    sxx = lane_sum(sxx, ln); syy = lane_sum(syy, ln); szz = lane_sum(szz, ln);
    sxy2 = lane_sum(sxy2, ln); sxz2 = lane_sum(sxz2, ln); syz2 = lane_sum(syz2, ln);
    if (moment) m_sum = lane_sum(m_sum, ln);
  }
  if (moment) *moment = m_sum;
  return SymTensor{sxx, real(0.5) * sxy2, real(0.5) * sxz2, syy, real(0.5) * syz2, szz};
}

// Non-Newtonian, SPH route (PHYSICS.md 3.3): the velocity gradient
//   (grad v)_ab = sum_j V_j (v_j - v_i)_a d_b W_ij,   wall neighbours at 2 v_wall - v_i,
// its deviatoric symmetric part D, the shear rate sqrt(2 D:D), the law's viscosity mu_i and,
// for the constitutive form, S_i = 2 mu_i D_i / rho_i^2. A pass before the force pass.
template <class Kernel>
struct StrainRatePass {
  static constexpr int cuda_min_blocks_per_sm = BREACH_CUDA_MIN_BLOCKS_RATE;
  GridView grid;
  NeighbourListView nl;
  Kernel kernel;
  real mass_fluid, mass_bound;
  rheology::AnyLaw law;
  int mirror;        // the boundary rule's wall_velocity_mirror
  int constitutive;  // also write S_i
  const Real4* pos;
  const Real4* vel_rho;
  real* nu;          // out: kinematic apparent viscosity mu_i / rho_i, m^2/s (0 for walls)
  real* rate;        // out: shear rate, 1/s
  SymTensor* stress; // out (constitutive only): 2 mu_i D_i / rho_i^2
  const Real4* wall_velocity = nullptr;  // the viscous velocity field of the boundary module, or null
  const Real4* wall_offset = nullptr;    // the distance mirror's wall offsets (InteractionParams), or null
  real wall_d_min = 0;
  int moments = 0;                       // physics.viscous_moments = "normalised"
  real inv_dim = real(1) / real(3);

  // ln: this thread's share of the walk (Lanes, core/exec/hd.h); lane 0 writes.
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    const Real4 pi4 = pos[i];
    const code_t ci = code_of(pi4);
    // Wall particles get their own rate, viscosity and stress when their module gives them
    // the flow's velocity (mDBC, ghost: no mirror); DBC walls (mirror) carry none.
    if (ci == kOut || (!is_fluid(ci) && mirror)) {
      if (ln.lane != 0) return;
      nu[i] = 0;
      rate[i] = 0;
      if (constitutive) stress[i] = SymTensor{};
      return;
    }
    const Real4 vi4 = vel_rho[i];
    if (!is_fluid(ci) && list_holds_no_fluid(nl, i)) {
      // A dry wall particle (its list holds no fluid within 2h): no fluid pair reads its
      // viscosity, and it sees no shear, so its rate is 0 and its viscosity the law's at rate 0,
      // what a fixed wall away from the fluid computes from its wall neighbours anyway (the
      // viscous time-step limit, which takes every particle's viscosity, stays as it was).
      // Without it every wall particle of a tank walked ~170 candidates per pass to find that.
      if (ln.lane != 0) return;
      nu[i] = law.apparent_viscosity(real(0)) / vi4.w;
      rate[i] = 0;
      if (constitutive) stress[i] = SymTensor{};
      return;
    }
    // A wall particle's own rate is taken at its viscous (no-slip) velocity when its module
    // keeps one (Marrone ghosts).
    const Vec3 vi = (!is_fluid(ci) && wall_velocity) ? xyz(wall_velocity[i]) : xyz(vi4);
    real moment = 0;
    SymTensor st = strain_rate_tensor(grid, nl, i, kernel, mass_fluid, mass_bound, pos, vel_rho, xyz(pi4), vi,
                                      mirror != 0, wall_velocity, wall_offset, wall_d_min, moments ? &moment : nullptr, ln);
    if (ln.lane != 0) return;
    if (moments) {
      const real c = kernel_moment_factor(moment * inv_dim);
      st = SymTensor{c * st.xx, c * st.xy, c * st.xz, c * st.yy, c * st.yz, c * st.zz};
    }
    const real tr3 = (st.xx + st.yy + st.zz) / real(3);
    const real dxx = st.xx - tr3, dyy = st.yy - tr3, dzz = st.zz - tr3;
    const real dxy = st.xy, dxz = st.xz, dyz = st.yz;
    const real dd = dxx * dxx + dyy * dyy + dzz * dzz + real(2) * (dxy * dxy + dxz * dxz + dyz * dyz);
    const real g = sqrtf(real(2) * dd);
    const real mu = law.apparent_viscosity(g);
    const real rho = vi4.w;
    nu[i] = mu / rho;
    rate[i] = g;
    if (constitutive) {
      const real c = real(2) * mu / (rho * rho);
      stress[i] = SymTensor{c * dxx, c * dxy, c * dxz, c * dyy, c * dyz, c * dzz};
    }
  }
};

// SPS sub-particle stress (Dalrymple & Rogers 2006), a pass before the force pass:
// velocity gradient -> strain rate S -> nu_t = (Cs Delta)^2 |S| -> tau/rho.
template <class Kernel>
struct SpsPass {
  GridView grid;
  NeighbourListView nl;
  Kernel kernel;
  real mass_fluid, mass_bound;
  real smag;  // (Cs Delta)^2
  real blin;  // (2/3) C_I Delta^2
  const Real4* pos;
  const Real4* vel_rho;
  SymTensor* sps;
  const Real4* wall_velocity = nullptr;  // the viscous velocity field of the boundary module, or null

  // ln: this thread's share of the walk (Lanes, core/exec/hd.h); lane 0 writes.
  BREACH_HD void operator()(int i, Lanes ln = {}) const {
    const Real4 pi4 = pos[i];
    if (!is_fluid(code_of(pi4))) {
      if (ln.lane == 0) sps[i] = SymTensor{};
      return;
    }
    const Real4 vi4 = vel_rho[i];
    const Vec3 vi = xyz(vi4);
    // grad v, as sum_j V_j (v_j - v_i) (x) grad W_ij (boundary neighbours at their own velocity)
    const SymTensor st = strain_rate_tensor(grid, nl, i, kernel, mass_fluid, mass_bound, pos, vel_rho, xyz(pi4), vi,
                                            false, wall_velocity, nullptr, 0, nullptr, ln);
    if (ln.lane != 0) return;
    const real sxx = st.xx, syy = st.yy, szz = st.zz, sxy = st.xy, sxz = st.xz, syz = st.yz;
    const real s2 = real(2) * (sxx * sxx + syy * syy + szz * szz) + real(4) * (sxy * sxy + sxz * sxz + syz * syz);
    const real s_mod = sqrtf(s2);  // |S| = sqrt(2 S:S)
    const real nu_t = smag * s_mod;
    const real tr3 = (sxx + syy + szz) / real(3);
    const real iso = blin * s2;
    // tau/rho = 2 nu_t (S - tr(S)/3 I) - (2/3) C_I Delta^2 |S|^2 I
    const real rho = vi4.w;
    const real inv_rho = real(1) / rho;  // stored as tau/rho^2 for the symmetric sum
    SymTensor t;
    t.xx = (real(2) * nu_t * (sxx - tr3) - iso) * inv_rho;
    t.yy = (real(2) * nu_t * (syy - tr3) - iso) * inv_rho;
    t.zz = (real(2) * nu_t * (szz - tr3) - iso) * inv_rho;
    t.xy = real(2) * nu_t * sxy * inv_rho;
    t.xz = real(2) * nu_t * sxz * inv_rho;
    t.yz = real(2) * nu_t * syz * inv_rho;
    sps[i] = t;
  }
};

}  // namespace breach
